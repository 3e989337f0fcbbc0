# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "crossing-16"
seed: 16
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
  - {name: "block-1", center: [8.969169029439993, -9.008407378551727], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [10.248942992510619, 7.695313709705015], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [11.014197814426607, -9.078150630007228], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [12.939493265370327, 6.662311093900319], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-1", center: [13.372557487699238, 1.5028809749303145], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [17.067018988388185, 7.128005756188738], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [22.031894814855487, -5.592904215073203], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [22.994751279930504, -1.6271357756814149], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [24.523879782321053, -5.698575236506779], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [25.623622026496125, -8.304355044916854], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [26.422462686394073, -4.5393188102140405], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [30.039076545831293, -7.518471831614255], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [33.24242333946463, 5.255793837392359], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [33.85156603946448, 8.537824274833865], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [15.863878142389419, 1.5028809749303145], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.609579972410151, travel: 3.005761949860629}}
  - {name: "mover-2", center: [25.29232078775152, -1.6271357756814149], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.9981688747313082, travel: 3.2542715513628298}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 60
  stop_on_collision: false
planners: {}
