# Bad suite: more occluder/mover pairs than the route has room for.
# expect-text: no room for 6 pairs
name: bad-suite
planners: [tracker]
scenarios:
  - generate: {family: crossing, count: 1, params: {length: 36, pairs: 6}}
seeds: [1, 2]
grid:
  planner.lookahead: [1.0, 2.0]
wall_clock_limit: 60
