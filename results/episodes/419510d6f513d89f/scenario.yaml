# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "crossing-37"
seed: 37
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
  - {name: "block-1", center: [8.80558584892801, -9.21310898976359], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [10.663973607555187, 8.099418877276566], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [11.84019907476684, -9.144307958903862], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [13.0524467092099, -4.742857431367951], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [15.052941086467897, -7.716426016480639], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-1", center: [17.178580794717117, -1.7212567932563325], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [20.134309537097213, 8.754009469019149], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [21.282197979187348, -7.217569446698999], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [25.689517804708057, 7.408201437318786], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [27.272087103393204, 1.7490791689462433], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [27.69288237695302, 6.507105325014879], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [29.862810539561455, 4.838021398907984], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [30.5625388713232, 8.688274030645498], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [33.41249001155883, -8.844903566713285], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [19.390733606742213, -1.7212567932563325], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.8519789767822114, travel: 3.442513586512665}}
  - {name: "mover-2", center: [29.417815028413603, 1.7490791689462433], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.7254403939186088, travel: 3.4981583378924865}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 60
  stop_on_collision: false
planners: {}
