# Bad suite: a seed range that ends before it starts.
# expect-line: 8
# expect-text: before it starts
name: bad-suite
planners: [tracker]
scenarios:
  - file: ../../../../scenarios/corridor.yaml
seeds: {from: 10, to: 1}
grid:
  planner.lookahead: [1.0, 2.0]
wall_clock_limit: 60
