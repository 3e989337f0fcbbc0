# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "crossing-4"
seed: 4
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
  - {name: "block-1", center: [10.002984696110467, -5.1546214956717655], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [11.041758790234038, -7.539370157302077], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [12.962992721671343, -6.975871336657137], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-1", center: [13.809769567657291, -1.5924488219375443], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [16.882395156359223, -5.8949843264770045], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [19.964767964879776, -7.7109037086070655], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [23.87011257017255, 8.793812019810765], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [24.471537713177483, 5.151366353948126], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [27.422239231705653, 1.7527336520286294], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [27.55386807379403, 8.852011002075297], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [29.9741781246573, 4.755932179984174], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [31.34234448274937, 8.150670721635159], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [32.19101043150039, 5.082345412080902], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [33.89599686408077, -9.221393780746173], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [16.058777126243307, -1.5924488219375443], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.6026719258091138, travel: 3.1848976438750887}}
  - {name: "mover-2", center: [29.68416897233556, 1.7527336520286294], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.6227188421920514, travel: 3.505467304057259}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 60
  stop_on_collision: false
planners: {}
