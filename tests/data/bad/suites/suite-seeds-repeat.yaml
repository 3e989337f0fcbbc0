# Bad suite: a seed listed twice.
# expect-line: 8
# expect-text: repeat
name: bad-suite
planners: [tracker]
scenarios:
  - file: ../../../../scenarios/corridor.yaml
seeds: [1, 2, 1]
grid:
  planner.lookahead: [1.0, 2.0]
wall_clock_limit: 60
