# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "dense-29"
seed: 29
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
  - {name: "block-1", center: [15.615752078611958, 2.3977346297574624], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-1", center: [15.62476818803232, -1.816064077547579], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [15.752283192138249, 5.406860523157561], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [17.948730401549316, 5.498112055809287], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [18.276375508724264, -5.639610085163834], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "wall-right", center: [19, -7.14005792999828], size: [44, 0.5], yaw_deg: 0}
  - {name: "wall-left", center: [19, 7.14005792999828], size: [44, 0.5], yaw_deg: 0}
  - {name: "block-5", center: [19.482235694224933, 2.4949265973959385], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [20.27253570322924, -2.429004268554256], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [20.50059347402304, -5.559580894057303], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [20.915461267201085, 5.265405010493177], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [22.131990599500618, 1.6892924831201181], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [22.638455169936144, -5.404237419946159], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [22.77066819528602, 5.405485452010722], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [23.2322333286146, -2.435064653300942], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [24.44552889202423, -5.414557607765526], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-13", center: [24.796012747090845, 5.3832958563227535], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-14", center: [25.57609162090429, -2.5242850864587028], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-15", center: [26.449553970891184, 2.4442776094413885], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-16", center: [26.881263495654217, 5.3559787499594735], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-17", center: [27.08450711998812, -5.421080118378271], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-18", center: [29.465136847625626, 5.389697983469166], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-19", center: [29.55184687547861, -5.561264549358625], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-3", center: [29.64183787294051, -1.7449432815648172], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-20", center: [31.295327917407608, 2.378026255175965], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-21", center: [32.02924054845471, 5.556897935213266], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-22", center: [32.41330651915219, -5.50037849942669], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [17.864643957079643, -1.816064077547579], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.833219204884042, travel: 2.356122007545859}}
  - {name: "mover-2", center: [24.604946525490725, 1.6892924831201181], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.9359865857414229, travel: 2.2293504131183983}}
  - {name: "mover-3", center: [32.256066556217114, -1.7449432815648172], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.678398076956784, travel: 2.2850012115630975}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 63
  stop_on_collision: false
planners: {}
