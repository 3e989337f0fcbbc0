# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "crossing-53"
seed: 53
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
  - {name: "occluder-1", center: [10.155094711135717, -1.8346570456238442], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-1", center: [11.025023410468474, -5.6216657613859295], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [11.246464413043125, -8.381863288981682], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [14.529069510916944, -8.716439512541726], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [15.0655604726745, -5.879129728484604], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [15.15227375623531, 9.06924062998617], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [19.14966045895742, 6.999943264362933], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [21.320876143182783, 1.8041144395261002], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [21.850716881055543, 6.540550575451267], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [22.849098445369048, -9.207591868655104], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [23.835697976309035, 4.56741572951532], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [28.197983656851346, 7.576058558699929], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [30.52484276308473, 4.921174325068327], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [32.855856844483554, -5.4277153262076485], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [12.683231575615899, -1.8346570456238442], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.7697491287756482, travel: 3.6693140912476885}}
  - {name: "mover-2", center: [23.97370928858523, 1.8041144395261002], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.7249107254966428, travel: 3.6082288790522004}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 60
  stop_on_collision: false
planners: {}
