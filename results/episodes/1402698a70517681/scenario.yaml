# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "crossing-5"
seed: 5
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
  - {name: "occluder-1", center: [11.112473582189697, 1.7161519764118212], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-1", center: [12.120286729697883, 8.016635130937933], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [18.44930492024357, 8.559874012963114], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [20.113743836228174, -9.057984882880799], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [21.492570502387046, -7.1584395449486085], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [22.039939928368245, -1.6173028540819794], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [22.16637715106838, 8.785273360941328], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [25.110719732225174, 9.06606345838366], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [26.63202688298534, -6.455695272297463], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [30.348735971939217, -5.131770980647795], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [30.524258306636654, 8.88801291242337], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [32.63989675040384, -5.343844800075833], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [34.15263148370202, -8.378997597202956], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [34.415847136155065, 6.7737988247266765], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [13.461153021648286, 1.7161519764118212], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.6712126326003512, travel: 3.4323039528236423}}
  - {name: "mover-2", center: [24.463756294111622, -1.6173028540819794], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.6417171849974587, travel: 3.2346057081639588}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 60
  stop_on_collision: false
planners: {}
