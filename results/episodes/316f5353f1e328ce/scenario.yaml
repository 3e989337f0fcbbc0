# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "crossing-17"
seed: 17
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
  - {name: "block-1", center: [8.911381270981465, 9.124882360633503], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [9.02749900330833, 6.816270246457633], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [11.461453224728873, 7.565505422678172], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [11.795796037250513, 5.485640930556711], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-1", center: [14.483103167218434, 1.8452463313162273], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [15.29302032298423, 5.517103817189389], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [15.33328107093727, 7.382862815340934], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [23.649576381342015, -1.650966064910656], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [24.266673830599846, 8.903951593092941], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [27.706342694879886, -6.050598535867354], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [29.16114487813947, 8.637003223345975], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [32.0415239338481, 8.227984549048127], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [33.45232995028624, 5.587558826547156], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [34.68586454685281, -6.049510361059863], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [17.048916237079208, 1.8452463313162273], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.8206144948619487, travel: 3.6904926626324546}}
  - {name: "mover-2", center: [25.923237196627095, -1.650966064910656], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.9375017986143682, travel: 3.301932129821312}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 60
  stop_on_collision: false
planners: {}
