# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "crossing-68"
seed: 68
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
  - {name: "block-1", center: [9.25999656718395, 8.780769107170087], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-1", center: [9.91295307157624, 1.5810735082936889], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [10.448287549519534, 6.772598190308322], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [12.358447901622334, 8.339311511419677], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [20.799952779272743, 9.140744313372103], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [21.91987068693634, -1.780778425608164], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [22.418283115825496, -9.040082684394822], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [24.772226905259483, -5.337105398325252], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [25.993135937437035, -9.019876229068586], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [28.913732421669877, -6.810832989266771], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [29.835430096841616, -8.882779998740602], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [31.75324263581236, -6.902235169603864], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [34.171425713280215, 5.898644164572728], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [35.1371853029937, -7.191522835945301], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [12.262810504857105, 1.5810735082936889], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.8112287811783393, travel: 3.1621470165873777}}
  - {name: "mover-2", center: [24.347031673884622, -1.780778425608164], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.8250578814859405, travel: 3.561556851216328}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 60
  stop_on_collision: false
planners: {}
