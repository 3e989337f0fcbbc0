# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "crossing-12"
seed: 12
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
  - {name: "occluder-1", center: [10.10121860550203, 1.6493375536003618], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-1", center: [19.05319907626334, -5.7976784588346], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [19.37102381269103, -1.6232148470161096], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [20.523378792821926, -8.557950372395194], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [21.065602074536567, -5.498273630564796], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [22.4751506633666, -9.14102820569201], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [22.955850847201642, -6.772206280290104], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [23.816787455185008, 8.734893611626026], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [25.108455206224868, -6.44663842879228], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [28.163160107498324, 5.842687114239719], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [28.682298162984278, -7.6358833143847935], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [31.249015397426927, 8.017313427508483], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [31.34353544365855, -5.7839296383295], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [34.95155523728464, -6.624876983179243], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [12.264164410264947, 1.6493375536003618], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.9170540298621519, travel: 3.2986751072007237}}
  - {name: "mover-2", center: [21.732158779636713, -1.6232148470161096], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.8103992818715307, travel: 3.2464296940322193}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 60
  stop_on_collision: false
planners: {}
