name: crossing-seed
planners: [cmpc, mpc-worst]
scenarios:
  - generate:
      family: crossing
      seeds: {from: 3, to: 5}
      params: {length: 40, width: 18, pairs: 3, alternate: false, offset_min: 0.8, offset_max: 1.0, behind_min: 0.7, behind_max: 1.1, spacing_min: 9.5, speed_min: 0.6, speed_max: 1.0, trigger: 2.0, block: 1.5, clearance: 4.0, open_width: 7.0, open_margin: 3.5, density: 0.05, gap: 0.3, start_clear: 8, goal_clear: 4, time_limit: 50}
seeds: [1, 2]
grid:
  planner.consensus_steps: [0, 8]
wall_clock_limit: 60
