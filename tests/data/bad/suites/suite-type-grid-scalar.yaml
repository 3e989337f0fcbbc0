# Bad suite: grid values given as a scalar.
# expect-line: 10
# expect-text: grid values must be a list
name: bad-suite
planners: [tracker]
scenarios:
  - file: ../../../../scenarios/corridor.yaml
seeds: [1, 2]
grid:
  planner.lookahead: 1.0
wall_clock_limit: 60
