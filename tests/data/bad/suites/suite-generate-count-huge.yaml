# Bad suite: a generator asked for 10^9 scenes.
# expect-line: 7
# expect-text: count
name: bad-suite
planners: [tracker]
scenarios:
  - generate: {family: corridor, count: 1000000000}
seeds: [1, 2]
grid:
  planner.lookahead: [1.0, 2.0]
wall_clock_limit: 60
