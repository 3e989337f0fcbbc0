# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "dense-2"
seed: 2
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
  - {name: "block-1", center: [14.96424186242462, -5.570621778049495], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-1", center: [15.11530300315813, 1.710587093065193], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [15.69154569501783, 5.6075947159969175], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [15.696902264360212, -2.8594285931255596], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [17.644428070769916, -5.725975591017542], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [18.531263508149262, 5.553234882406031], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "wall-right", center: [19, -7.371587076492732], size: [44, 0.5], yaw_deg: 0}
  - {name: "wall-left", center: [19, 7.371587076492732], size: [44, 0.5], yaw_deg: 0}
  - {name: "block-6", center: [20.52740575639897, -2.651669144836759], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [21.134757977270326, 1.533584646512476], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [21.341091745746997, 5.745227153130717], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [22.489236188446803, -2.628667583261134], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [22.573435545010646, -5.582828343419662], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [23.470549655083992, 5.741428283889471], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [24.606744530727255, -2.8495748146793747], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [25.083217518723593, -5.833260151480683], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-13", center: [25.746431061621465, 2.9250219741164867], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-14", center: [25.788298690393276, 5.504309553597729], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-3", center: [27.18103027354048, -1.7220319345775472], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-15", center: [27.23081914268855, -5.635105540979638], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-16", center: [27.76914162945377, 2.6366249092113136], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-17", center: [29.43216478034659, -5.7212123865940985], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-18", center: [29.653020216641504, 5.539608283281303], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-19", center: [30.57773303619623, 2.917759028366916], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-20", center: [31.357385482602798, -5.791505561896367], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-21", center: [31.577607895656502, 5.560099848009332], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-22", center: [32.5899709616183, 2.958939952837186], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-23", center: [32.969371667580255, -2.750004710565289], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [17.557992066340717, 1.710587093065193], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.8110353308633277, travel: 2.4821741695579247}}
  - {name: "mover-2", center: [23.73912342893425, 1.533584646512476], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.892485614201469, travel: 2.305171723005208}}
  - {name: "mover-3", center: [29.52031461273803, -1.7220319345775472], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.8073385674011687, travel: 2.4936190110702787}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 63
  stop_on_collision: false
planners: {}
