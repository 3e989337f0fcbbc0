# The paper's simulated scene (Zheng et al., occlusion-aware CMPC, Section V-A and Fig. 3),
# reconstructed for occnav.
#
# FROM THE PAPER: robot footprint 800 mm x 400 mm; obstacles are 1500 mm x 1500 mm blocks, some
# static, some dynamic; dynamic blocks start moving laterally at 0.6–1.0 m/s once the robot is
# within 2 m; some dynamic blocks are hidden in the occluded region behind a static block ("Obs3"
# in Fig. 3); reference speed 1.8 m/s. The snapshots show the robot entering the obstacle-dense
# area at t = 8 s and approaching Obs3 at t = 10 s.
#
# CHOSEN HERE (the paper gives no coordinates): the route runs along +x from (0, 0) to (36, 0)
# through an obstacle field between x = 8 and x = 34 m, so at 1.8 m/s the robot enters it at about
# t = 5 s and reaches Obs3 (x = 15.5 m) at about t = 9 s, as in Fig. 3. Two occluders stand close
# to the route on alternate sides, Obs3 on the left (box 0.9 m from the route's centre line) and
# Obs7 on the right, each hiding a mover parked 0.9 m behind it (Obs4, Obs8) from the start pose
# and from the route until the robot is about 1 m before the occluder. Once triggered (2 m) the
# movers cross the route (travel 3.3 m) at 0.8 and 0.7 m/s. The other blocks stand 3.75 m or
# more from the route, with passages of at least 1.6 m between static blocks, and the side of the
# route opposite each occluder is kept open for about 6 m: a planner that respects risk regions has to keep
# about 3.8 m from an occluder's centre at 1.8 m/s (eqs. centers, risk_radius with
# v_obs,max = 1 m/s), so it swings out there, which is the behaviour the paper reports for the
# single-hypothesis MPC with risk regions. Checked by tests/unit/scenario/paper_scene_test.cpp: a
# planner blind to the movers (`tracker`, at 1.0, 1.8 or 2.5 m/s on y = 0) is hit by each; a
# planner that brakes or swerves can pass. Vehicle limits, sensor and timing values not given in
# the paper are chosen and marked "chosen" below.
#
# Units: metres, seconds, m/s, m/s^2, Hz; angles in degrees in this file (keys ending in _deg),
# radians inside occnav. Every key except those marked "required" may be omitted; the default
# is then the value given in the comment. Unknown keys are errors.

name: paper            # required: scenario name used in results and tables (non-empty string)
seed: 1                # seed for anything random in the episode (non-negative integer; default 1)

robot:                 # required: the simulated car (kinematic Ackermann / bicycle model)
  length: 0.8          # footprint along the heading, m (paper: 800 mm; default 0.8)
  width: 0.4           # footprint across, m (paper: 400 mm; default 0.4)
  wheelbase: 0.5       # rear to front axle, m, at most length (chosen; default 0.5)
  max_steer_deg: 35    # steering-angle limit |delta|, deg, in (0, 89] (chosen; default 34.4 = 0.6 rad)
  max_steer_rate_deg: 115  # steering-rate limit, deg/s (chosen; default 114.6 = 2 rad/s)
  max_speed: 2.5       # forward speed limit, m/s (chosen; default 2.5)
  min_speed: 0.0       # lowest speed, m/s; negative allows reversing (chosen; default 0)
  max_accel: 2.0       # acceleration limit, m/s^2 (chosen; default 2)
  max_decel: 4.0       # braking limit, positive, m/s^2 (chosen; default 4)
  v_ref: 1.8           # reference (cruise) speed, m/s, at most max_speed (paper: 1.8; default 1.8)
  start:               # required: start pose, at rest; its footprint must not touch an obstacle
    x: 0.0             # required, m
    y: 0.0             # required, m
    theta_deg: 0       # heading, deg, counter-clockwise from +x (default 0)
  goal:                # required: goal position; must not be inside an obstacle
    x: 36.0            # required, m (chosen: 36 m ahead)
    y: 0.0             # required, m
  goal_tolerance: 0.5  # success when the robot's centre is this close to the goal, m (default 0.5)

sensor:                # range-and-angle sensor; visibility per the paper's Assumption 1
  range: 12.0          # m (chosen; default 12)
  fov_deg: 120         # full field of view centred on the heading, deg, in (0, 360] (chosen; default 120)

# Polyline the metrics measure "lateral" against and the tracker follows: a list of [x, y], at
# least two points. Default: the straight line from start to goal (given explicitly here).
reference_path:
  - [0.0, 0.0]
  - [36.0, 0.0]

# Size [w, h] (m) of obstacles that give no `size`, and of the obstacle a planner hypothesises
# behind an occluder (paper: 1.5 m blocks; default [1.5, 1.5]).
default_obstacle_size: [1.5, 1.5]

# Obstacles: boxes. Each entry:
#   name: required, unique, non-empty
#   center: required, [x, y] in m
#   size: [w, h] full extents along the box's own axes, m (default: default_obstacle_size)
#   yaw_deg: rotation, deg (default 0)
#   motion: present for a dynamic obstacle (absent: static). It starts when the distance from
#     the robot's centre to the obstacle's box falls to trigger_distance, then moves along the
#     lateral axis (the left normal of the reference path; here +y) at `velocity` until it has
#     covered `travel`, and stops there.
#       trigger_distance: m, >= 0 (paper: 2; default 2)
#       velocity: signed lateral speed, m/s, non-zero; negative moves right (paper: 0.6–1.0; default 0.8)
#       travel: m, > 0 (chosen; default 4)
# Names follow the paper's Obs1, Obs2, Obs3 ...; Obs3/Obs4 and Obs7/Obs8 are the occluder/mover
# pairs of Fig. 3. All sizes are the paper's 1.5 m x 1.5 m.
obstacles:
  - {name: Obs1, center: [9.5, 4.5]}
  - {name: Obs2, center: [12.0, -7.0]}
  # Obs3: the occluder of Fig. 3 (box spans y 0.9 .. 2.4); hides Obs4 until the robot is at x ≈ 14.5.
  - {name: Obs3, center: [15.5, 1.65]}
  # Obs4: hidden mover 0.9 m behind Obs3. Triggered when the robot's centre is 2 m from its box
  # (x ≈ 15.4 on the route), it crosses the route to the right (-y) at 0.8 m/s and stops at
  # y = -1.65, in the open space right of the route.
  - name: Obs4
    center: [17.9, 1.65]
    motion: {trigger_distance: 2.0, velocity: -0.8, travel: 3.3}
  - {name: Obs5, center: [13.5, 5.5]}
  - {name: Obs6, center: [19.5, 6.5]}
  # Obs7: occluder of the second mover, right of the route (box spans y -2.4 .. -0.9).
  - {name: Obs7, center: [25.5, -1.65]}
  # Obs8: hidden mover 0.9 m behind Obs7. Triggered at x ≈ 25.4, it crosses to the left (+y) at
  # 0.7 m/s and stops at y = +1.65.
  - name: Obs8
    center: [27.9, -1.65]
    motion: {trigger_distance: 2.0, velocity: 0.7, travel: 3.3}
  - {name: Obs9, center: [22.5, -5.0]}
  - {name: Obs10, center: [31.5, 6.0]}
  - {name: Obs11, center: [34.0, -5.5]}
  - {name: Obs12, center: [17.0, -8.0]}
  - {name: Obs13, center: [24.0, 7.5]}
  - {name: Obs14, center: [29.5, -5.0]}

sim:
  physics_rate: 100    # vehicle integration and Box2D step, Hz, in (0, 10000] (chosen; default 100)
  control_rate: 10     # planner calls, Hz; physics_rate must be an integer multiple (chosen; default 10)
  time_limit: 40       # episode length limit, s, in (0, 3600] (chosen; default 40)
  stop_on_collision: false  # end the episode at the first contact (default false: go on, as the
                            # paper reports every metric for the planners that collided too)

# Planner parameter overrides: {<planner name or "*">: {<key>: <value>}}. A value is a number, a
# list of numbers, true/false (stored as 1/0) or a string. "*" applies to every planner that
# declares the key; a named planner's entry wins over "*". Keys are checked against the
# planner's declared parameters when the planner is made (an unknown key is an error that names
# this file and line). Empty here: the paper's settings are the planners' defaults.
planners: {}
