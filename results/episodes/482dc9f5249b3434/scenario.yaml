# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "dense-65"
seed: 65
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
  - {name: "block-1", center: [14.849162192951734, -6.78281307071738], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [15.116936183688816, 3.919149181825506], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [16.090257045832487, -3.945339611131093], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [17.448255328069017, -6.579991100028547], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-1", center: [17.653776922547255, 1.4525284178814553], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [17.94827263344953, 3.884668806960841], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [18.58031888095144, 6.7101325049581835], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [18.626172513234522, -4.053354501253022], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "wall-right", center: [19, -8.473765037168524], size: [44, 0.5], yaw_deg: 0}
  - {name: "wall-left", center: [19, 8.473765037168524], size: [44, 0.5], yaw_deg: 0}
  - {name: "block-8", center: [19.33675595485433, -6.638521373125182], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [20.412461485778415, 4.059882417107792], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [20.628090126581895, -4.06112633671498], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [22.097735820752337, -6.804476569451907], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [22.502229903723073, 3.810422111307165], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-13", center: [22.584516114523144, 6.693754146209953], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-14", center: [23.336763884317556, -3.8168484499160735], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [23.97889789186259, -1.4921415782275655], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-15", center: [24.109466371779607, -6.898037172885579], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-16", center: [25.1391609787379, 3.8883297084036346], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-17", center: [25.344964101186523, -3.921940645045053], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-18", center: [25.923354565962267, -6.899070015137488], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-19", center: [27.443268269803152, 4.031330893916978], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-20", center: [27.60213544488414, 6.753627932408638], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-21", center: [28.01066385324462, -3.830930386913406], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-22", center: [28.894396304478683, -6.644603459120868], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-23", center: [29.77166858841325, 6.759100095691329], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-24", center: [29.8281643646097, -3.8261365478322205], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-25", center: [29.8951931607926, 3.753501497849758], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-3", center: [30.168259350319037, 1.515580187816623], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-26", center: [31.410366038556162, -6.924120499731998], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-27", center: [31.859693314256134, 3.8355235217641632], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-28", center: [32.29149469740095, 6.9623168589262905], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [19.94002287699728, 1.4525284178814553], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.9256490020710229, travel: 3.3262934550499796}}
  - {name: "mover-2", center: [26.533766800912343, -1.4921415782275655], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.9294097589033157, travel: 3.36590661539609}}
  - {name: "mover-3", center: [32.61090065774022, 1.515580187816623], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.8507555835719711, travel: 3.3893452249851475}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 63
  stop_on_collision: false
planners: {}
