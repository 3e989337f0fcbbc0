# Bad suite: nine grid keys (limit 8).
# expect-line: 10
# expect-text: limit is 8
name: bad-suite
planners: [tracker]
scenarios:
  - file: ../../../../scenarios/corridor.yaml
seeds: [1, 2]
grid:
  planner.k0: [1, 2]
  planner.k1: [1, 2]
  planner.k2: [1, 2]
  planner.k3: [1, 2]
  planner.k4: [1, 2]
  planner.k5: [1, 2]
  planner.k6: [1, 2]
  planner.k7: [1, 2]
  planner.k8: [1, 2]
wall_clock_limit: 60
