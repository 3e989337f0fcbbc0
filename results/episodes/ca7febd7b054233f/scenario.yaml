# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "crossing-39"
seed: 39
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
  - {name: "block-1", center: [10.17987375432919, 7.873821660550794], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [10.427407115276944, -8.70563828771025], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [12.815604447713437, 6.414085248625318], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [12.877210484384747, -8.829559922026451], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-1", center: [13.360843832874552, 1.4574382586303565], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [14.795309967028475, -8.786599045663358], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [17.39053849936305, 7.869117272832634], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [19.63209838827825, -9.15586999372839], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [23.877468907937875, 9.045438768268141], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [24.193486685395914, -1.8068065852344983], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [26.080885762284673, -5.479606869447856], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [28.028132048802075, -5.513801478573541], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [32.51951953176304, -5.953414196311073], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [32.60199584714483, 6.067559428057342], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [15.681140436674754, 1.4574382586303565], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.678560356171097, travel: 2.914876517260713}}
  - {name: "mover-2", center: [26.345732434610106, -1.8068065852344983], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.7356430602065587, travel: 3.6136131704689967}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 60
  stop_on_collision: false
planners: {}
