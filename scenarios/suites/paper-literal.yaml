# Table I once more, with the CMPC family as printed in the paper: PLANNER@paper-literal is the
# planner with every solver value and rule of the paper where occnav's defaults depart from it
# (include/occnav/planners/presets.hpp: all penalties 1, fixed rho_cons, the printed stopping rule
# alone, eq. risk_radius at every step, no recovery bound). The control-tree baseline runs as in
# Table I (its settings come from its own code, not from this paper). The scenes of
# paper-table1.yaml, the generated ones cut to the first 10: without a feasibility test every
# solve runs to the iteration limit, about 20 s of CPU per episode. Run by `occnav reproduce`
# (not with --quick), which prints its table beside Table I.
name: paper-literal
description: Table I with the paper's printed solver settings (PLANNER@paper-literal) beside the defaults
planners: [control-tree, mpc-best@paper-literal, mpc-worst@paper-literal, cmpc0@paper-literal, cmpc@paper-literal]
scenarios:
  - file: ../paper.yaml
  # 10 obstacle-dense scenes of the paper's Fig. 3 kind:
  # rows of 1.5 m blocks on both sides of a 3–6 m lane from x = 14 m (entered at ≈ 8 s), three
  # occluders jutting into it, each hiding a mover that crosses the lane at 0.6–1.0 m/s once the
  # robot is within 2 m (include/occnav/scenegen/dense_generator.hpp).
  - generate:
      family: dense
      count: 10
      first_seed: 1
  - generate:
      family: crossing
      count: 10
      first_seed: 1
      params: {length: 36, pairs: 2, speed_min: 0.6, speed_max: 1.0, trigger: 2.0, block: 1.5}
seeds: [1]
wall_clock_limit: 300   # s per episode
