# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "dense-56"
seed: 56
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
  - {name: "occluder-1", center: [15.336708758538327, 1.7029867150024751], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-1", center: [15.586056646174136, -5.47631386635854], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [15.796180324990226, -2.5364062690553535], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [15.987351254526146, 5.527198592631375], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [17.60997549244964, -5.63418501109563], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [18.006185685349614, -2.6300769001696755], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [18.571591351624342, 5.703038171411339], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "wall-right", center: [19, -7.274178548466525], size: [44, 0.5], yaw_deg: 0}
  - {name: "wall-left", center: [19, 7.274178548466525], size: [44, 0.5], yaw_deg: 0}
  - {name: "block-7", center: [19.693892368143914, -5.651191812226617], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [20.607850765369992, 5.734083774371657], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [21.995853447982306, -5.581259863656496], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [22.30692787428852, 1.5589773706492762], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [22.320984435620918, -2.5348604227104845], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [23.874775245016153, -5.414890039657433], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [25.191899082588613, -2.665793859187216], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-13", center: [25.589511584625306, 5.423481017002901], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-14", center: [25.695177900789403, -5.761052355057564], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-15", center: [28.07884330285986, -5.437843338004857], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-16", center: [28.085963665681973, -2.7623413357541513], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-17", center: [28.18170402305008, 5.5870232984075985], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-18", center: [28.80310518381285, 2.669077403715654], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-3", center: [29.93387576031232, -1.7572918660987984], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-19", center: [30.963949165359676, -5.626545536001213], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-20", center: [32.986180378249784, 2.498086822633644], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [17.578309374729102, 1.7029867150024751], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.9921130193968193, travel: 2.377165263469}}
  - {name: "mover-2", center: [24.83484509584886, 1.5589773706492762], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.6112815276631439, travel: 2.2331559191158012}}
  - {name: "mover-3", center: [32.05418496075704, -1.7572918660987984], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.7339117696280617, travel: 2.4314704145653234}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 63
  stop_on_collision: false
planners: {}
