# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "crossing-73"
seed: 73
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
  - {name: "occluder-1", center: [8.993617684693938, -1.8087774757212876], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-1", center: [10.038451671354565, -5.771249963224749], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [18.51950304757296, 7.509178238877842], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [19.15510619186916, 1.8192495763497152], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [20.506341386301834, -8.85628346468961], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [20.87476199697109, 7.069688603924401], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [22.951916959589397, 9.141936598533304], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [24.342261296049166, 4.806581910222326], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [28.026705791350818, -5.536914755632854], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [29.287446450693416, 8.576404421433267], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [31.814555908874354, 9.138469944400741], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [33.0920690936112, -9.10878874941853], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [33.860989078738996, 8.508840797729123], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [34.440802736324244, -7.299340631765828], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [11.570814400763428, -1.8087774757212876], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.7247441014257983, travel: 3.617554951442575}}
  - {name: "mover-2", center: [21.290379387915934, 1.8192495763497152], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.6161052526116694, travel: 3.6384991526994304}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 60
  stop_on_collision: false
planners: {}
