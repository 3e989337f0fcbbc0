# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "dense-73"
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
  goal: {x: 38, y: 0}
  goal_tolerance: 0.5
sensor:
  range: 12
  fov_deg: 120
reference_path:
  - [0, 0]
  - [38, 0]
default_obstacle_size: [1.5, 1.5]
obstacles:
  - {name: "occluder-1", center: [14.835717333503423, -1.5747441014257983], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-1", center: [15.841134290076461, 2.6840869563506633], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [16.0372856067684, 5.420889097571951], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [16.223183062963436, -5.7361493214610055], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [18.17349691889013, 2.7359140317668205], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [18.340091125555634, 5.580508525247139], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [18.761575151485687, -5.526641450218993], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "wall-right", center: [19, -7.245153637759605], size: [44, 0.5], yaw_deg: 0}
  - {name: "wall-left", center: [19, 7.245153637759605], size: [44, 0.5], yaw_deg: 0}
  - {name: "block-7", center: [20.217543397611802, 5.492617834704102], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [21.56990542707874, -5.376583362366987], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [22.777756847433572, 5.404559746731181], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [22.795024342298362, -2.5806779643278395], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [23.186030240250577, 1.8428108799228378], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [24.233994683100992, -5.419483984311921], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [25.366048728439704, 5.738674184145399], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-13", center: [25.54270121378358, -2.7697560401154058], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-14", center: [27.74636692600925, 5.712581095776378], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-15", center: [28.3017950612037, -2.6529167439315753], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-16", center: [28.728850329150994, -5.576586178637951], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-3", center: [30.15838601935223, 1.7981442401339525], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-17", center: [30.42025319355799, -2.6715300903339854], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-18", center: [30.71069250480972, 5.5595221956401994], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-19", center: [31.006348274571685, -5.356655931678282], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-20", center: [32.52496303522698, -2.6032233871102095], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-21", center: [33.1166021216577, -5.741697931348032], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [17.489591698027997, -1.5747441014257983], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.623515464031184, travel: 2.2198977391854036}}
  - {name: "mover-2", center: [25.68082499576216, 1.8428108799228378], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.8290147483162165, travel: 2.487964517682443}}
  - {name: "mover-3", center: [32.84429801232916, 1.7981442401339525], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.8665392063030447, travel: 2.4432978778935577}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 63
  stop_on_collision: false
planners: {}
