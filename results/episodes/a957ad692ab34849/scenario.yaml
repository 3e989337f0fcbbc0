# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "crossing-6"
seed: 6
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
  - {name: "block-1", center: [10.791042087561426, 4.736855065907958], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [10.80802765588296, 7.0397962022131555], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-1", center: [13.093283187835723, 1.6019544775899957], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [13.687090146328707, -8.554548329401733], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [15.338164962104955, 8.026840524221978], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [17.208732871508218, 7.217284664735329], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [18.562975370024883, 9.02790567471149], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [18.82286266562076, 5.28867821077374], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [23.0720121236125, -5.495861022264052], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [24.463000916045267, -8.420989181792308], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [27.98120851511022, -1.751976169931177], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [28.05583255182344, -6.860676501826504], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [30.717903230650826, -5.081778313605987], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [31.73486540142548, -8.47126559234234], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [15.607221799364327, 1.6019544775899957], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.9822161694767109, travel: 3.2039089551799913}}
  - {name: "mover-2", center: [30.67635236653784, -1.751976169931177], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.9424553155415437, travel: 3.503952339862354}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 60
  stop_on_collision: false
planners: {}
