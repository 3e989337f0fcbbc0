# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "crossing-92"
seed: 92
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
  - {name: "block-1", center: [9.317316217424471, -5.87595435426078], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-1", center: [10.567759126689737, -1.6430023998689278], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [11.385417192637759, -6.5216816339473445], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [19.47186549608525, 6.659916791203303], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [19.574566981452694, 1.5656404484219435], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [26.651442245854213, 5.565120208839717], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [28.152083440063926, -5.660065569504027], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [28.194817174353407, -8.76618410242403], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [28.751977091457807, 8.979564975150184], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [30.62475529433413, 4.839471902522548], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [30.639926143564683, -9.100458296025703], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [32.7432209925872, 6.365111217515654], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [33.942857709324514, -7.404915984333443], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [35.13023338950133, 5.824395412261093], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [12.773452763750255, -1.6430023998689278], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.8775450008392911, travel: 3.2860047997378556}}
  - {name: "mover-2", center: [21.6988442619271, 1.5656404484219435], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.97795807932476, travel: 3.131280896843887}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 60
  stop_on_collision: false
planners: {}
