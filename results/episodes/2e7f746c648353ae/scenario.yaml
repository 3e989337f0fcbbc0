# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "crossing-24"
seed: 24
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
  - {name: "occluder-1", center: [9.126307407835812, 1.7929359357850707], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-1", center: [9.144900804762516, 7.906771184944613], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [12.612842605271855, 6.989372629818378], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [12.724329602709709, 4.8034089571224134], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [14.92167296098539, 7.886366779610986], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [17.05156964183267, 8.228270508520396], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [17.659496723657547, -5.1325667446685745], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [23.27698861789181, -1.4882074814361674], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [25.44305930462872, -4.96383815496473], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [25.549058360975152, -7.535391466638458], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [28.728073466492024, -5.6752493599774185], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [30.97182013518091, -8.54944442564271], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [31.95926610843885, 8.355887539394093], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [31.99245049716952, -5.112305910067868], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [11.25760338245518, 1.7929359357850707], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.7278960882783884, travel: 3.5858718715701414}}
  - {name: "mover-2", center: [25.550756168994162, -1.4882074814361674], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.7681441856658254, travel: 2.976414962872335}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 60
  stop_on_collision: false
planners: {}
