# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "crossing-52"
seed: 52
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
  - {name: "block-1", center: [10.998118195580659, -7.090062324904926], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [11.819955701729961, 8.676818036911705], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [14.092932956898885, -4.924453154811518], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-1", center: [15.566962156538985, -1.5225387874897405], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [15.781764307426595, 9.200167055166531], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [16.759806659208955, -8.792480313291591], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [17.3532399504571, -4.631712328656487], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [18.906031151526747, -8.035773598169287], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [20.935472530146413, -9.170919681172817], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [23.047839742901076, 8.753492605967638], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [25.599901762438197, 6.516666911953702], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [25.930811956036617, 1.5908990061996175], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [30.355010905221338, 7.222790882846089], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [31.1294450918433, -9.137783911132825], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [18.20396731955796, -1.5225387874897405], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.762653252423879, travel: 3.045077574979481}}
  - {name: "mover-2", center: [28.474803770186234, 1.5908990061996175], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.9354621853032032, travel: 3.181798012399235}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 60
  stop_on_collision: false
planners: {}
