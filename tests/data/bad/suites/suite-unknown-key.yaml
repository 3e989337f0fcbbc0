# Bad suite: an unknown top-level key.
# expect-line: 12
# expect-text: unknown key 'threads'
name: bad-suite
planners: [tracker]
scenarios:
  - file: ../../../../scenarios/corridor.yaml
seeds: [1, 2]
grid:
  planner.lookahead: [1.0, 2.0]
wall_clock_limit: 60
threads: 4
