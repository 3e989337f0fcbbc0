# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "crossing-80"
seed: 80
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
  - {name: "block-1", center: [9.860112303653374, -5.305060350103992], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [10.39765219724765, -7.811560257519659], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [12.496133131287566, -6.962536898030251], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-1", center: [14.105592013280258, -1.451315140259897], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [20.109492987161484, -9.105220740697561], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [22.976846909315185, -8.704512947290423], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [23.432422089191025, 1.8080903267065545], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [28.81522059267774, 6.716838181347731], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [31.00929799527613, 5.981024240400143], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [32.13353764183681, 8.03526128173267], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [32.19247522811642, -5.152895479557987], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [34.27462899588571, -6.479193839698699], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [34.80749491331959, 7.852666952464242], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [35.097593534333136, -8.296318525312694], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [16.552967320815803, -1.451315140259897], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.8955516761941177, travel: 2.902630280519794}}
  - {name: "mover-2", center: [26.0760723543303, 1.8080903267065545], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.9230505503690462, travel: 3.616180653413109}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 60
  stop_on_collision: false
planners: {}
