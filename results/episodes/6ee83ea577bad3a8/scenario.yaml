# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "crossing-29"
seed: 29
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
  - {name: "occluder-1", center: [9.398417095987618, -1.542080861898139], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-1", center: [11.73936506051005, 8.693181621385314], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [13.202213741146096, -7.687251863830774], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [21.67776275647545, 1.5432505126982154], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [22.027367197014442, 6.449034974633825], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [23.487086267081672, 8.76723684461019], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [24.044953388811255, 5.584622453773966], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [25.84608583497918, 9.118309676538251], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [26.511828945532837, 5.665729794662271], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [28.28999240366913, -8.570977075939808], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [28.627406896517087, 4.946173599585561], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [29.740650345492774, 7.7639628493001585], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [32.190567131124794, -8.691408047549825], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [32.25359359924033, -5.281052567385941], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [11.942190855184458, -1.542080861898139], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.966064077547579, travel: 3.084161723796278}}
  - {name: "mover-2", center: [24.127591563801513, 1.5432505126982154], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.6970859887315951, travel: 3.086501025396431}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 60
  stop_on_collision: false
planners: {}
