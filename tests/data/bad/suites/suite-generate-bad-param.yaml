# Bad suite: a generator parameter out of range.
# expect-text: length
name: bad-suite
planners: [tracker]
scenarios:
  - generate: {count: 2, params: {length: 1e9}}
seeds: [1, 2]
grid:
  planner.lookahead: [1.0, 2.0]
wall_clock_limit: 60
