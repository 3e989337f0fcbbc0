# Bad suite: 100000 generated scenes x 100 seeds x 2 grid points (limit 10^6 cases).
# expect-text: limit is 1000000
name: bad-suite
planners: [tracker]
scenarios:
  - generate: {family: corridor, count: 100000}
seeds: {from: 1, to: 100}
grid:
  planner.lookahead: [1.0, 2.0]
wall_clock_limit: 60
