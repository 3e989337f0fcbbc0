# Bad suite: a scenario file that does not exist.
# expect-line: 7
# expect-text: no-such-scenario.yaml
name: bad-suite
planners: [tracker]
scenarios:
  - file: no-such-scenario.yaml
seeds: [1, 2]
grid:
  planner.lookahead: [1.0, 2.0]
wall_clock_limit: 60
