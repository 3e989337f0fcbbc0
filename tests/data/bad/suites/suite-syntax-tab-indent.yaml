# Bad suite: a tab in the indentation.
# expect-line: 10
# expect-text: tab character
name: bad-suite
planners: [tracker]
scenarios:
  - file: ../../../../scenarios/corridor.yaml
seeds: [1, 2]
grid:
	planner.lookahead: [1.0, 2.0]
wall_clock_limit: 60
