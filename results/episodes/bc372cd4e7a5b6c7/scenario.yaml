# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "crossing-9"
seed: 9
robot:
  length: 0.8
  width: 0.4
  wheelbase: 0.5
  max_steer_deg: 34.37746770784939
  max_steer_rate_deg: 114.59155902616465
  max_speed: 2.5
  min_speed: 0
  max_accel: 2
  max_decel: 4
  v_ref: 1.8
  start: {x: 0, y: 0, theta_deg: 0}
  goal: {x: 36, y: 0}
  goal_tolerance: 0.5
sensor:
  range: 12
  fov_deg: 120
reference_path:
  - [0, 0]
  - [36, 0]
default_obstacle_size: [1.5, 1.5]
obstacles:
  - {name: "block-1", center: [9.036903455120818, -5.8646792932324825], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [10.376604670137379, -7.798448398331543], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-1", center: [11.682925832209945, -1.754239766948258], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [11.905634450919958, -4.811212982305491], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [13.689545695911807, -6.832444302252019], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [20.405816384616685, 6.387060004474114], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [23.697668549502986, 1.636437841539456], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [24.265844006632665, 5.112268652664216], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [24.890341755363636, 7.912668664699202], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [27.59780247315345, 5.986523254835048], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [30.395740356151098, 5.775277258934986], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [31.68099002257946, -8.76659679533082], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [34.6868123640175, -6.479253757070678], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [35.013014954635125, 4.616726153577995], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [13.802608501646084, -1.754239766948258], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.9634250719154991, travel: 3.508479533896516}}
  - {name: "mover-2", center: [26.186492502823224, 1.636437841539456], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.6406439898653422, travel: 3.272875683078912}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 60
  stop_on_collision: false
planners: {}
