# Bad suite: a generated field so large and dense that placing it would take minutes.
# expect-line: 7
# expect-text: placement tests
name: bad-suite
planners: [tracker]
scenarios:
  - generate: {family: corridor, count: 1, params: {length: 500, width: 50, density: 0.6}}
seeds: [1, 2]
grid:
  planner.lookahead: [1.0, 2.0]
wall_clock_limit: 60
