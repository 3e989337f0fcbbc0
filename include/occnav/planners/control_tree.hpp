// The Control-Tree baseline (Phiquepal & Toussaint, "Control-Tree Optimization: an approach to MPC
// under discrete Partial Observability", ICRA 2021; code ControlTrees/icra2021), adapted to
// occnav's world: "a distributed ADMM-based branch MPC that incorporates obstacle visibility but
// excludes risk region considerations" (paper Section V-A).
//
// Tree: one branching point after a shared trunk of `trunk_steps` steps (default 4 = 1 s at
// dt = 0.25 s, the original's first phase), over the same horizon N, unicycle model and cost
// eq. (cost) as the CMPC family, so only the tree and belief machinery differ.
//
// One control step:
//   1. Hypotheses. For each occluder (keyed by its obstacle id) among the nearest occluded regions
//      (eq. occluded region, select_occluded_regions) a hidden obstacle is hypothesised once, at a
//      fixed world position (the placement rule below), with belief p_present. Every open
//      hypothesis is then checked against real visibility (resolution rule below). The nearest
//      `occluded_regions` regions that carry an open hypothesis are used (default 2).
//   2. Branches: one per present/absent combination of the used hypotheses (2 → 4 branches), in
//      binary order (branch index bit i set = hypothesis R_i present; branch 0 = all absent).
//      Probabilities, exactly:
//        q_i  = clamp(p_present, p_clamp_min, p_clamp_max)        (the original's joint solver
//                                                                  clamps p to [0.1, 0.9])
//        P(b) = Π_i (bit i ? q_i : 1 − q_i)
//        branches with P(b) < p_drop (0.01) are dropped; the kept ones are renormalised to sum to 1.
//      With 0 hypotheses there is one branch, P = 1, and no trunk consensus (nothing to agree).
//   3. Constraints per branch: visible obstacles as moving keep-out circles (constant-velocity
//      prediction, eq. Gobs; same inflation as cmpc), plus, in a branch where R_i is present, a
//      static keep-out circle of the hypothesis's bounding radius + the robot's bounding radius +
//      safety_margin at every state s(1..N), trunk included: that is what makes the shared trunk
//      safe under every hypothesis. No risk regions, no reachable-set inflation.
//   4. Guidance point: the same visibility-PRM as cmpc (same parameters, same per-step seed), so
//      the comparison is fair.
//   5. Solver: SolverOptions::control_tree() — μ = 0 in the first ADMM iteration, then μ_init·μ_inc^ι
//      (2, 2), the original's primal/dual/stall stopping rule, inner augmented Lagrangian by damped
//      Gauss-Newton (LM damping from 1, max step 0.2, tolerance 1e-2) — with the branch
//      probabilities as consensus weights (z = Σ b_i x_i on the trunk) and trunk = n_consensus;
//      warm start by shifting the previous solution one control period (control period / dt
//      stages, interpolated between stages when fractional).
//   6. Executed control: the trunk's first input, Σ_b P(b)·u_b(0). On failure the car brakes at
//      its maximum deceleration (as the original does). Failure under failure_rule = original
//      (default, as ControlTrees/icra2021): a non-finite solution or u(0) outside the speed bounds
//      by more than feasibility_tol; a solution that merely violates a constraint is executed,
//      and the status says kMaxIterations. Under failure_rule = feasibility (cmpc's rule) also
//      when not converged with a violation above feasibility_tol. The fallback keeps the last
//      good plan's curvature (the shared fallback of cmpc); status kFallback, counted
//      (fallback_count()).
//
// Placement rule (where a hidden obstacle would matter most): the hidden block that comes
// closest to the robot's route while still hidden and physically possible. A candidate centre is
// placed on each of the region's two tangent lines, beyond the tangent point T, at
//     c = T + (s + hypothesis_gap)·d + hypothesis_inset·n,
// d the line's unit direction away from the robot, n the unit normal into the shadow (towards the
// occluder's centre), and s = √(max(0, D² − r_occ²)) with D = ½·(occluder's smallest side) +
// ½·(block's smallest side): the smallest distance along the line at which the two blocks need not
// overlap (their inscribed circles touch; for two 1.5 m squares D = 1.5 m and s = r_occ = 1.06 m,
// the blocks side by side). The candidate nearer the reference path is kept (ties, or no path: the
// one whose tangent line is nearer the heading). The inset (default 0.05 m) puts the centre
// strictly inside the shadow, so under Assumption 1 such a block would indeed be hidden. The block has the scenario's default
// obstacle size (Observation::default_obstacle_size), is at rest and is not inflated.
//
// Resolution rule (beliefs from real visibility), checked every step for every open hypothesis:
//   confirmed  when a visible obstacle other than its occluder overlaps the hypothesis's bounding
//              circle (checked first: is_point_visible() is false for a point inside a visible
//              obstacle's circle). That obstacle is an ordinary visible one from then on; the
//              hypothesis is dropped.
//   absent     else, when is_point_visible(pose, sensor, visible obstacles, centre) holds (in range,
//              in the field of view, the ray from the robot's centre meets no visible obstacle's
//              circle, ignoring none). Dropped.
// A resolved occluder gets no new hypothesis (the original resolves each hidden variable once),
// unless `rehypothesise` is set: then an absent resolution is followed, the next step, by a fresh
// hypothesis at the occluder's current shadow edge. An open hypothesis whose keep-out circle
// already contains the robot's centre is left out of the branches for that step (its branch would
// be infeasible at s(0), which is fixed).
#pragma once

#include <vector>

#include "occnav/planners/branch_common.hpp"
#include "occnav/planning/guidance.hpp"
#include "occnav/planning/occlusion.hpp"
#include "occnav/planners/registry.hpp"
#include "occnav/solver/consensus_solver.hpp"

namespace occnav {

PlannerInfo control_tree_info();
std::vector<ParamDecl> control_tree_params();

// One hypothesised hidden obstacle, tracked across steps.
struct HiddenObstacleHypothesis {
  enum class State { kOpen, kAbsent, kConfirmed };
  int occluder_id = -1;      // VisibleObstacle::id of the occluder it hides behind
  Circle circle;             // bounding circle of the hypothesised block, world, m
  double p_present = 0.25;   // belief
  State state = State::kOpen;
  int created_step = 0;      // control step it was placed
  int resolved_step = -1;    // control step it was resolved (−1: open)
  int confirmed_by = -1;     // id of the visible obstacle that confirmed it
};
const char* to_string(HiddenObstacleHypothesis::State s);

// Branch probabilities of the tree for `n` hypotheses with beliefs `p` (rule 2 above): fills
// `probability` and `mask` (bit i set = hypothesis i present) of the kept branches, in binary order.
void control_tree_branches(const std::vector<double>& p, double p_clamp_min, double p_clamp_max, double p_drop,
                           std::vector<double>& probability, std::vector<unsigned>& mask);

class ControlTreePlanner final : public Planner {
 public:
  explicit ControlTreePlanner(ParamSet params);
  std::string name() const override { return "control-tree"; }

  // Every hypothesis placed in this episode (open and resolved), in creation order.
  const std::vector<HiddenObstacleHypothesis>& hypotheses() const { return hypotheses_; }
  // Indices into hypotheses() of the ones used by the last plan's branches (R0, R1, …).
  const std::vector<int>& active_hypotheses() const { return active_; }
  int fallback_count() const { return fallback_.count(); }
  const solver::ConsensusSolver& solver() const { return solver_; }
  solver::FaultInjection& fault_injection() { return solver_.options().fault; }

 protected:
  void do_plan(const Observation& obs, Plan& out) override;
  void do_reset(std::uint64_t seed) override;

 private:
  void resolve_hypotheses(const Observation& obs);
  void select_hypotheses(const Observation& obs);
  HiddenObstacleHypothesis place_hypothesis(const Observation& obs, const OccludedRegion& r) const;
  // Fills problem_; the first circle that did not fit, if any (then problem_ is not to be solved).
  solver::InputCheck build_problem(const Observation& obs, const GuidanceResult& guide);
  void fill_plan(const Observation& obs, const solver::SolveReport& rep, Plan& out) const;

  // Resolved parameters.
  branch::SharedOptions shared_;  // the parameters declared alike by cmpc
  int trunk_steps_ = 4;
  int max_regions_ = 2;
  double p_present_ = 0.25;
  double p_drop_ = 0.01;
  double p_clamp_min_ = 0.1;
  double p_clamp_max_ = 0.9;
  double hypothesis_gap_ = 0.0;
  double hypothesis_inset_ = 0.05;
  bool rehypothesise_ = false;
  bool failure_feasibility_ = false;  // failure_rule == "feasibility"

  solver::ConsensusSolver solver_;
  GuidancePlanner guidance_;
  solver::ProblemSpec problem_;
  std::vector<OccludedRegion> regions_;          // candidate regions, nearest first
  std::vector<HiddenObstacleHypothesis> hypotheses_;
  std::vector<int> active_;                      // hypotheses used this step
  std::vector<int> active_region_;               // their region index in regions_
  std::vector<double> active_p_;                 // their beliefs
  std::vector<double> branch_p_;                 // kept branch probabilities
  std::vector<unsigned> branch_mask_;            // kept branch masks
  std::vector<int> obstacle_order_;
  branch::BrakingFallback fallback_;
};

}  // namespace occnav
