# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "crossing-3"
seed: 3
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
  - {name: "occluder-1", center: [8.870029067390712, 1.5505527302591595], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-1", center: [11.176719313982387, 6.421694883301422], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [11.591608280130234, 8.29412308596666], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [17.37734853201271, -8.791064638804965], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [21.704763777207628, -1.5039334189952553], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [23.925926569756545, 9.20780558172553], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [24.0230326783796, -4.724340583111397], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [24.707873174904535, -7.802670954372015], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [26.0639417222915, -5.519981362119742], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [27.982012072044604, -5.000773343639684], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [28.564382324229406, -7.482866377512762], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [30.153965218532733, 7.588796606425278], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [33.073195112867474, 5.527643596031482], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [33.64092782840318, -7.931516730362319], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [11.128721062691966, 1.5505527302591595], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.7247984640933336, travel: 3.101105460518319}}
  - {name: "mover-2", center: [23.985734901414997, -1.5039334189952553], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.6345082806798366, travel: 3.0078668379905107}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 60
  stop_on_collision: false
planners: {}
