# Bad scenario: format 2: a speed profile with a negative scale.
# expect-line: 21
# expect-text: obstacles[3].motion.profile.scale[1]
# expect-text: -0.5
format: 2
name: bad-example-2
robot:
  start: {x: 0.0, y: 0.0, theta_deg: 0}
  goal: {x: 20.0, y: 0.0}
obstacles:
  - name: pillar
    center: [8.0, 2.0]
    shape: {kind: circle, radius: 0.5}
  - name: block
    center: [12.0, 2.5]
    shape: {kind: polygon, vertices: [[-1, -1], [1, -1], [1, 1], [-1, 1]]}
  - name: kerb
    shape: {kind: wall, thickness: 0.2, points: [[0, -2], [20, -2]]}
  - name: walker
    center: [14.0, 2.0]
    motion: {kind: velocity, velocity: [0, -0.8], duration: 4, profile: {times: [0, 1], scale: [1, -0.5]}}
    trigger: {kind: time, time: 1.0}
  - name: cart
    motion: {kind: trajectory, times: [0, 2, 4], points: [[16, 3], [16, 1], [17, 1]]}
    trigger: go
triggers:
  go: {kind: region, center: [10, 0], size: [2, 2]}
expect: {collision: false, success: true}
