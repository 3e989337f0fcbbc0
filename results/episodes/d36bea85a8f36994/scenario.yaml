# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.
name: "paper"
seed: 1
robot:
  length: 0.8
  width: 0.4
  wheelbase: 0.5
  max_steer_deg: 35
  max_steer_rate_deg: 115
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
  - {name: "Obs1", center: [9.5, 4.5], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "Obs2", center: [12, -7], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "Obs3", center: [15.5, 1.65], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "Obs4", center: [17.9, 1.65], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: -0.8, travel: 3.3}}
  - {name: "Obs5", center: [13.5, 5.5], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "Obs6", center: [19.5, 6.5], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "Obs7", center: [25.5, -1.65], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "Obs8", center: [27.9, -1.65], size: [1.5, 1.5], yaw_deg: 0, motion: {trigger_distance: 2, velocity: 0.7, travel: 3.3}}
  - {name: "Obs9", center: [22.5, -5], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "Obs10", center: [31.5, 6], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "Obs11", center: [34, -5.5], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "Obs12", center: [17, -8], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "Obs13", center: [24, 7.5], size: [1.5, 1.5], yaw_deg: 0}
  - {name: "Obs14", center: [29.5, -5], size: [1.5, 1.5], yaw_deg: 0}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 40
  stop_on_collision: false
planners: {}
