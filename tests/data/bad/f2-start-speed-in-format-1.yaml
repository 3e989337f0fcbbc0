# Bad scenario: a format 2 key (start.speed) in a format 1 file.
# expect-line: 11
# expect-text: robot.start
# expect-text: speed
name: bad-example
robot:
  length: 0.8
  width: 0.4
  wheelbase: 0.5
  v_ref: 1.8
  start: {x: 0.0, y: 0.0, theta_deg: 0, speed: 1}
  goal: {x: 20.0, y: 0.0}
sensor:
  range: 12.0
  fov_deg: 120
obstacles:
  - {name: Obs1, center: [8.0, 2.0]}
  - name: Obs2
    center: [10.0, 2.0]
    motion: {trigger_distance: 2.0, velocity: -0.8, travel: 3.5}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 20
  stop_on_collision: false
