# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "dense-44"
seed: 44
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
  - {name: "block-1", center: [15.360211704200916, -2.8153858467836947], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-1", center: [16.430257732915887, 1.4922807599516177], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [17.20265091541601, -2.7372151746107916], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [17.426946068498722, -5.587221263613981], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [18.634191342442264, 5.602633247530801], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "wall-right", center: [19, -7.352855867937713], size: [44, 0.5], yaw_deg: 0}
  - {name: "wall-left", center: [19, 7.352855867937713], size: [44, 0.5], yaw_deg: 0}
  - {name: "block-5", center: [19.56985797629347, -2.6196322547336717], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [19.571526923219565, -5.59725334168526], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [22.240157203496548, -5.664954873772838], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [22.825832347320745, 2.8991650129274236], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [23.245035171377875, 5.594208032159776], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [23.887538012486367, -1.7752709033003815], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [25.072014450648524, -5.654125510144405], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [25.19702373388402, 2.7729427863975316], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [27.297626226923803, -5.50111086667666], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-13", center: [27.705348351348874, 5.634895846430188], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-14", center: [29.614527221662453, -5.517044734573901], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-3", center: [29.89942776596585, -1.7235089841835518], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-15", center: [29.9937092332931, 2.822576151679593], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-16", center: [30.64312874828021, 5.568359270093406], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-17", center: [32.05704172131347, 2.8631337563610675], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-18", center: [32.498226020517876, -5.73051212140489], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-19", center: [33.22758869885067, 5.8017399646218974], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [19.095279193328366, 1.4922807599516177], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.7918311818448641, travel: 2.2451366278893303}}
  - {name: "mover-2", center: [26.498349890138826, -1.7752709033003815], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.7399210421167578, travel: 2.528126771238094}}
  - {name: "mover-3", center: [32.528948491882645, -1.7235089841835518], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.6875009562785241, travel: 2.4763648521212644}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 63
  stop_on_collision: false
planners: {}
