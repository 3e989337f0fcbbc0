# Bad suite: the same planner twice.
# expect-line: 5
# expect-text: listed twice
name: bad-suite
planners: [tracker, tracker]
scenarios:
  - file: ../../../../scenarios/corridor.yaml
seeds: [1, 2]
grid:
  planner.lookahead: [1.0, 2.0]
wall_clock_limit: 60
