# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "dense-9"
seed: 9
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
  - {name: "block-1", center: [14.842071962460606, 2.7699993250629995], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [15.499535425900167, -2.6671803808567796], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [15.575122249410835, 5.566609214005323], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [15.86519505300835, -5.566194554446677], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-1", center: [16.84269819334364, 1.813425071915499], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [17.86195486873147, 5.654651613315181], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [18.2209330736419, -2.8240248106245844], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "wall-right", center: [19, -7.457350810029158], size: [44, 0.5], yaw_deg: 0}
  - {name: "wall-left", center: [19, 7.457350810029158], size: [44, 0.5], yaw_deg: 0}
  - {name: "block-7", center: [20.404073016592925, -2.9651938870867416], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [20.408762619045653, -5.65894151571167], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [20.663654141092735, 5.860679362206715], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [22.26032278839841, -3.04834994953719], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [23.113594569431843, -5.898847760761527], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [23.143979912524735, 5.903478961313377], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [23.640277786008447, 1.5899884060208187], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-13", center: [24.756678914779663, -2.8292805326088586], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-14", center: [25.886218126594333, -5.821848384229675], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-15", center: [26.02185699766094, 5.561681428219662], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-16", center: [28.08663904783288, -5.947152191571025], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-17", center: [28.166618082267043, 5.73152875665077], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-3", center: [29.778555390860436, -1.740465924557388], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-18", center: [30.38815252314409, 2.796684698652226], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-19", center: [30.410584403873017, 5.8840789663484205], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-20", center: [30.616668292602892, -5.612477497158935], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-21", center: [32.53275971139344, 5.813201715041941], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-22", center: [32.804334685899384, -5.908370337472485], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-23", center: [33.04163791815481, 2.7463021364580253], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [19.222354955652825, 1.813425071915499], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.859215968880159, travel: 2.670775881944658}}
  - {name: "mover-2", center: [26.004183062641278, 1.5899884060208187], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.7589103161662413, travel: 2.447339216049978}}
  - {name: "mover-3", center: [32.074825530635316, -1.740465924557388], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.9774203739420031, travel: 2.597816734586547}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 63
  stop_on_collision: false
planners: {}
