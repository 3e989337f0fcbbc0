# Bad suite: a folder where a scenario file belongs.
# expect-line: 7
# expect-text: directory
name: bad-suite
planners: [tracker]
scenarios:
  - file: ..
seeds: [1, 2]
grid:
  planner.lookahead: [1.0, 2.0]
wall_clock_limit: 60
