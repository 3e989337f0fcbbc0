# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "dense-38"
seed: 38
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
  - {name: "block-1", center: [15.6645734581324, -5.607582978276349], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [16.038789392766454, 5.89447653113899], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [16.134487801448316, -2.8941228096231413], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-1", center: [16.183402336175053, 1.8266675076549945], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [18.044169112759057, -5.736409341528396], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [18.436351803232824, -2.7691916132461385], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [18.880795772486657, 5.863120617712135], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "wall-right", center: [19, -7.505669804963491], size: [44, 0.5], yaw_deg: 0}
  - {name: "wall-left", center: [19, 7.505669804963491], size: [44, 0.5], yaw_deg: 0}
  - {name: "block-7", center: [19.863643581366016, -5.848526876645525], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [20.79301884926557, -2.976135294295293], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [21.681823161577874, -5.675345278413659], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [21.75314616598814, 5.860198340146768], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [22.390885208360338, 2.7528318576531774], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [23.851758462982882, -1.60731327764738], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [24.118117666128658, -5.997985640116443], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-13", center: [24.289957369543938, 5.678065198848904], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-14", center: [25.268754098752446, 3.065484802232999], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-15", center: [26.4395818550808, 5.672789302452181], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-16", center: [26.544988071634744, -5.751324692404019], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-17", center: [27.269803488727728, 2.8518408592610434], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-18", center: [28.35996671165879, 5.885521062285222], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-19", center: [28.64763280930465, -5.609713986854221], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-20", center: [29.59750906343389, -2.7310622111656757], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-3", center: [29.976655123838174, 1.5721751774213266], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-21", center: [30.887611682269416, -5.867645798315445], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-22", center: [30.926077928993248, 5.675727152301402], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-23", center: [32.168720446759686, -2.7165259840216667], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [18.70269505671162, 1.8266675076549945], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.8948537734475044, travel: 2.732337312618486}}
  - {name: "mover-2", center: [26.120578638404375, -1.60731327764738], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.8039393688869373, travel: 2.512983082610871}}
  - {name: "mover-3", center: [32.48806819196498, 1.5721751774213266], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.9504701656982305, travel: 2.477844982384818}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 63
  stop_on_collision: false
planners: {}
