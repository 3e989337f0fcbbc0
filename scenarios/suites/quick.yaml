# The CI regression gate's suite: small, fast, deterministic. The test suite runs it and
# `occnav check` against baselines/quick.json (tests/cmake/sweep_gate.cmake).
name: quick
description: regression gate — every CMPC-family planner and the tracker on the paper scene and 3 small corridors
planners: [cmpc, cmpc0, mpc-best, mpc-worst, tracker]
scenarios:
  - file: ../paper.yaml
  - generate:
      family: corridor
      count: 3
      first_seed: 1
      params: {length: 20, width: 7, density: 0.1, movers: 1}
seeds: [1]
wall_clock_limit: 120
