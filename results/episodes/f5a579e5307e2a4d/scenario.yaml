# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "dense-36"
seed: 36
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
  - {name: "block-1", center: [15.055694765336801, -2.6458670264931894], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [15.53459709955591, -5.651746887374945], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [15.581180709205373, 5.847237892433464], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-1", center: [15.584562777755526, 1.7629702144394201], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [17.4995905166185, -2.9715388508138463], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [17.928472948464897, -5.553336158323071], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [18.112004909549565, 5.5774759258353255], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "wall-right", center: [19, -7.373124297770371], size: [44, 0.5], yaw_deg: 0}
  - {name: "wall-left", center: [19, 7.373124297770371], size: [44, 0.5], yaw_deg: 0}
  - {name: "block-7", center: [20.471005273934917, 2.7955896438449317], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [20.49209808052585, -5.681396013302807], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [20.56823564239, 5.6304897004327525], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [21.84662351358419, -1.6328720771026928], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [22.28783440142365, 2.8678070161694262], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [23.373305889640488, 5.616182955776165], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [23.403756828301674, -5.780988184769974], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-13", center: [24.665169908750887, 2.8875916965817874], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-14", center: [25.63002014911325, -5.5137446466761855], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-15", center: [25.71626777119208, 5.797677926659855], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-16", center: [27.971883675840804, 5.86829991835089], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-17", center: [28.62812747209931, -5.680793436987014], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-3", center: [28.801045833132576, -1.7502657576245881], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-18", center: [29.84547092641435, 5.570491133496954], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-19", center: [30.056388884991605, 2.863571456478028], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-20", center: [31.13209536147281, -5.661500300672036], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-21", center: [31.876195446211497, 5.664053594812771], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [18.09408453637192, 1.7629702144394201], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.7483687148875536, travel: 2.536094512209791}}
  - {name: "mover-2", center: [24.42009453446715, -1.6328720771026928], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.7467297080964612, travel: 2.4059963748730633}}
  - {name: "mover-3", center: [31.342152764588572, -1.7502657576245881], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.9127933563554671, travel: 2.523390055394959}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 63
  stop_on_collision: false
planners: {}
