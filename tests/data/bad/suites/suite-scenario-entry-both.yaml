# Bad suite: a scenario entry with both `file` and `generate`.
# expect-line: 7
# expect-text: not both
name: bad-suite
planners: [tracker]
scenarios:
  - {file: ../../../../scenarios/corridor.yaml, generate: {count: 1}}
seeds: [1, 2]
grid:
  planner.lookahead: [1.0, 2.0]
wall_clock_limit: 60
