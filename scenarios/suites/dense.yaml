# Obstacle-dense scenes of the paper's kind (Section V-A, Fig. 3): every planner on 20 scenes of
# the `dense` family (include/occnav/scenegen/dense_generator.hpp): 1.5 m blocks in rows on both
# sides of a straight 38 m route from x = 14 m (entered at ≈ 8 s) to x = 34 m, a lane of 3–6 m
# between the rows (drawn per scene), three occluders jutting into the lane 0.7–1.1 m from the
# route, each hiding a mover that crosses the lane at 0.6–1.0 m/s once the robot is within 2 m.
# The scenes are built without regard to any planner. Tables:
#   occnav table DB --layout robustness    (goal, collisions, stalls, fallbacks)
#   occnav table DB                        (Table I columns)
name: dense
description: dense — six planners on 20 obstacle-dense scenes of the paper's kind (rows of blocks by a 3–6 m lane, hidden movers triggered within 2 m)
planners: [tracker, mpc-best, mpc-worst, cmpc0, cmpc, control-tree]
scenarios:
  - generate:
      family: dense
      count: 20
      first_seed: 1
seeds: [1]
wall_clock_limit: 300   # s per episode
