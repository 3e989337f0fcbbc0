# Bad suite: a grid key without `planner.`.
# expect-line: 10
# expect-text: planner.KEY
name: bad-suite
planners: [tracker]
scenarios:
  - file: ../../../../scenarios/corridor.yaml
seeds: [1, 2]
grid:
  lookahead: [1.0, 2.0]
wall_clock_limit: 60
