# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "crossing-66"
seed: 66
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
  - {name: "block-1", center: [9.03858432899836, 5.4260947036062825], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [9.971813383356386, 8.783769682794432], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [12.829243362427887, 5.807750946666969], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-1", center: [13.28449575716363, 1.7013863442782688], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [14.32512521100308, 8.966227329974101], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [14.946221800232648, 6.231228364357703], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [16.53707303654953, 8.708971808306496], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [20.422733300556338, -9.190555233938792], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [24.058531203568034, -1.7746045222127549], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [24.255820410409832, -7.1562892928735815], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [26.788176846162894, -6.707556857688571], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [31.08479178486707, -4.952675932036026], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [33.58392671594321, 9.203390509441572], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [33.78477937799144, -7.355557844625418], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [15.948579139322685, 1.7013863442782688], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.6138165929136329, travel: 3.4027726885565377}}
  - {name: "mover-2", center: [26.680779751793732, -1.7746045222127549], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.9022141499517131, travel: 3.5492090444255098}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 60
  stop_on_collision: false
planners: {}
