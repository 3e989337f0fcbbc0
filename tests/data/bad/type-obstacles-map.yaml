# Bad scenario: obstacles given as a map.
# expect-line: 17
# expect-text: 'obstacles'
# expect-text: expected a list
name: bad-example
robot:
  length: 0.8
  width: 0.4
  wheelbase: 0.5
  v_ref: 1.8
  start: {x: 0.0, y: 0.0, theta_deg: 0}
  goal: {x: 20.0, y: 0.0}
sensor:
  range: 12.0
  fov_deg: 120
obstacles:
  Obs1: {center: [8.0, 2.0]}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 20
  stop_on_collision: false
