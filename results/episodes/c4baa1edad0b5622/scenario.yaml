# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "crossing-31"
seed: 31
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
  - {name: "block-1", center: [9.210055806826919, -7.050894807212353], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [9.359043331450366, 7.793538560739671], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [12.222432201144844, -8.735681099082306], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [12.27622852577679, -6.433344497179304], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [14.273517491052274, -5.271462586166091], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [14.464401653318358, -7.763687668114827], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-1", center: [15.412098273140831, -1.571727405749741], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [16.049592007944675, 8.804282176807892], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [16.611933561957393, -6.033495800110568], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [19.222516439981344, -6.355398245979498], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [24.85351425913915, 6.004710563625056], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [25.75741802504502, 1.5490526394875501], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [31.477708877620497, -8.777029842210881], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [31.695506907243548, 5.946059094388188], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [17.790808849869492, -1.571727405749741], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.7873871957910602, travel: 3.143454811499482}}
  - {name: "mover-2", center: [28.385381104856368, 1.5490526394875501], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.9683324080445648, travel: 3.0981052789751002}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 60
  stop_on_collision: false
planners: {}
