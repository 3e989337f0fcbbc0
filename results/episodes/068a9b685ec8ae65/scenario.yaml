# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "crossing-83"
seed: 83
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
  - {name: "block-1", center: [8.83053846873135, -7.083006564756452], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-1", center: [9.968614905503225, -1.8411008735919192], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [10.699077376056497, -8.779344731894557], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [13.17791718269535, -9.150940196138855], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [16.343250461335597, -8.917591703944103], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [19.38943030962336, 1.4971329983352057], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [20.61042993122588, 6.371407905867382], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [24.380975273344916, 6.201506960189878], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [25.645622286840826, 8.660487119345742], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [28.943222716077454, -6.207580969655719], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [30.84236720353768, -9.049951433048456], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [31.667474910248185, 8.236820193166176], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [33.41949245657791, 5.810230113547055], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [34.476574239762726, -5.419390875543381], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [12.25691579924946, -1.8411008735919192], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.7330324161702184, travel: 3.6822017471838384}}
  - {name: "mover-2", center: [21.893482321500784, 1.4971329983352057], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.974157490052185, travel: 2.9942659966704115}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 60
  stop_on_collision: false
planners: {}
