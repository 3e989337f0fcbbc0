# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "crossing-62"
seed: 62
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
  - {name: "block-1", center: [9.84114763728935, -5.708558308966432], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [13.422561496687273, -6.6007585134419795], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-1", center: [15.984829761884772, -1.5503057626865302], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [17.476852701895623, -8.71748263763562], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [17.661793564105352, -5.474888423141417], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [19.973513770321006, -5.568470916545964], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [22.5155763815714, 8.716601807225755], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [26.35796345725764, 5.894676003887574], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [26.901704075694862, -9.01792804920806], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [27.6182102160961, 1.6928957704698857], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [29.19461147473257, -8.974658968738833], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [29.49872944669909, 7.355089900977784], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [30.772848705409494, 5.157332289046708], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [33.545295072455495, 6.381919655074961], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [18.228344911743346, -1.5503057626865302], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.9217177202384623, travel: 3.1006115253730604}}
  - {name: "mover-2", center: [29.97547780802986, 1.6928957704698857], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.8116039341140817, travel: 3.3857915409397714}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 60
  stop_on_collision: false
planners: {}
