# Bad suite: `.nan` as the wall-clock limit.
# expect-line: 11
# expect-text: wall_clock_limit
name: bad-suite
planners: [tracker]
scenarios:
  - file: ../../../../scenarios/corridor.yaml
seeds: [1, 2]
grid:
  planner.lookahead: [1.0, 2.0]
wall_clock_limit: .nan
