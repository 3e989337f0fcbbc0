# Bad suite: an empty planner list.
# expect-line: 5
# expect-text: planners
name: bad-suite
planners: []
scenarios:
  - file: ../../../../scenarios/corridor.yaml
seeds: [1, 2]
grid:
  planner.lookahead: [1.0, 2.0]
wall_clock_limit: 60
