# Bad suite: a negative seed.
# expect-line: 8
# expect-text: -2
name: bad-suite
planners: [tracker]
scenarios:
  - file: ../../../../scenarios/corridor.yaml
seeds: [1, -2]
grid:
  planner.lookahead: [1.0, 2.0]
wall_clock_limit: 60
