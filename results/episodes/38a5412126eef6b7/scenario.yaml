# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "crossing-2"
seed: 2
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
  - {name: "occluder-1", center: [9.843522672241974, 1.4884529477008557], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-1", center: [10.917864108206068, 4.67322129945779], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [11.06879536198523, -9.048077218436713], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [13.256404949742837, 4.993159562767695], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [14.159167141756061, 8.49723677382437], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [17.760506117152296, -8.615549676978583], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [19.394203741039107, -6.618709404611618], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [20.065426950747668, -1.678459375455055], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [24.796884678070096, -8.633126907220989], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [26.77211566576249, -6.394334351980602], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [29.83044600058835, 5.374634741941451], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [29.997817577115757, -5.7536704158469], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [31.026140781823308, 7.973266668642442], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [34.4872953398053, -7.702418218783993], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [12.09582362621451, 1.4884529477008557], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.860587093065193, travel: 2.9769058954017114}}
  - {name: "mover-2", center: [22.48197994704266, -1.678459375455055], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.625792450629584, travel: 3.35691875091011}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 60
  stop_on_collision: false
planners: {}
