# Robustness: every planner on 39 varied scenes of the `robust` family (three of each of its 13
# kinds, round robin by seed: arc, l_turn, chicane, gap, parking, walls, clutter, long_route,
# hairpin, facing_block, narrow_view, crossing, slalom), with robots, sensors, control rates and
# frames drawn per scene (include/occnav/scenegen/robust_generator.hpp). The scenes are built
# without regard to any planner. Table: occnav table DB --layout robustness
name: robustness
description: robustness — six planners on 39 varied generated scenes (bends, turns, gaps, parking, clutter, hairpins, reversing, narrow views, rotated frames)
planners: [tracker, mpc-best, mpc-worst, cmpc0, cmpc, control-tree]
scenarios:
  - generate:
      family: robust
      count: 39
      first_seed: 1
seeds: [1]
wall_clock_limit: 300   # s per episode
