# A small quick-test scenario: a straight 20 m route past one static occluder (Obs1) that hides
# one mover (Obs2). When the robot's centre comes within 2 m of Obs2's box (at x ≈ 7.5) Obs2
# crosses the route to the right at 0.8 m/s, so a planner blind to it (tracker) is hit, and one
# that brakes can let it pass. All values are chosen (see scenarios/paper.yaml for every key).
name: corridor
seed: 1
robot:
  start: {x: 0.0, y: 0.0, theta_deg: 0}
  goal: {x: 20.0, y: 0.0}
sensor: {range: 12.0, fov_deg: 120}
obstacles:
  # Occluder, left of the route (box spans x 7.25 .. 8.75, y 1.1 .. 2.6).
  - {name: Obs1, center: [8.0, 1.85]}
  # Hidden mover 0.4 m behind it; crosses to y = -2.15 and stops there.
  - name: Obs2
    center: [9.9, 1.85]
    motion: {trigger_distance: 2.0, velocity: -0.8, travel: 4.0}
sim: {physics_rate: 100, control_rate: 10, time_limit: 20, stop_on_collision: false}
