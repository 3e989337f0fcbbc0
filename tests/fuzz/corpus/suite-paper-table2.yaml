# The paper's Table II: CMPC with consensus segment lengths T_c = 0, 1, 2, 5 s
# (consensus_steps 0, 4, 8, 20 at dt = 0.25 s), on the paper's scenario and generated corridors.
name: paper-table2
description: Table II — ablation over the consensus segment length T_c
planners: [cmpc]
scenarios:
  - file: ../paper.yaml
  - generate:
      family: corridor
      count: 100
      first_seed: 1
      params: {length: 30, width: 8, density: 0.12, movers: 2, speed_min: 0.6, speed_max: 1.0, trigger: 2.0}
seeds: [1]
grid:
  planner.consensus_steps: [0, 4, 8, 20]
wall_clock_limit: 300
