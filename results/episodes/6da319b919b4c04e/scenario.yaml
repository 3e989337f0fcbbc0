# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "crossing-13"
seed: 13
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
  - {name: "occluder-1", center: [10.047886297274044, -1.5483119270597527], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-1", center: [13.454183651288892, -6.955625199628762], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [20.56623646246681, 8.717301584290775], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [22.362572868098184, -8.182013954617105], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [23.0878856726312, 7.510192103808284], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [25.09297999233002, 8.821898131912715], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [26.27310099578327, -8.814487188164556], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [27.050231795990708, 7.857690998959351], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [28.39047194744284, 1.8197898672217134], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [29.409302134627463, 8.367278258495173], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [32.120659620415395, 7.566195721789535], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [33.56354215692576, 4.606169148452119], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [33.959320518871294, -8.81227768505153], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [34.135592749542674, 8.898624699348575], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [12.677251987969937, -1.5483119270597527], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.7759406611178805, travel: 3.0966238541195055}}
  - {name: "mover-2", center: [30.77944001129731, 1.8197898672217134], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.8709060244722255, travel: 3.639579734443427}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 60
  stop_on_collision: false
planners: {}
