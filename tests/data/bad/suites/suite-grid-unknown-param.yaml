# Bad suite: a grid over a parameter the planner does not have.
# expect-text: lookahed
name: bad-suite
planners: [tracker]
scenarios:
  - file: ../../../../scenarios/corridor.yaml
seeds: [1, 2]
grid:
  planner.lookahed: [1.0, 2.0]
wall_clock_limit: 60
