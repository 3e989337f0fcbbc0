# Bad suite: a billion seeds.
# expect-line: 8
# expect-text: exceeds the limit
name: bad-suite
planners: [tracker]
scenarios:
  - file: ../../../../scenarios/corridor.yaml
seeds: {from: 1, to: 1000000000}
grid:
  planner.lookahead: [1.0, 2.0]
wall_clock_limit: 60
