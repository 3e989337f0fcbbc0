# Bad suite: a misspelled fixed planner parameter.
# expect-text: lookahed
name: bad-suite
planners: [tracker]
scenarios:
  - file: ../../../../scenarios/corridor.yaml
seeds: [1, 2]
grid:
  planner.lookahead: [1.0, 2.0]
wall_clock_limit: 60
planner_params:
  tracker: {lookahed: 2.0}
