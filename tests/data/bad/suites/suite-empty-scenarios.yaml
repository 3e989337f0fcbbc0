# Bad suite: an empty scenario list.
# expect-line: 6
# expect-text: scenarios
name: bad-suite
planners: [tracker]
scenarios: []
seeds: [1, 2]
grid:
  planner.lookahead: [1.0, 2.0]
wall_clock_limit: 60
