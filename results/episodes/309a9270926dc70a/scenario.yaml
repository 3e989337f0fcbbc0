# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "crossing-40"
seed: 40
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
  - {name: "block-1", center: [9.775567501142824, -8.07636504755222], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [13.211544840424494, -8.925821077258707], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [14.663989618034982, -7.123263048174206], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [16.598394903466236, -8.808586985196689], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [17.589361623802414, -4.585186950437563], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-1", center: [18.314206768706452, -1.7270299646842187], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [21.284940633906466, -4.565766923968657], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [26.64098685689383, 5.934541519897716], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [27.67067150831888, -8.750720078015508], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [28.25207063134363, 1.5727908495454153], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [29.157140321348574, 6.050422194415496], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [33.81934445644859, 8.298788934624744], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [33.97856254124848, 4.569401266024723], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [34.000142239456835, -8.671933686977221], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [20.54877519151764, -1.7270299646842187], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.8555872459652312, travel: 3.4540599293684373}}
  - {name: "mover-2", center: [30.788033107526918, 1.5727908495454153], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.751432807401973, travel: 3.1455816990908305}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 60
  stop_on_collision: false
planners: {}
