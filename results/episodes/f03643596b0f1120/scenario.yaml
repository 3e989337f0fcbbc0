# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "crossing-70"
seed: 70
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
  - {name: "block-1", center: [8.880524583968363, -5.460530793143779], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [13.976784138673294, -8.202383848262606], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [14.522160722690662, -6.082358431288275], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-1", center: [15.357417981183948, -1.5136273161463694], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [16.79428260846405, -8.236425156864003], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [19.236327849266072, -6.041440851205839], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [22.97498236785092, 8.839208396085878], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [24.15583241863535, -8.981068704978117], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [26.39867000374724, 1.5256797430673676], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [28.466166372041926, 5.049694420127428], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [29.35556912620833, 7.493419968975606], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [32.335231550434976, 8.74969811455064], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [32.499239941094935, 4.771005328531202], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [35.06107897294834, -7.673415257400125], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [17.7661999721005, -1.5136273161463694], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.9163107964314854, travel: 3.0272546322927387}}
  - {name: "mover-2", center: [28.730368445746272, 1.5256797430673676], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.9342387363776302, travel: 3.0513594861347353}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 60
  stop_on_collision: false
planners: {}
