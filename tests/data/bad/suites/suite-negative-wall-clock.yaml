# Bad suite: a negative wall-clock limit.
# expect-line: 11
# expect-text: -5
name: bad-suite
planners: [tracker]
scenarios:
  - file: ../../../../scenarios/corridor.yaml
seeds: [1, 2]
grid:
  planner.lookahead: [1.0, 2.0]
wall_clock_limit: -5
