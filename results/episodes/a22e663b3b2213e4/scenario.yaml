# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "dense-4"
seed: 4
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
  goal: {x: 38, y: 0}
  goal_tolerance: 0.5
sensor:
  range: 12
  fov_deg: 120
reference_path:
  - [0, 0]
  - [38, 0]
default_obstacle_size: [1.5, 1.5]
obstacles:
  - {name: "block-1", center: [15.074080440695521, -5.8743845896698925], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-1", center: [16.10326380840667, 1.4526719258091139], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [16.24096645707774, 6.019130798196218], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [17.691693233837555, -3.1984170099758424], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [18.627990285046003, 6.041628266720423], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "wall-right", center: [19, -7.752745773285735], size: [44, 0.5], yaw_deg: 0}
  - {name: "wall-left", center: [19, 7.752745773285735], size: [44, 0.5], yaw_deg: 0}
  - {name: "block-5", center: [20.486671211946145, -6.116991691416226], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [20.546009498080544, -3.10129601423384], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [22.861954927331585, 6.054140886896026], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [23.46580777429771, -2.959458364943817], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [23.773297748730553, 1.7027076194241593], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [25.057474242861723, 5.975498907721345], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [25.2381780717458, -5.957838037144133], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [26.067202393925214, -3.296467693203879], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [27.20989133586644, 6.02202528973675], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-13", center: [27.9241878353422, 3.2304563747266375], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-14", center: [28.738605215557556, -3.064629107348091], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-15", center: [29.821067009619803, 6.219317334390581], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-3", center: [30.153195285229764, 1.566536941441048], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-16", center: [30.61818359998815, -6.21214337432637], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-17", center: [31.033338249556657, -3.0075976767761037], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-18", center: [32.23637339734862, 6.099480337875231], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-19", center: [32.85500557082165, -5.869387783308341], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-20", center: [32.85658275629929, -2.9743002388672957], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [18.657364286449614, 1.4526719258091139], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.7079531604199378, travel: 2.605417699094849}}
  - {name: "mover-2", center: [25.901667213548148, 1.7027076194241593], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.6551260206881487, travel: 2.8554533927098946}}
  - {name: "mover-3", center: [32.256360087702866, 1.566536941441048], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.9734682379442353, travel: 2.7192827147267833}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 63
  stop_on_collision: false
planners: {}
