# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "crossing-1"
seed: 1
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
  - {name: "occluder-1", center: [9.160117812867245, -1.5155789906443706], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-1", center: [9.970484760325178, -4.828294639767094], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [12.52045872181039, -6.653822992758171], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [16.69588194796866, -9.147440924708196], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [18.387521850305177, 8.938754492411814], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [18.71135575010195, 6.333215483934463], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [19.578580221146463, 1.7224539141929878], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [24.429881575673456, 9.028337185505613], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [28.430031976841246, 6.307707340003031], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [28.76988641429544, -6.788395583080152], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [30.666810313993743, -5.5892798419592875], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [32.43361684969915, 5.528020922762632], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [35.05487021864276, -5.577781080385229], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [35.10378322849586, 8.059164772161157], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [11.27293029624683, -1.5155789906443706], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.6486374104739692, travel: 3.0311579812887413}}
  - {name: "mover-2", center: [22.13417210706619, 1.7224539141929878], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.7972111488368578, travel: 3.4449078283859755}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 60
  stop_on_collision: false
planners: {}
