# The paper's Table II: CMPC with consensus segment lengths T_c = 0, 1, 2, 5 s
# (consensus_steps 0, 4, 8, 20 at dt = 0.25 s), on the paper's scenario and generated scenes of its kind.
name: paper-table2
description: Table II — ablation over the consensus segment length T_c
planners: [cmpc]
scenarios:
  - file: ../paper.yaml
  # 100 obstacle-dense scenes of the paper's Fig. 3 kind (reproduce --quick keeps the first 10):
  # rows of 1.5 m blocks on both sides of a 3–6 m lane from x = 14 m (entered at ≈ 8 s), three
  # occluders jutting into it, each hiding a mover that crosses the lane at 0.6–1.0 m/s once the
  # robot is within 2 m (include/occnav/scenegen/dense_generator.hpp).
  - generate:
      family: dense
      count: 100
      first_seed: 1
  # 100 `crossing` scenes, the second family (reproduce --quick keeps the first 10): a 36 m route
  # past two occluder/mover pairs on alternate sides, the side opposite each occluder open for
  # 7.5 m, other blocks at least 3.75 m from the route (include/occnav/scenegen/crossing_generator.hpp).
  # From the paper: 1.5 m blocks, movers hidden behind them from the start, 0.6–1.0 m/s, trigger 2 m.
  - generate:
      family: crossing
      count: 100
      first_seed: 1
      params: {length: 36, pairs: 2, speed_min: 0.6, speed_max: 1.0, trigger: 2.0, block: 1.5}
seeds: [1]
grid:
  planner.consensus_steps: [0, 4, 8, 20]
wall_clock_limit: 300
