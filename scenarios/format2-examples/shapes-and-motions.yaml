# Format 2 example: an obstacle of each shape, a mover of each motion, each kind of trigger, a
# shared trigger, a goal region with a heading condition and an `expect:` block.
# README.md ("Scenario format 2") documents every key.
format: 2
name: format2-shapes-and-motions
seed: 1
robot:
  start: {x: 0, y: 0, theta_deg: 0}
  goal: {box: {center: [34, 0], size: [3, 2.5]}, heading_deg: 0, heading_tolerance_deg: 30}
sensor:
  range: 12
  fov_deg: 120
  visibility: boundary          # seen when the ray to any sampled boundary point hits it first
reference_path:
  - [0, 0]
  - [34, 0]
obstacles:
  - name: pillar                # circle
    center: [8, 2.2]
    shape: {kind: circle, radius: 0.5}
  - name: building              # convex polygon, vertices in the obstacle's frame
    center: [15, 3.2]
    shape: {kind: polygon, vertices: [[-1.5, -1], [1.5, -1], [1.5, 1], [-1.5, 1.5]]}
  - name: kerb                  # wall: a polyline with a thickness (no center: world coordinates)
    shape: {kind: wall, thickness: 0.2, points: [[2, -2.5], [20, -2.5], [26, -3.5], [36, -3.5]]}
  - name: crate                 # box (format 1's only shape)
    center: [22, 2.6]
    shape: {kind: box, size: [1.5, 1.5]}
  - name: walker                # the paper's lateral mover, started when the robot is 2 m away
    center: [23.9, 2.6]
    size: [0.6, 0.6]
    motion: {kind: lateral, velocity: -0.8, travel: 4.0}
    trigger: {kind: distance, distance: 2.0}
  - name: cyclist               # constant velocity (oncoming), on a timer
    center: [40, -1.2]
    shape: {kind: circle, radius: 0.4}
    motion: {kind: velocity, velocity: [-1.0, 0], duration: 20}
    trigger: {kind: time, time: 2.0}
  - name: cart                  # waypoint trajectory with headings; stop-and-go (a repeated point)
    shape: {kind: box, size: [1.0, 0.6]}
    motion:
      kind: trajectory
      times: [0, 3, 5, 8]
      points: [[28, 4], [28, 1.5], [28, 1.5], [28, 4]]
      heading_deg: [-90, -90, -90, 90]
    trigger: crossing           # shared with `child`
  - name: child                 # released by the same shared trigger as `cart`
    center: [12, -1.6]
    shape: {kind: circle, radius: 0.25}
    motion: {kind: velocity, velocity: [0, 0.5], duration: 2}
    trigger: crossing
  - name: dog                   # starts when it first becomes visible
    center: [30, -2.2]
    shape: {kind: circle, radius: 0.3}
    motion: {kind: velocity, velocity: [0, 0.6], duration: 3}
    trigger: {kind: visible}
  - name: gate                  # starts when the robot comes within 3 m of a point
    center: [18, -1.8]
    shape: {kind: box, size: [0.8, 0.4]}
    motion: {kind: velocity, velocity: [0, -0.3], duration: 1.5}
    trigger: {kind: point, point: [14, 0], distance: 3}
triggers:
  crossing: {kind: region, center: [10, 0], size: [2, 4]}   # the robot's centre enters this box
sim:
  time_limit: 40
expect: {collision: false}
