# The CI regression gate's suite: small, fast, deterministic. The test suite runs it and
# `occnav check` against baselines/quick.json (tests/cmake/sweep_gate.cmake). Regenerate the
# baseline after an intended change: occnav check DB --baseline baselines/quick.json --update
name: quick
description: regression gate — CMPC, single-hypothesis MPC with risk regions and the tracker on 2 small corridors and 2 short crossings
planners: [cmpc, mpc-worst, tracker]
scenarios:
  - generate:
      family: corridor
      count: 2
      first_seed: 1
      params: {length: 20, width: 7, density: 0.1, movers: 1, time_limit: 20}
  - generate:
      family: crossing
      count: 2
      first_seed: 1
      params: {length: 24, pairs: 1, time_limit: 25}
seeds: [1]
wall_clock_limit: 120
