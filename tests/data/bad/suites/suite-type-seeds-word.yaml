# Bad suite: a word for the seeds.
# expect-line: 8
# expect-text: many
name: bad-suite
planners: [tracker]
scenarios:
  - file: ../../../../scenarios/corridor.yaml
seeds: many
grid:
  planner.lookahead: [1.0, 2.0]
wall_clock_limit: 60
