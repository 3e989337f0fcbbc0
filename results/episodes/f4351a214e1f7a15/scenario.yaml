# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "crossing-33"
seed: 33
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
  - {name: "block-1", center: [9.851172468231113, 7.634317424616338], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [12.706587009602451, 6.789914691735016], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [14.483031858523177, 4.837693980301207], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-1", center: [15.518705380934843, 1.6804402769860016], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [15.581187261273964, 7.879325049342162], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [18.4442365963728, 7.7437469667230285], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [24.846413665760856, -5.621605603745585], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [25.50157453942106, -8.746506672510332], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [27.766257006702805, -5.844314656421102], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [28.47529944767306, -1.6215536413051168], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [29.253501328161796, 9.243215100926545], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [29.340134786544628, -8.50669529606113], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [34.02210726672092, 8.964685116399867], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [35.02142285664191, -8.35941718516609], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [18.14559650372205, 1.6804402769860016], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.713631029486538, travel: 3.3608805539720032}}
  - {name: "mover-2", center: [30.745265703992786, -1.6215536413051168], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.7341499125342762, travel: 3.2431072826102336}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 60
  stop_on_collision: false
planners: {}
