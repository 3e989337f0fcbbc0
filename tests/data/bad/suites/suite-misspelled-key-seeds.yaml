# Bad suite: `seed` for `seeds` (suggestion).
# expect-line: 9
# expect-text: unknown key 'seed'
# expect-text: did you mean 'seeds'
name: bad-suite
planners: [tracker]
scenarios:
  - file: ../../../../scenarios/corridor.yaml
seed: [1, 2]
grid:
  planner.lookahead: [1.0, 2.0]
wall_clock_limit: 60
