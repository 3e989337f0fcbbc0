# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "crossing-98"
seed: 98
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
  - {name: "block-1", center: [9.275484986837935, 7.660764621353503], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [10.757005793806377, 5.617669269534233], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-1", center: [13.011698017090465, 1.8243009762508495], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [14.07277971809723, 8.903352719227719], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [18.716654788922476, 4.76447215813395], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [20.98058173038854, 8.960717052862137], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [25.72481561496387, -1.500205057594344], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [26.243570228526373, -7.4282433117669], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [26.287501993525847, 9.24612545466068], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [30.119450355985293, -8.717946752230011], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [30.60635336605021, -6.17070111340417], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [32.08608271679762, 9.077379502287666], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [33.45344240585632, -5.741477971410983], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [33.9708811799987, 6.346141828817499], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [15.697742243281096, 1.8243009762508495], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.9016703162565345, travel: 3.648601952501699}}
  - {name: "mover-2", center: [27.984741580749066, -1.500205057594344], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.7735034594463782, travel: 3.000410115188688}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 60
  stop_on_collision: false
planners: {}
