# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "crossing-88"
seed: 88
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
  - {name: "occluder-1", center: [8.820351316634477, 1.7068984268879148], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-1", center: [9.534892339906285, -8.964871268722913], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [10.370103927584474, 6.549835849912931], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [17.851584147900518, -5.046415833491896], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [18.555740634612423, -1.4695208908158], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [19.127085124866007, -7.753283569081049], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [20.82529318817361, -4.9656412500440865], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [22.78694554723717, -8.925845004864033], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [23.99490550312234, -6.4714065728177355], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [25.87388392115043, -6.499476093923661], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [28.911059058718095, 6.524349764892813], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [30.719822179090446, -6.469064514588712], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [32.29465511540715, 5.009987461862937], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [33.75502109003034, 6.909958794915197], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [11.322800037666438, 1.7068984268879148], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.7725937419262452, travel: 3.4137968537758296}}
  - {name: "mover-2", center: [21.061980734759228, -1.4695208908158], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.6177596358964279, travel: 2.9390417816316}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 60
  stop_on_collision: false
planners: {}
