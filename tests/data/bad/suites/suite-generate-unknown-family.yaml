# Bad suite: an unknown generator family.
# expect-line: 8
# expect-text: unknown generator family
# expect-text: maze
name: bad-suite
planners: [tracker]
scenarios:
  - generate: {family: maze, count: 2}
seeds: [1, 2]
grid:
  planner.lookahead: [1.0, 2.0]
wall_clock_limit: 60
