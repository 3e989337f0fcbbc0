# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "crossing-7"
seed: 7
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
  - {name: "occluder-1", center: [9.284107515428692, 1.7568790957473717], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-1", center: [10.87692588373946, 4.60852930680182], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [11.768678717610491, 7.0496120525267365], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [19.839463945885722, -4.694694325838794], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [21.54239132710783, -9.224101996867617], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [22.216999473986746, -7.156201221772561], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [24.910053076035254, -5.105393599371568], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [26.559343792677502, -9.027423216635977], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [26.62654439053502, -1.7123621890792133], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [29.135781793493262, 8.84237434111617], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [29.94237290404624, -6.149508045914773], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [32.33020989995571, -5.0962448218841425], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [34.32518315710544, -5.933074617389884], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [34.94641659253277, -8.703577378075245], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [11.429498662896654, 1.7568790957473717], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.7734534709162311, travel: 3.5137581914947433}}
  - {name: "mover-2", center: [28.753384308283522, -1.7123621890792133], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.6280899176998889, travel: 3.4247243781584267}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 60
  stop_on_collision: false
planners: {}
