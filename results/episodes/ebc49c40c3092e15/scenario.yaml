# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "dense-1"
seed: 1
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
  - {name: "block-1", center: [15.18074914418826, -2.5437294799236305], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-1", center: [15.37300041112152, 1.498637410473969], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [15.506423551445367, -5.42356560643919], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [15.75325264100677, 5.3430527655330184], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [17.556257116513226, 5.443638265088688], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [17.890231093142546, -2.550215324655082], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "wall-right", center: [19, -7.1069608073426735], size: [44, 0.5], yaw_deg: 0}
  - {name: "wall-left", center: [19, 7.1069608073426735], size: [44, 0.5], yaw_deg: 0}
  - {name: "block-6", center: [19.908124613011957, -5.328179351549965], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [20.50025808969359, 5.521635147878647], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [20.729554492400776, -2.3977213193751137], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [21.39338933707005, 1.537824034857485], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [22.628250891151705, -5.330112397468242], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [23.101009896287742, 5.3800960389397305], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [25.512500268785104, 5.281170038854362], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [27.019119737885614, -5.232628758518505], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-13", center: [27.511292454826336, 2.527360982305117], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-14", center: [27.887355921005827, 5.537780585667107], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-15", center: [29.6711059769985, 2.3725005203368035], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-3", center: [29.920051539682568, -1.7216860139440109], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-16", center: [29.962542407395542, 5.439344899414989], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-17", center: [31.9756469805362, -5.3072261693123854], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-18", center: [32.36227723632716, 2.6967978748605845], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-19", center: [32.94206117525412, 5.548360806528945], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [17.881681282411, 1.498637410473969], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.9037279239464842, travel: 2.0055982178166425}}
  - {name: "mover-2", center: [23.718929467261038, 1.537824034857485], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.754376040752376, travel: 2.0447848422001584}}
  - {name: "mover-3", center: [32.21846785069407, -1.7216860139440109], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.7514237715675786, travel: 2.2286468212866843}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 63
  stop_on_collision: false
planners: {}
