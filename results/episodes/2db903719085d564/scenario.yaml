# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "crossing-84"
seed: 84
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
  - {name: "block-1", center: [10.583430632881761, 8.10356819694891], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-2", center: [13.566162792287514, -9.164966751714232], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-3", center: [14.725328269949587, 5.716326303698599], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-1", center: [16.4488638084312, 1.4548500322565245], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-4", center: [17.913866286515457, 9.053893497132455], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-5", center: [17.914748457260856, 6.475486153796798], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-6", center: [21.37267604177939, 8.85309489370435], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-7", center: [22.183217704997624, 6.837519658858247], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-8", center: [26.577329048596404, 9.057485919246762], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-9", center: [26.721204463196425, -6.600005517267639], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "occluder-2", center: [28.014226066416036, -1.7485693668583855], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-10", center: [29.709012672001194, -7.8136616529932965], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-11", center: [30.092448637080423, 8.606619179724824], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "block-12", center: [31.834073625283615, -5.5194526952784155], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "mover-1", center: [19.07174073673747, 1.4548500322565245], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.8243240797007183, travel: 2.909700064513049}}
  - {name: "mover-2", center: [30.431740990963096, -1.7485693668583855], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.9767984538307781, travel: 3.497138733716771}}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 60
  stop_on_collision: false
planners: {}
