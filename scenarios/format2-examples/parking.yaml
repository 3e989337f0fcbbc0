# Format 2 example: park in a bay between two cars (a polygon goal region with a heading
# condition), past an L-shaped building (two convex polygons) and a pedestrian on a timer.
format: 2
name: format2-parking
robot:
  start: {x: 0, y: 0, theta_deg: 0}
  goal: {polygon: [[17, 2.5], [19, 2.5], [19, 5.5], [17, 5.5]], heading_deg: 90, heading_tolerance_deg: 45}
reference_path:
  - [0, 0]
  - [14, 0]
  - [18, 1.5]
  - [18, 4]
obstacles:
  - name: building-long         # an L-shaped building as two convex polygons (world coordinates)
    shape: {kind: polygon, vertices: [[4, -4], [12, -4], [12, -2.5], [4, -2.5]]}
  - name: building-foot
    shape: {kind: polygon, vertices: [[10, -2.5], [12, -2.5], [12, -1.6], [10, -1.6]]}
  - name: car-left
    center: [15.8, 4]
    shape: {kind: box, size: [1.2, 2.6]}
  - name: car-right
    center: [20.2, 4]
    shape: {kind: box, size: [1.2, 2.6]}
  - name: pedestrian
    center: [9, 3]
    shape: {kind: circle, radius: 0.25}
    motion: {kind: trajectory, times: [0, 4], points: [[9, 3], [9, -1.2]]}
    trigger: {kind: time, time: 1.5}
sim:
  time_limit: 40
