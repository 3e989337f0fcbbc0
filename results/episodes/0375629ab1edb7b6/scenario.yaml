# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "crossing-87"
seed: 87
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
  - {name: "occluder-1", center: [9.063977716637865, -1.8259160393951492], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-1", center: [10.385645463296507, -5.702594244047727], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [11.6051831321592, -8.34771842544977], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [14.984217584752054, 9.238116001767883], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [18.023634069466166, 5.7302179702999245], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [18.250155860371052, -8.99166372236239], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [20.064526356671664, -9.161005417211069], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [22.63911244434136, 9.09236801951699], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [25.25350702734679, 4.781722953719301], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [25.611180210411156, -9.200590637802947], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [28.389759324644416, 1.838877196230769], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [28.519798361887812, 6.175141964053639], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [31.028437075056917, 5.4785382307284465], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [33.43107905734057, 9.127319051466095], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [11.583332771203601, -1.8259160393951492], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.7590064146719923, travel: 3.6518320787902985}}
  - {name: "mover-2", center: [30.752595203709678, 1.838877196230769], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.905871032647069, travel: 3.677754392461538}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 60
  stop_on_collision: false
planners: {}
