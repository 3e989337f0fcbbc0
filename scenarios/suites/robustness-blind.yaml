# The robustness scenes with blind points on for the three risk-region planners (risk circles at
# never-seen space out of the field of view and at remembered mover-sized obstacles out of view;
# include/occnav/planning/seen_space.hpp). The references (tracker, mpc-best) run as in
# robustness.yaml so the "safe where a reference is" column has its reference set. README,
# Robustness, pastes its table: occnav table DB --layout robustness. Since blind points became the
# default (blind_points = 2, blind_remembered = 2) this suite runs the defaults with the setting
# spelled out; robustness.yaml with planner_params {blind_points: 0, blind_remembered: 0} is the
# comparison without them.
name: robustness-blind
description: robustness with blind points — the risk-region planners guarding never-seen space outside the field of view
planners: [tracker, mpc-best, mpc-worst, cmpc0, cmpc]
scenarios:
  - generate:
      family: robust
      count: 39
      first_seed: 1
seeds: [1]
planner_params:
  mpc-worst: {blind_points: 2, blind_remembered: 2}
  cmpc0: {blind_points: 2, blind_remembered: 2}
  cmpc: {blind_points: 2, blind_remembered: 2}
wall_clock_limit: 300   # s per episode
