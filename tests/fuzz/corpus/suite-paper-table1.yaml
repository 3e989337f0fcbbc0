# The paper's Table I: every approach on the paper's scenario and on generated occluded
# corridors. Run by `occnav reproduce` (which uses the planners registered at run time and says
# which are missing); `occnav sweep scenarios/suites/paper-table1.yaml` runs it on its own.
name: paper-table1
description: Table I — comparison of approaches (collision, lateral velocity range, peak lateral acceleration, solve time)
planners: [control-tree, mpc-best, mpc-worst, cmpc0, cmpc]
scenarios:
  - file: ../paper.yaml
  # 100 generated scenes (reproduce --quick keeps the first 10). Parameters as in the paper:
  # 1.5 m blocks, movers at 0.6–1.0 m/s triggered at 2 m, hidden behind blocks from the start.
  - generate:
      family: corridor
      count: 100
      first_seed: 1
      params: {length: 30, width: 8, density: 0.12, movers: 2, speed_min: 0.6, speed_max: 1.0, trigger: 2.0}
seeds: [1]
wall_clock_limit: 300   # s per episode
