#include "occnav/planners/control_tree.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "occnav/core/rng.hpp"
#include "occnav/planning/polyline.hpp"

namespace occnav {

namespace {

// Occluded regions considered when looking for the nearest ones that still carry an open hypothesis.
constexpr int kCandidateRegions = 16;

std::string branch_label(unsigned mask, int n) {
  if (n == 0) return "no hidden obstacle";
  std::string s;
  for (int i = 0; i < n; ++i) {
    if (i > 0) s += ", ";
    // Appended piece by piece (GCC 12 warns falsely on "R" + std::to_string(...)).
    s.append("R").append(std::to_string(i)).append((mask >> i) & 1u ? " present" : " absent");
  }
  return s;
}

}  // namespace

const char* to_string(HiddenObstacleHypothesis::State s) {
  switch (s) {
    case HiddenObstacleHypothesis::State::kOpen: return "open";
    case HiddenObstacleHypothesis::State::kAbsent: return "absent";
    case HiddenObstacleHypothesis::State::kConfirmed: return "confirmed";
  }
  return "?";
}

void control_tree_branches(const std::vector<double>& p, double p_clamp_min, double p_clamp_max, double p_drop,
                           std::vector<double>& probability, std::vector<unsigned>& mask) {
  probability.clear();
  mask.clear();
  const int n = static_cast<int>(p.size());
  const unsigned count = 1u << n;
  // P(b) = Π_i (bit i ? q_i : 1 − q_i), q_i clamped; drop the unlikely ones.
  double best_p = -1.0;
  unsigned best_m = 0;
  for (unsigned m = 0; m < count; ++m) {
    double pb = 1.0;
    for (int i = 0; i < n; ++i) {
      const double q = std::clamp(p[i], p_clamp_min, p_clamp_max);
      pb *= (m >> i) & 1u ? q : 1.0 - q;
    }
    if (pb > best_p) best_p = pb, best_m = m;
    if (pb < p_drop) continue;
    probability.push_back(pb);
    mask.push_back(m);
  }
  // Never drop everything: keep the most likely branch alone.
  if (probability.empty()) {
    probability.push_back(best_p);
    mask.push_back(best_m);
  }
  // Renormalise the kept branches to sum to 1.
  double sum = 0.0;
  for (double x : probability) sum += x;
  for (double& x : probability) x /= sum;
}

std::vector<ParamDecl> control_tree_params() {
  using K = ParamKind;
  const double big = 1e6;
  std::vector<ParamDecl> d = {
      // Tree (notes/control-tree.md: phases of 1 s, 4 steps each).
      branch::horizon_param(
          "N, planning horizon; 24 like the other planners for a fair comparison (the original: 20 = 5 phases of 4 steps)"),
      branch::dt_param("planning time step (original: 0.25)"),
      {"trunk_steps", K::kInteger, 4.0, "steps", 0, solver::kMaxHorizon, {},
       "shared trunk before the branching point, states s(1..trunk) (original: 4 = one 1 s phase)"},
      {"occluded_regions", K::kInteger, 2.0, "", 0, 3, {},
       "nearest occluded regions with an open hypothesis, one hidden obstacle each (original: 2 obstacles -> 4 branches)"},
      {"p_present", K::kNumber, 0.25, "", 0.0, 1.0, {}, "prior belief that a hypothesised hidden obstacle is present (original: 0.25)"},
      {"p_drop", K::kNumber, 0.01, "", 0.0, 1.0, {}, "branches with a probability below this are dropped (original: 0.01)"},
      {"p_clamp_min", K::kNumber, 0.1, "", 0.0, 1.0, {}, "per-hypothesis belief clamped from below before the product (original joint solver: 0.1)"},
      {"p_clamp_max", K::kNumber, 0.9, "", 0.0, 1.0, {}, "per-hypothesis belief clamped from above before the product (original joint solver: 0.9)"},
      {"hypothesis_gap", K::kNumber, 0.0, "m", 0.0, 50.0, {},
       "extra distance along the tangent line beyond the closest physically possible hidden-block position"},
      {"hypothesis_inset", K::kNumber, 0.05, "m", 0.0, 5.0, {},
       "hidden-block centre moved this far into the shadow from the tangent line (so it is hidden)"},
      {"remember_obstacles", K::kBool, 0.0, "", 0, 1, {},
       "remember static obstacles seen in the last memory_time seconds while out of view (default false: the paper's visible-only input; README, Robustness)"},
      {"memory_time", K::kNumber, 30.0, "s", 0.0, 3600.0, {}, "how long a remembered obstacle is kept after it was last seen"},
      {"rehypothesise", K::kBool, 0.0, "", 0, 1, {},
       "after a hypothesis is seen absent, place a new one at the occluder's current shadow edge (original: off, each hidden variable resolves once)"},
  };
  const auto append = [&d](std::vector<ParamDecl> more) { d.insert(d.end(), more.begin(), more.end()); };
  // v_ref and cost eq. (cost), shared with the CMPC family (the original's lane-keeping cost has no counterpart here).
  append(branch::cost_params());
  append({
      // Inner augmented Lagrangian (original: mu = 1).
      {"rho_kin", K::kNumber, 1000.0, "", 1e-6, big, {}, "penalty of the kinematic equalities (original: 1; the same scaling as cmpc, see README)"},
      {"rho_obs", K::kNumber, 10.0, "", 1e-6, big, {}, "penalty of the obstacle and hypothesis circles (original: 1; as cmpc)"},
      {"rho_input", K::kNumber, 1.0, "", 1e-6, big, {}, "penalty of the input limits (original: 1)"},
      // Consensus ADMM schedule and stopping rule (original obstacle example).
      {"mu_init", K::kNumber, 2.0, "", 1e-6, big, {}, "ADMM penalty mu in iteration 1 (iteration 0 uses mu = 0) (original: 2)"},
      {"mu_inc", K::kNumber, 2.0, "", 1.0, 100.0, {}, "factor on mu per ADMM iteration (original: 2)"},
      {"max_iterations", K::kInteger, 100.0, "", 1, 100000, {}, "ADMM iteration limit"},
      {"stop_abs_primal", K::kNumber, 1e-2, "", 0.0, big, {}, "primal stop: mean ||x_i - z|| < this * sqrt(m) + stop_rel * max|z| (original: 1e-2)"},
      {"stop_abs_dual", K::kNumber, 1e-3, "", 0.0, big, {}, "dual stop: mu ||z - z_prev|| < this * sqrt(m) + stop_rel * max|lambda| (original: 1e-3)"},
      {"stop_rel", K::kNumber, 1e-3, "", 0.0, big, {}, "relative part of both stopping tests (original: 1e-3)"},
      {"stop_stall", K::kNumber, 1e-2, "", 0.0, big, {}, "stall exit when ||z - z_prev||_inf < this (original: 1e-2)"},
      {"feasibility_tol", K::kNumber, 0.02, "m", 1e-9, big, {}, "largest constraint violation a converged plan may keep (and a usable one, under failure_rule = feasibility)"},
      {"failure_rule", K::kChoice, std::string("original"), "", 0, 0, {"original", "feasibility"},
       "when to brake instead: 'original' = non-finite solution or u(0) outside the speed bounds (as ControlTrees/icra2021); 'feasibility' = also when not converged with a violation above feasibility_tol (as cmpc)"},
      // Inner damped Gauss-Newton (original: LM damping from 1, max step 0.2, tolerance 1e-2).
      {"newton_steps", K::kInteger, 20.0, "", 1, 1000, {}, "Newton steps per augmented-Lagrangian round"},
      {"newton_tol", K::kNumber, 1e-2, "", 0.0, big, {}, "Newton stops when ||grad L|| or ||step||_inf falls below this (original: 1e-2)"},
      {"max_step", K::kNumber, 0.2, "", 1e-6, big, {}, "cap on a Newton step ||dx||_inf (original: 0.2)"},
      {"lm_init", K::kNumber, 1.0, "", 0.0, big, {}, "initial Levenberg-Marquardt damping (original: 1)"},
      {"al_rounds", K::kInteger, 10.0, "", 1, 1000, {},
       "cap on augmented-Lagrangian multiplier updates per branch per ADMM iteration, they stop at al_tol (solver preset: 10)"},
      {"al_tol", K::kNumber, 1e-2, "", 0.0, big, {}, "constraint violation ending the augmented-Lagrangian rounds (original: 1e-2)"},
      branch::warm_start_shift_param(),
  });
  // Safety distances and scope (as cmpc), but planned at the footprint centre by default: with
  // the rear axle the baseline collided in 34 of the 100 crossing scenes of Table I instead of 22
  // (a suite of the 100 with planner_params {control-tree: {plan_point: ...}}), not traced
  // further; it is a parameter, so both can be run.
  append(branch::scope_params(" (as cmpc)", "centre"));
  return d;
}

PlannerInfo control_tree_info() {
  PlannerInfo info;
  info.name = "control-tree";
  info.paper_name = "Control-Tree";
  info.description =
      "Control-Tree optimisation (Phiquepal & Toussaint, ICRA 2021): present/absent branches of hidden obstacles "
      "behind the nearest occluders, belief-weighted shared trunk";
  info.declare = [] { return control_tree_params(); };
  info.make = [](ParamSet p) { return std::make_unique<ControlTreePlanner>(std::move(p)); };
  return info;
}

ControlTreePlanner::ControlTreePlanner(ParamSet params)
    : Planner(std::move(params)), shared_(branch::read_shared_options(params_)) {
  use_obstacle_memory({params_.boolean("remember_obstacles"), params_.number("memory_time"), 30.0});
  const ParamSet& p = params_;
  trunk_steps_ = std::min(p.integer("trunk_steps"), shared_.horizon);
  max_regions_ = p.integer("occluded_regions");
  p_present_ = p.number("p_present");
  p_drop_ = p.number("p_drop");
  p_clamp_min_ = p.number("p_clamp_min");
  p_clamp_max_ = p.number("p_clamp_max");
  if (p_clamp_min_ > p_clamp_max_)
    throw InputError("planner parameters p_clamp_min = " + to_text(ParamValue(p_clamp_min_)) +
                     " and p_clamp_max = " + to_text(ParamValue(p_clamp_max_)) + ": need p_clamp_min <= p_clamp_max");
  hypothesis_gap_ = p.number("hypothesis_gap");
  hypothesis_inset_ = p.number("hypothesis_inset");
  rehypothesise_ = p.boolean("rehypothesise");
  failure_feasibility_ = p.choice("failure_rule") == "feasibility";

  // The original's schedule, with the declared values.
  solver::SolverOptions o = solver::SolverOptions::control_tree();
  o.schedule = solver::ConsensusSchedule::control_tree(p.number("mu_init"), p.number("mu_inc"));
  o.schedule.ct_abs_pri = p.number("stop_abs_primal");
  o.schedule.ct_abs_dual = p.number("stop_abs_dual");
  o.schedule.ct_rel = p.number("stop_rel");
  o.schedule.ct_stall = p.number("stop_stall");
  o.max_iterations = p.integer("max_iterations");
  o.feasibility_tol = p.number("feasibility_tol");
  o.inner.max_newton_steps = p.integer("newton_steps");
  o.inner.grad_tol = p.number("newton_tol");
  o.inner.step_tol = p.number("newton_tol");
  o.inner.max_step = p.number("max_step");
  o.inner.lm_init = p.number("lm_init");
  o.inner.max_al_rounds = p.integer("al_rounds");
  o.inner.al_tol = p.number("al_tol");
  solver_.options() = o;

  // The same guidance as cmpc.
  guidance_ = GuidancePlanner(shared_.guidance());

  problem_.horizon = shared_.horizon;
  problem_.dt = shared_.dt;
  problem_.weights = shared_.weights;
  problem_.penalties = {p.number("rho_kin"), p.number("rho_obs"), 1.0, shared_.rho_input};

  // Buffers for the capacities (no growth in the hot loop once an episode has placed its hypotheses).
  regions_.reserve(kCandidateRegions);
  hypotheses_.reserve(64);
  active_.reserve(4);
  active_region_.reserve(4);
  active_p_.reserve(4);
  branch_p_.reserve(solver::kMaxBranches);
  branch_mask_.reserve(solver::kMaxBranches);
  obstacle_order_.reserve(64);
}

void ControlTreePlanner::do_reset(std::uint64_t /*seed*/) {
  solver_.reset();
  fallback_.reset();
  hypotheses_.clear();
  active_.clear();
  active_region_.clear();
  active_p_.clear();
}

HiddenObstacleHypothesis ControlTreePlanner::place_hypothesis(const Observation& obs, const OccludedRegion& r) const {
  const Vec2 size = obs.default_obstacle_size;
  const double r_block = 0.5 * std::hypot(size.x, size.y);
  const OrientedBox& occ = obs.obstacles[r.obstacle_index].box;
  // Closest centre distance at which the two blocks need not overlap (inscribed circles touch),
  // and the matching distance along the tangent line beyond the tangent point.
  const double d_min = 0.5 * std::min(occ.size.x, occ.size.y) + 0.5 * std::min(size.x, size.y);
  const double s = std::sqrt(std::max(0.0, d_min * d_min - r.occluder.r * r.occluder.r)) + hypothesis_gap_;

  // Candidate centre on each tangent line; keep the one nearer the reference path (then the heading).
  Vec2 best_c;
  double best_path = std::numeric_limits<double>::infinity(), best_heading = 0.0;
  for (int j = 0; j < 2; ++j) {
    const Vec2 t = r.tangent_point[j];
    const Vec2 into = r.occluder.c - t;  // ⟂ to the tangent line, towards the occluder
    const double into_len = norm(into);
    const Vec2 n = into_len > 1e-12 ? into / into_len : Vec2{};
    const Vec2 c = t + r.direction[j] * s + n * hypothesis_inset_;
    const double d_path = (obs.reference_path != nullptr ? distance_to_polyline(*obs.reference_path, c) : std::numeric_limits<double>::infinity());
    const double d_heading = std::abs(wrap_angle(r.world_angle(j) - obs.pose.theta));
    const bool better = j == 0 || d_path < best_path - 1e-9 ||
                        (std::abs(d_path - best_path) <= 1e-9 && d_heading < best_heading);
    if (better) best_c = c, best_path = d_path, best_heading = d_heading;
  }
  HiddenObstacleHypothesis h;
  h.occluder_id = r.obstacle_id;
  h.circle = {best_c, r_block};
  h.p_present = p_present_;
  h.created_step = obs.step;
  return h;
}

void ControlTreePlanner::resolve_hypotheses(const Observation& obs) {
  for (HiddenObstacleHypothesis& h : hypotheses_) {
    if (h.state != HiddenObstacleHypothesis::State::kOpen) continue;
    // Confirmed: a visible obstacle (not the occluder) is where the hidden one was hypothesised.
    for (const VisibleObstacle& o : obs.obstacles) {
      if (o.id == h.occluder_id) continue;
      bool overlaps = o.parts.empty() && distance(o.bound.c, h.circle.c) < o.bound.r + h.circle.r;
      for (const ObstaclePart& p : o.parts) overlaps = overlaps || distance(p.box.c, h.circle.c) < p.bound_r + h.circle.r;
      if (overlaps) {
        h.state = HiddenObstacleHypothesis::State::kConfirmed;
        h.confirmed_by = o.id;
        break;
      }
    }
    // Absent: the location is in plain view and nothing is there.
    if (h.state == HiddenObstacleHypothesis::State::kOpen &&
        is_point_visible(obs.pose, obs.sensor, obs.obstacles, h.circle.c))
      h.state = HiddenObstacleHypothesis::State::kAbsent;
    if (h.state != HiddenObstacleHypothesis::State::kOpen) h.resolved_step = obs.step;
  }
}

void ControlTreePlanner::select_hypotheses(const Observation& obs) {
  active_.clear();
  active_region_.clear();
  active_p_.clear();
  const double inflate = obs.robot->bounding_radius() + shared_.safety_margin;
  for (int ri = 0; ri < static_cast<int>(regions_.size()); ++ri) {
    if (static_cast<int>(active_.size()) >= max_regions_) break;
    const OccludedRegion& r = regions_[ri];
    if (r.lines.robot_inside) continue;
    // The latest hypothesis of this occluder.
    int idx = -1;
    for (int i = static_cast<int>(hypotheses_.size()) - 1; i >= 0 && idx < 0; --i)
      if (hypotheses_[i].occluder_id == r.obstacle_id) idx = i;
    const bool renew = idx >= 0 && rehypothesise_ &&
                       hypotheses_[idx].state == HiddenObstacleHypothesis::State::kAbsent &&
                       hypotheses_[idx].resolved_step < obs.step;
    if (idx < 0 || renew) {
      hypotheses_.push_back(place_hypothesis(obs, r));
      idx = static_cast<int>(hypotheses_.size()) - 1;
    }
    const HiddenObstacleHypothesis& h = hypotheses_[idx];
    if (h.state != HiddenObstacleHypothesis::State::kOpen) continue;
    // A keep-out circle that already holds the robot would make its branch infeasible at s(0).
    if (distance(h.circle.c, obs.pose.p) <= h.circle.r + inflate) continue;
    active_.push_back(idx);
    active_region_.push_back(ri);
    active_p_.push_back(h.p_present);
  }
}

solver::InputCheck ControlTreePlanner::build_problem(const Observation& obs, const GuidanceResult& guide) {
  const BodyShape body = shared_.body(*obs.robot);  // the robot in every keep-out circle
  branch::set_measured_state(obs, shared_.v_ref_param, problem_, body.offset);
  const Vec2 target = branch::terminal_target(guidance_, guide, problem_.v_ref * problem_.horizon * problem_.dt);
  branch::obstacles_in_range(obs, shared_.obstacle_range, obstacle_order_);

  // Branches: present/absent combinations with their probabilities.
  control_tree_branches(active_p_, p_clamp_min_, p_clamp_max_, p_drop_, branch_p_, branch_mask_);
  problem_.n_branches = static_cast<int>(branch_p_.size());
  problem_.n_consensus = problem_.n_branches > 1 ? trunk_steps_ : 0;

  const int n_hyp = static_cast<int>(active_.size());
  for (int b = 0; b < problem_.n_branches; ++b) {
    solver::BranchSpec& spec = problem_.branches[b];
    spec = solver::BranchSpec{};
    spec.guidance = Eigen::Vector2d(target.x, target.y);
    spec.consensus_weight = branch_p_[b];  // z = Σ_b P(b)·x_b on the trunk
    solver::InputCheck added = branch::add_visible_obstacles(obs, obstacle_order_, body, shared_.safety_margin,
                                                             solver::kMaxCirclesPerStep - n_hyp, shared_.obstacle_range, spec);
    if (!added.ok()) return added;
    // Present hypotheses: static keep-out circles at every state, trunk included.
    for (int i = 0; i < n_hyp; ++i) {
      if (!((branch_mask_[b] >> i) & 1u)) continue;
      const Circle& c = hypotheses_[active_[i]].circle;
      solver::MovingCircle mc;
      mc.c0 = Eigen::Vector2d(c.c.x, c.c.y);
      mc.r = c.r;
      branch::fit_to_body(body, shared_.safety_margin, mc);
      mc.id = branch::circle_id(branch::CircleKind::kHypothesis, active_[i], 0);
      if (!(added = spec.add_obstacle(mc)).ok()) return added;
    }
  }
  return {};
}

void ControlTreePlanner::fill_plan(const Observation& obs, const solver::SolveReport& rep, Plan& out) const {
  const int n_hyp = static_cast<int>(active_.size());
  out.consensus_steps = problem_.n_consensus;
  out.branches.resize(problem_.n_branches);
  for (int b = 0; b < problem_.n_branches; ++b) {
    PlannedTrajectory& t = out.branches[b];
    t.label = branch_label(branch_mask_[b], n_hyp);
    t.probability = branch_p_[b];
    branch::copy_trajectory(solver_, b, shared_.horizon, t, shared_.plan_offset(*obs.robot));
    // The hypothesised obstacles of this branch, drawn as its "risk regions".
    for (int i = 0; i < n_hyp; ++i)
      if ((branch_mask_[b] >> i) & 1u) out.risk_regions.push_back({b, hypotheses_[active_[i]].circle});
  }
  for (int ri : active_region_) branch::record_occluded_region(regions_[ri], obs, out);
  branch::copy_telemetry(rep, out.telemetry);
}

void ControlTreePlanner::do_plan(const Observation& obs, Plan& out) {
  // Guidance point for the horizon end (C_guide), seeded per step as in cmpc.
  const GuidanceResult guide = guidance_.plan(obs, derive_seed(obs.seed, static_cast<std::uint64_t>(obs.step)));
  out.guidance_path = guidance_.path();
  out.guidance_point = guide.point;

  // Beliefs: resolve from what is visible now, then pick the hypotheses of the nearest regions.
  select_occluded_regions(obs, kCandidateRegions, regions_);
  resolve_hypotheses(obs);
  select_hypotheses(obs);

  const solver::InputCheck built = build_problem(obs, guide);
  solver::SolverOptions& o = solver_.options();
  o.warm_start_shift = shared_.shift_for(obs.control_period);

  // Bad numbers in the problem, or a circle that did not fit: braked through, warm start dropped.
  const solver::SolveReport* rep = built.ok() ? &solver_.solve(problem_) : nullptr;
  if (rep == nullptr || rep->status == solver::SolveStatus::kBadInput) {
    solver_.reset();
    fallback_.apply(obs, out);
    return;
  }
  fill_plan(obs, *rep, out);

  // Executed control: the trunk's first input, the belief-weighted mean of u_b(0).
  const solver::Input u0 = branch::weighted_first_input(solver_, problem_);
  const double tol = o.feasibility_tol;
  const bool in_bounds = std::isfinite(u0(0)) && std::isfinite(u0(1)) && u0(0) >= problem_.limits.v_min - tol &&
                         u0(0) <= problem_.limits.v_max + tol;
  const bool feasible = rep->converged || rep->max_violation <= tol;
  const bool usable = rep->finite && in_bounds && (!failure_feasibility_ || feasible);
  if (!usable) {
    if (!rep->finite) solver_.reset();
    fallback_.apply(obs, out);
    return;
  }
  const int likeliest =
      static_cast<int>(std::max_element(branch_p_.begin(), branch_p_.end()) - branch_p_.begin());
  out.executed_branch = likeliest;
  out.v_cmd = u0(0);
  out.omega_cmd = u0(1);
  out.status = rep->converged ? PlanStatus::kConverged : PlanStatus::kMaxIterations;
  fallback_.remember(solver_, likeliest, shared_.horizon, obs.t, shared_.dt);
}

}  // namespace occnav
