# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "crossing-8"
seed: 8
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
  - {name: "block-1", center: [8.843469978452399, 7.261560668618291], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [10.089783682217746, 4.9243276804546205], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [12.166155305752518, -8.568966669275298], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-1", center: [13.496158840838135, 1.55873462772109], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [15.90172689543645, 5.755979086403609], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [18.510140595914688, -8.761232983206085], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [18.70812887713048, 5.651161213829777], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [24.139015698359632, -6.116827912971672], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [25.618733710192046, -1.5774475050504462], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [25.857746715697154, -8.367035426182143], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [27.907785907869776, -5.827431427124987], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [28.083249282409877, -9.222541567290786], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [30.871026508441982, -5.159048937028473], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [31.534152048594233, -8.395774281518474], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [15.728823529894417, 1.55873462772109], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.9944057005474216, travel: 3.11746925544218}}
  - {name: "mover-2", center: [27.844813956967407, -1.5774475050504462], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.9245170935835012, travel: 3.1548950101008923}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 60
  stop_on_collision: false
planners: {}
