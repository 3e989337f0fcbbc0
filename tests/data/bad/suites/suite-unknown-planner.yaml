# Bad suite: a planner that is not registered.
# expect-text: rrt-star
name: bad-suite
planners: [tracker, rrt-star]
scenarios:
  - file: ../../../../scenarios/corridor.yaml
seeds: [1, 2]
grid:
  planner.lookahead: [1.0, 2.0]
wall_clock_limit: 60
