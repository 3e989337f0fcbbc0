# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "crossing-10"
seed: 10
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
  - {name: "block-1", center: [9.101292813650144, -8.324664248401263], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [13.281914290249428, 6.419465243881868], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [14.809248576871756, -9.079835900730359], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-1", center: [15.180856196174947, 1.711493574638593], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [18.19437206562455, 7.008541033111166], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [20.35681375877939, 9.08471032667004], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [22.81771723903539, -9.063512374432786], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [25.04250121244322, -1.7200140732343827], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [26.53313241425437, -7.498544669514295], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [28.47618428420654, -8.52678263283779], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [31.7809391690989, 8.956280620457488], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [32.76203938756896, -6.3709319471598205], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [34.3120345504436, -8.288147829334758], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [34.774462211531784, -4.773333898243437], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [17.33886987974929, 1.711493574638593], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.9513807619527259, travel: 3.422987149277186}}
  - {name: "mover-2", center: [27.606451371727303, -1.7200140732343827], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.7262511441506474, travel: 3.4400281464687654}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 60
  stop_on_collision: false
planners: {}
