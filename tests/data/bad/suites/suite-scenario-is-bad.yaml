# Bad suite: a scenario file that is itself bad (its error names that file).
# expect-line: 7
# expect-text: nan-center.yaml
name: bad-suite
planners: [tracker]
scenarios:
  - file: ../nan-center.yaml
seeds: [1, 2]
grid:
  planner.lookahead: [1.0, 2.0]
wall_clock_limit: 60
