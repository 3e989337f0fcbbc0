# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "crossing-97"
seed: 97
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
  - {name: "block-1", center: [10.03990706270096, 6.899603185120535], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-1", center: [10.407863705134348, 1.4910676157929676], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [14.798666650458559, 7.949701363491022], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [16.78511270712525, 5.351868948145263], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [19.675304960961853, -6.126033769971616], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [22.18109827340875, -4.9743867216453745], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [23.147472559131884, -8.156839107344878], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [23.706145884616497, -1.6218172749871547], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [26.638755614682797, -9.186678733453169], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [27.716652227860784, -4.640546663418232], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [31.02668086487402, -5.786597771384365], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [32.42765352292622, -9.23521789451567], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [33.014334483101536, -7.144478965410069], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [35.199917011805894, -7.671385912070976], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [12.9169084451383, 1.4910676157929676], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.8464617262058253, travel: 2.9821352315859353}}
  - {name: "mover-2", center: [25.9483928354171, -1.6218172749871547], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.6935324296592432, travel: 3.2436345499743093}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 60
  stop_on_collision: false
planners: {}
