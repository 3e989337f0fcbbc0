# Bad suite: `.nan` as a grid value.
# expect-text: lookahead
name: bad-suite
planners: [tracker]
scenarios:
  - file: ../../../../scenarios/corridor.yaml
seeds: [1, 2]
grid:
  planner.lookahead: [1.0, .nan]
wall_clock_limit: 60
