#include "occnav/planners/cmpc.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "occnav/core/rng.hpp"
#include "occnav/planners/branch_common.hpp"
#include "occnav/planners/rollout_recovery.hpp"
#include "occnav/planning/prediction.hpp"
#include "occnav/planning/risk_reveal.hpp"

namespace occnav {

namespace {

std::string branch_label(double vobs) {
  if (vobs <= 0.0) return "no risk regions";
  return "v_obs,max=" + to_text(ParamValue(vobs)) + " m/s";
}

PlannerInfo family_info(std::string name, std::string paper_name, std::string description,
                        std::vector<double> branches, int consensus, std::string executed) {
  PlannerInfo info;
  info.name = name;
  info.paper_name = std::move(paper_name);
  info.description = std::move(description);
  info.declare = [branches, consensus, executed] { return cmpc_family_params(branches, consensus, executed); };
  info.make = [name](ParamSet p) { return std::make_unique<CmpcPlanner>(name, std::move(p)); };
  return info;
}

}  // namespace

std::vector<ParamDecl> cmpc_family_params(const std::vector<double>& branch_vobs, int consensus_steps,
                                          const std::string& executed_branch) {
  using K = ParamKind;
  const double big = 1e6;
  std::vector<ParamDecl> d = {
      // Branches and horizon (paper Section V-A).
      {"branch_vobs", K::kList, branch_vobs, "m/s", 0.0, 10.0, {},
       "assumed max speed v_obs,max of a hidden obstacle, one entry per branch (0: the branch ignores risk regions)"},
      branch::horizon_param("N, planning horizon (paper: 24)"),
      branch::dt_param("planning time step (paper: 0.25)"),
      {"consensus_steps", K::kInteger, double(consensus_steps), "steps", 0, solver::kMaxHorizon, {},
       "N_c, shared first steps of motion (paper: 8, i.e. T_c = 2 s)"},
      {"executed_branch", K::kChoice, executed_branch, "", 0, 0, {"consensus", "conservative", "efficient", "mean"},
       "whose first input is applied: the consensus segment's (without one, N_c = 0, the most conservative "
       "branch's, as CMPC-0), the branch with the largest v_obs,max, the smallest, or the branches' mean"},
  };
  const auto append = [&d](std::vector<ParamDecl> more) { d.insert(d.end(), more.begin(), more.end()); };
  append(branch::cost_params());  // v_ref and the cost weights, eq. (cost)
  append({
      // Penalties of eq. (ALM) (paper: all 1).
      {"rho_obs", K::kNumber, 10.0, "", 1e-6, big, {}, "penalty of G_obs (paper: 1; see README, solver scaling)"},
      {"rho_risk", K::kNumber, 10.0, "", 1e-6, big, {}, "penalty of G_risk (paper: 1; see README, solver scaling)"},
      {"rho_kin", K::kNumber, 1000.0, "", 1e-6, big, {}, "penalty of H_kin (paper: 1; see README, solver scaling)"},
      {"rho_cons", K::kNumber, 1.0, "", 1e-6, big, {}, "proximal penalty of the consensus constraint"},
      {"rho_cons_growth", K::kNumber, 1.02, "", 1.0, 10.0, {},
       "factor on rho_cons per ADMM iteration (paper: 1, fixed; see README, solver scaling)"},
      branch::rho_input_param(),
      // Termination, eqs. (ALMdualtol)–(ADMMdualtol).
      {"tol_alm_dual", K::kNumber, 0.15, "", 1e-9, big, {}, "epsilon_dual on ||grad L_z|| (paper: 0.15)"},
      {"tol_admm_primal", K::kNumber, 0.1, "", 1e-9, big, {}, "xi_pri on ||s_z - s~|| (paper: 0.1)"},
      {"tol_admm_dual", K::kNumber, 0.1, "", 1e-9, big, {}, "xi_dual on ||s~ - s~_prev|| (paper: 0.1)"},
      {"feasibility_tol", K::kNumber, 0.02, "m", 1e-9, big, {}, "largest constraint violation a converged plan may keep"},
      {"max_iterations", K::kInteger, 300.0, "", 1, 100000, {}, "ADMM iteration limit (paper: 300)"},
      {"newton_steps", K::kInteger, 2.0, "", 1, 100, {}, "Newton steps per branch per ADMM iteration"},
      branch::warm_start_shift_param(),
      // Risk regions, eqs. (centers), (risk_radius).
      {"occluded_regions", K::kInteger, 2.0, "", 0, 8, {}, "nearest occluded regions used (paper: 2)"},
      {"risk_circles_per_line", K::kInteger, 2.0, "", 1, 8, {}, "N_risk, circles per tangent line (paper: 2)"},
      {"risk_spacing", K::kNumber, 0.0, "m", 0.0, 100.0, {}, "d_risk between consecutive centres; 0: the occluder's radius"},
      {"risk_model", K::kChoice, std::string("braking"), "", 0, 0, {"reaction", "reachable", "braking", "paper"},
       "reachable: circle of step k grows as r_obs + v_obs,max·t_k up to eq. (risk_radius); reaction: the same, "
       "growing at most for T_r = control period + v_ref/max_decel (passive safety under replanning); paper: eq. "
       "(risk_radius) at every step; braking: r_obs + v_obs,max·T plus speed terms, passable slowly (risk_regions.hpp)"},
      {"risk_reveal", K::kBool, 0.0, "", 0, 1, {},
       "a risk circle constrains the planned states up to the first one from which its centre is in view, not the "
       "whole horizon (false: every state, as the paper; off by default, README, Obstacle-dense scenes; risk_reveal.hpp)"},
      {"predict_stop", K::kBool, 1.0, "", 0, 1, {},
       "a seen mover is predicted to stop where it would touch a standing obstacle in its way (false: constant "
       "velocity through everything, as eq. Gobs; prediction.hpp)"},
      {"risk_escape", K::kBool, 1.0, "", 0, 1, {},
       "when a solve fails while a moving obstacle is in view and in range, solve the step again without risk "
       "circles and execute that plan if it is usable (a seen mover outranks a hypothetical one; false: brake)"},
      {"risk_hiding_room", K::kBool, 1.0, "", 0, 1, {},
       "centre risk circles where a hidden obstacle fits, before the line enters another obstacle; regions without "
       "room are skipped (false: the tangent points of eq. (centers); README, Obstacle-dense scenes)"},
      {"risk_hidden_size", K::kNumber, -1.0, "m", -1.0, 100.0, {},
       "edge of the smallest hidden obstacle guarded against by the hiding room; -1: as large as the occluder"},
      {"risk_v_floor", K::kNumber, -1.0, "m/s", -1.0, 20.0, {},
       "speed used in eq. (risk_radius) below it (at rest it would divide by ~0); -1: risk_v_floor_ratio·v_ref"},
      {"risk_v_floor_ratio", K::kNumber, 0.55, "", 0.01, 10.0, {}, "speed floor as a fraction of v_ref (0.55·1.8 ≈ 1 m/s)"},
      {"risk_r_max", K::kNumber, -1.0, "m", -1.0, 100.0, {}, "cap on a risk radius; -1: risk_r_max_time·v_ref"},
      {"risk_r_max_time", K::kNumber, 1.65, "s", 0.01, 100.0, {}, "cap on a risk radius as v_ref·this time (1.65·1.8 ≈ 3 m)"},
      // Recovery after failed solves (ours; the paper gives no failure handling).
      {"recovery_iterations", K::kInteger, 60.0, "", 0, 100000, {},
       "ADMM iteration limit of the solves that follow a failed one (0: max_iterations)"},
      {"recovery_relax_after", K::kInteger, 0.0, "steps", 0, 100000, {},
       "consecutive failed solves after which the risk regions are relaxed one level (0: never)"},
      {"recovery_relax_levels", K::kInteger, 3.0, "", 0, 8, {},
       "relaxation levels: level L assumes v_obs,max·(1 − L/levels) and half v_ref; L = levels ignores risk regions"},
      {"recovery_rollout", K::kBool, 1.0, "", 0, 1, {},
       "after a failed solve, execute the best roll-out feasible for the failed problem that nears the guidance "
       "target, instead of braking (rollout_recovery.hpp)"},
      {"risk_sigma", K::kNumber, 1e-4, "m/s", 0.0, 1.0, {}, "regulariser sigma of eq. (risk_radius) (paper: 1e-4)"},
      {"reverse_distance", K::kNumber, 1.5, "m", 0.0, 20.0, {},
       "when min_speed < 0: distance backed out of a dead end (no free forward arc) after failed or held solves (0: never reverse)"},
      {"remember_obstacles", K::kBool, 1.0, "", 0, 1, {},
       "remember static obstacles seen in the last memory_time seconds while out of view (false: the paper's visible-only input; README, Robustness)"},
      {"memory_time", K::kNumber, 30.0, "s", 0.0, 3600.0, {}, "how long a remembered obstacle is kept after it was last seen"},
      {"blind_points", K::kInteger, 2.0, "", 0, 8, {},
       "risk circles at the nearest never-seen space hidden behind obstacles and now out of the field of view, where "
       "a hidden obstacle is not seen when it leaves (0: the paper's shadows of visible occluders only; seen_space.hpp, "
       "README, Robustness)"},
      {"blind_remembered", K::kInteger, 2.0, "", 0, 8, {},
       "risk circles (reachable sets) around the nearest remembered obstacles of a mover's size out of the field of "
       "view, which may start to move unseen (0: remembered obstacles stay static; seen_space.hpp)"},
      {"blind_mover_sides", K::kBool, 0.0, "", 0, 1, {},
       "blind_remembered counts a remembered obstacle as a possible mover only if also its longer side is at most "
       "1.25 x the default obstacle's (false: a bounding radius up to twice the default's, which takes in boards, "
       "wall pieces and large blocks; measured in the README, Robustness)"},
      {"path_corridor", K::kNumber, 1.5, "m", 0.0, 100.0, {},
       "half-width of the soft corridor around a bending reference path (3+ points) that planned states keep to, "
       "priced by w_path (0: off, the paper's C_guide at s(N) only; path_corridor.hpp, README)"},
      {"w_path", K::kNumber, 10.0, "", 0.0, 1e6, {}, "weight of the corridor's cost per state and squared metre outside"},
      {"blind_model", K::kChoice, std::string("reaction"), "", 0, 0, {"reaction", "reachable", "risk_model"},
       "circles of blind_points: reachable sets growing at v_obs,max for at most T_r = control period + "
       "v_ref/max_decel (reaction), without that bound (reachable), or as risk_model (risk_regions.hpp)"},
  });
  append(branch::scope_params());  // safety distances and scope
  return d;
}

PlannerInfo cmpc_info() {
  return family_info("cmpc", "CMPC", "occlusion-aware consistent MPC: 3 risk-region branches joined by a consensus segment",
                     {0.0, 0.5, 1.0}, 8, "consensus");
}
PlannerInfo cmpc0_info() {
  return family_info("cmpc0", "CMPC-0", "CMPC without consensus segment (N_c = 0); executes the most conservative branch",
                     {0.0, 0.5, 1.0}, 0, "conservative");
}
PlannerInfo mpc_best_info() {
  return family_info("mpc-best", "Single hypothesis MPC without risk region",
                     "one branch, visible obstacles only (best case)", {0.0}, 0, "consensus");
}
PlannerInfo mpc_worst_info() {
  return family_info("mpc-worst", "Single hypothesis MPC with risk region",
                     "one branch with risk regions at v_obs,max = 1 m/s (worst case)", {1.0}, 0, "consensus");
}

CmpcPlanner::CmpcPlanner(std::string name, ParamSet params)
    : Planner(std::move(params)), name_(std::move(name)), shared_(branch::read_shared_options(params_)) {
  use_obstacle_memory({params_.boolean("remember_obstacles"), params_.number("memory_time"), 30.0});
  const ParamSet& p = params_;
  branch_vobs_ = p.list("branch_vobs");
  if (branch_vobs_.empty() || static_cast<int>(branch_vobs_.size()) > solver::kMaxBranches)
    throw InputError("planner parameter 'branch_vobs' needs 1 to " + std::to_string(solver::kMaxBranches) +
                     " entries, got " + std::to_string(branch_vobs_.size()));
  consensus_steps_ = std::min(p.integer("consensus_steps"), shared_.horizon);
  executed_rule_ = p.choice("executed_branch");

  risk_params_.regions = p.integer("occluded_regions");
  risk_params_.circles_per_line = p.integer("risk_circles_per_line");
  risk_params_.d_risk = p.number("risk_spacing");
  risk_params_.reachable = p.choice("risk_model") != "paper";
  risk_reaction_ = p.choice("risk_model") == "reaction";
  risk_params_.braking = p.choice("risk_model") == "braking";
  risk_params_.hiding_room = p.boolean("risk_hiding_room");
  risk_reveal_ = p.boolean("risk_reveal");
  risk_escape_ = p.boolean("risk_escape");
  predict_stop_ = p.boolean("predict_stop");
  risk_params_.hidden_inscribed = p.number("risk_hidden_size") > 0.0 ? 0.5 * p.number("risk_hidden_size") : 0.0;
  risk_v_floor_ = p.number("risk_v_floor");
  risk_v_floor_ratio_ = p.number("risk_v_floor_ratio");
  risk_r_max_ = p.number("risk_r_max");
  risk_r_max_time_ = p.number("risk_r_max_time");
  recovery_iterations_ = p.integer("recovery_iterations");
  recovery_rollout_ = p.boolean("recovery_rollout");
  branch::ReverseParams rp;
  rp.distance = p.number("reverse_distance");
  rp.margin = shared_.safety_margin;
  reverse_.set_params(rp);
  relax_after_ = p.integer("recovery_relax_after");
  relax_levels_ = p.integer("recovery_relax_levels");
  risk_params_.sigma = p.number("risk_sigma");
  risk_params_.blind_reachable = p.choice("blind_model") != "risk_model";
  blind_reaction_ = p.choice("blind_model") == "reaction";
  SeenSpaceParams sp;
  // Blind circles exist only in branches with risk regions (v_obs,max > 0): without one, no grid.
  const bool any_risk = std::any_of(branch_vobs_.begin(), branch_vobs_.end(), [](double v) { return v > 0.0; });
  sp.points = any_risk ? p.integer("blind_points") : 0;
  sp.remembered_points = any_risk ? p.integer("blind_remembered") : 0;
  sp.mover_sides = p.boolean("blind_mover_sides");
  seen_ = SeenSpace(sp);
  PathCorridorParams cp;
  cp.half_width = p.number("path_corridor");
  cp.weight = p.number("w_path");
  corridor_ = PathCorridor(cp);
  risk_params_.containment_clearance = std::max(risk_params_.containment_clearance, shared_.safety_margin + 0.05);

  solver::SolverOptions& o = solver_.options();
  max_iterations_ = p.integer("max_iterations");
  o.max_iterations = max_iterations_;
  o.eps_dual = p.number("tol_alm_dual");
  o.xi_pri = p.number("tol_admm_primal");
  o.xi_dual = p.number("tol_admm_dual");
  o.feasibility_tol = p.number("feasibility_tol");
  o.inner.max_newton_steps = p.integer("newton_steps");
  o.inner.grad_tol = o.eps_dual;
  o.schedule = solver::ConsensusSchedule::paper(p.number("rho_cons"));
  o.schedule.rho_growth = p.number("rho_cons_growth");

  guidance_ = GuidancePlanner(shared_.guidance());

  problem_.horizon = shared_.horizon;
  problem_.dt = shared_.dt;
  problem_.n_consensus = branch_vobs_.size() > 1 ? consensus_steps_ : 0;
  problem_.n_branches = static_cast<int>(branch_vobs_.size());
  problem_.weights = shared_.weights;
  problem_.penalties = {p.number("rho_kin"), p.number("rho_obs"), p.number("rho_risk"), shared_.rho_input};
  branch_risk_.resize(branch_vobs_.size());
}

void CmpcPlanner::do_reset(std::uint64_t /*seed*/) {
  solver_.reset();
  fallback_.reset();
  reverse_.reset();
  seen_.clear();
  have_plan_ = false;
  failures_ = 0;
  successes_ = 0;
  held_ = 0;
  relax_level_ = 0;
}

double CmpcPlanner::relax_vobs_scale() const {
  if (relax_levels_ <= 0 || relax_level_ <= 0) return 1.0;
  return std::max(0.0, 1.0 - static_cast<double>(relax_level_) / relax_levels_);
}

void CmpcPlanner::note_outcome(bool ok, bool held) {
  const auto climb = [this] {
    if (relax_level_ < relax_levels_) ++relax_level_;
    successes_ = 0;
  };
  if (!ok) {
    held_ = 0;
    successes_ = 0;
    ++failures_;
    if (relax_after_ > 0 && failures_ % relax_after_ == 0) climb();
    return;
  }
  failures_ = 0;
  // A usable plan that keeps the robot standing is a failure to make progress too: risk regions
  // that close the way converge to "stand still", not to an infeasible solve. After
  // 4·recovery_relax_after such steps in a row the ladder is climbed one level.
  held_ = held ? held_ + 1 : 0;
  if (relax_after_ > 0 && held_ >= 4 * relax_after_) {
    held_ = 0;
    climb();
    return;
  }
  // Back to the stricter level after 8·recovery_relax_after good steps that move the robot.
  if (relax_level_ > 0 && !held && ++successes_ >= 8 * std::max(relax_after_, 1)) {
    --relax_level_;
    successes_ = 0;
  }
}

void CmpcPlanner::seed_braking(const Observation& obs, const Plan& out) {
  // The braking plan being executed, continued at the deceleration limit: the next solve starts
  // from it instead of a failed iterate (or a cold start at the measured speed).
  const RobotSpec& r = *obs.robot;
  const double kappa = out.v_cmd > 1e-6 ? out.omega_cmd / out.v_cmd : 0.0;
  for (int k = 0; k < shared_.horizon; ++k) {
    const double v = std::max(0.0, out.v_cmd - r.max_decel * shared_.dt * k);
    seed_[k] = solver::Input(v, kappa * v);
  }
  solver_.seed_rollout(seed_.data(), shared_.horizon);
}

bool CmpcPlanner::escape_without_risk(const Observation& obs, Plan& out) {
  // A seen mover within the obstacle range: in view, or tracked since it left the view
  // (obstacle_memory.hpp: remembered static blocks do not count).
  bool mover = false;
  for (const VisibleObstacle& o : obs.obstacles)
    if (!o.remembered && norm(o.velocity) > kEscapeMoverSpeed && distance(o.box.c, obs.pose.p) <= shared_.obstacle_range)
      mover = true;
  bool any_risk = false;
  for (int z = 0; z < problem_.n_branches; ++z) any_risk = any_risk || problem_.branches[z].n_risk > 0;
  if (!mover || !any_risk) return false;
  // The risk circles leave problem_ for the rest of this step: should this solve fail too, the
  // roll-out search after it also works on the problem without them.
  for (int z = 0; z < problem_.n_branches; ++z) {
    problem_.branches[z].n_risk = 0;
    branch_risk_[z].clear();
  }
  // Cold (never from the failed iterate), with the full iteration budget, not the recovery bound.
  solver_.reset();
  solver_.options().max_iterations = max_iterations_;
  const solver::SolveReport& rep = solver_.solve(problem_);
  if (rep.status == solver::SolveStatus::kBadInput || !rep.usable(solver_.options().feasibility_tol)) {
    solver_.reset();
    return false;
  }
  out.risk_regions.clear();
  out.occluded_regions.clear();
  fill_plan(obs, rep, out);
  const int pick = apply_first_input(out);
  // Still a fallback step (the full problem failed): counted and traced as one.
  out.status = PlanStatus::kFallback;
  out.telemetry.fallback = true;
  have_plan_ = true;
  fallback_.remember(solver_, std::max(pick, 0), shared_.horizon, obs.t, shared_.dt);
  return true;
}

void CmpcPlanner::predict_sight_path(const Observation& obs, int z) {
  const int n = shared_.horizon;
  sight_.resize(static_cast<std::size_t>(n));
  const double offset = shared_.plan_offset(*obs.robot);  // states are planned points; the sensor is at the footprint centre
  if (!have_plan_) {
    // Straight on at the measured speed.
    const Vec2 h{std::cos(obs.pose.theta), std::sin(obs.pose.theta)};
    const double v = std::max(obs.v, 0.0);
    for (int k = 1; k <= n; ++k) sight_[static_cast<std::size_t>(k - 1)] = {obs.pose.p + h * (v * k * shared_.dt), obs.pose.theta};
    return;
  }
  // The last plan's s(k + shift), linearly interpolated, held at s(N).
  const double shift = shared_.shift_for(obs.control_period);
  for (int k = 1; k <= n; ++k) {
    const solver::State s = shifted_plan_state(z, k, shift);
    const Vec2 h{std::cos(s(2)), std::sin(s(2))};
    sight_[static_cast<std::size_t>(k - 1)] = {Vec2{s(0), s(1)} + h * offset, s(2)};
  }
}

solver::State CmpcPlanner::shifted_plan_state(int z, int k, double shift) const {
  const int n = shared_.horizon;
  const double at = std::min(static_cast<double>(n), k + shift);
  const int i0 = std::min(static_cast<int>(std::floor(at)), n);
  const int i1 = std::min(i0 + 1, n);
  const double w = at - i0;
  const solver::State a = solver_.state(z, i0), b = solver_.state(z, i1);
  return {a(0) + w * (b(0) - a(0)), a(1) + w * (b(1) - a(1)), a(2) + w * (b(2) - a(2))};
}

void CmpcPlanner::fill_keep_in(const Observation& obs, int z, double excess_now, solver::BranchSpec& b) const {
  const int n = problem_.horizon;
  const double dt = problem_.dt;
  const double shift = shared_.shift_for(obs.control_period);
  // How far along the path a state k + 1 steps ahead may be: at the speed limit, plus 2 m.
  const double v_fast = std::max(obs.robot->max_speed, problem_.v_ref);
  const Vec2 s0{problem_.s0(0), problem_.s0(1)};
  const Vec2 h{std::cos(problem_.s0(2)), std::sin(problem_.s0(2))};
  for (int k = 0; k < n; ++k) {
    // The warm start's point of s(k+1): the last usable plan's s(k + 1 + shift), linearly
    // interpolated and held at s(N); without one, straight on at the measured speed.
    Vec2 q = s0 + h * (std::max(obs.v, 0.0) * (k + 1) * dt);
    if (have_plan_) {
      const solver::State sk = shifted_plan_state(z, k + 1, shift);
      q = {sk(0), sk(1)};
    }
    const KeepInHalfPlane row = corridor_.row(q, v_fast * (k + 1) * dt + 2.0);
    const double slack = std::max(0.0, excess_now - kCorridorReturnRate * (k + 1) * dt);
    b.keep_in[static_cast<std::size_t>(k)].a = Eigen::Vector2d(row.a.x, row.a.y);
    b.keep_in[static_cast<std::size_t>(k)].b = row.b - slack;
  }
  b.keep_in_weight = corridor_.params().weight;
}

solver::InputCheck CmpcPlanner::build_problem(const Observation& obs, const GuidanceResult& guide) {
  const RobotSpec& robot = *obs.robot;
  const BodyShape body = shared_.body(robot);  // the robot in every keep-out circle, at the planned point
  branch::set_measured_state(obs, shared_.v_ref_param, problem_, body.offset);
  // Speed floor and cap of eq. (risk_radius) relative to the robot's reference speed (defaults).
  // (The nominal reference speed, not the goal approach's lower one: approach_speed in branch_common.)
  const double v_ref = branch::nominal_v_ref(obs, shared_.v_ref_param);
  risk_params_.v_floor = risk_v_floor_ > 0.0 ? risk_v_floor_ : std::max(0.05, risk_v_floor_ratio_ * v_ref);
  risk_params_.r_max = risk_r_max_ > 0.0 ? risk_r_max_ : std::max(0.1, risk_r_max_time_ * v_ref);
  // Reaction bound (risk_model = reaction, and blind_model = reaction for the blind points): time
  // to see an emerging obstacle at the next plan and brake to a stop from the reference speed.
  const double reaction_time = obs.control_period + v_ref / std::max(robot.max_decel, 1e-6);
  risk_params_.reaction_time = risk_reaction_ ? reaction_time : 0.0;
  risk_params_.blind_reaction_time = blind_reaction_ ? reaction_time : 0.0;
  risk_params_.braking_delay = obs.control_period;
  risk_params_.braking_decel = robot.max_decel;
  // The containment rule measures from the observed pose, the footprint centre (offset 0); the
  // circle footprint keeps the bounding-radius rule.
  risk_params_.body = body.half_length > 0.0 ? body : BodyShape{};
  risk_params_.body.offset = 0.0;
  // Relaxation after repeated failures: slower assumed hidden obstacles and half the speed.
  const double vobs_scale = relax_vobs_scale();
  if (relax_level_ > 0) problem_.v_ref *= 0.5;
  const Vec2 target = branch::terminal_target(guidance_, guide, problem_.v_ref * problem_.horizon * problem_.dt);

  // Occluded regions of the nearest occluders (eq. occluded region), shared by every branch.
  select_risk_regions(obs, risk_params_, regions_);
  // Never-seen space outside the field of view (ours; seen_space.hpp), shared likewise.
  seen_.blind_points(obs, blind_);

  // Visible obstacles, nearest first, within range: moving keep-out circles (eq. Gobs) with the
  // constant-velocity prediction c(k) = c0 + v·k·dt.
  branch::obstacles_in_range(obs, shared_.obstacle_range, obstacle_order_);
  // Where each seen mover would stop at a standing obstacle in its way (predict_stop).
  stop_times_.assign(obs.obstacles.size(), std::numeric_limits<double>::infinity());
  if (predict_stop_)
    for (int idx : obstacle_order_)
      if (norm(obs.obstacles[static_cast<std::size_t>(idx)].velocity) > 0.0)
        stop_times_[static_cast<std::size_t>(idx)] = stop_time(obs.obstacles, static_cast<std::size_t>(idx), problem_.horizon * problem_.dt);

  // The bending reference path's corridor (path_corridor.hpp), from the solver's planned point.
  const bool corridor = corridor_.applies(obs.reference_path);
  double excess_now = 0.0;
  if (corridor) {
    const Vec2 s0{problem_.s0(0), problem_.s0(1)};
    corridor_.update_progress(*obs.reference_path, s0, obs.step == 0);
    // A robot already outside the corridor (it overshot a turn, or avoided something) is let back
    // in gradually, as the containment rule does for risk circles: state k may still be outside
    // by what the robot is now less kCorridorReturnRate·t_k, so that s(1) is never priced for
    // where the car cannot help being.
    const KeepInHalfPlane now = corridor_.row(s0, 2.0);
    excess_now = std::max(0.0, dot(now.a, s0) + now.b);
  }

  for (int z = 0; z < problem_.n_branches; ++z) {
    solver::BranchSpec& b = problem_.branches[z];
    b = solver::BranchSpec{};
    b.guidance = Eigen::Vector2d(target.x, target.y);
    if (corridor) fill_keep_in(obs, z, excess_now, b);
    b.consensus_weight = 1.0;  // eq. (consensus update): the plain mean over N_z branches
    // Risk circles of this branch's v_obs,max (eqs. centers, risk_radius).
    branch_risk_[z].clear();
    const double vobs = branch_vobs_[z] * vobs_scale;
    if (vobs > 0.0 && !regions_.empty()) compute_risk_regions(obs, regions_, vobs, risk_params_, branch_risk_[z]);
    if (vobs > 0.0 && !blind_.empty()) compute_blind_risk_regions(obs, blind_, vobs, risk_params_, branch_risk_[z]);
    const int risk_n = std::min<int>(static_cast<int>(branch_risk_[z].size()), solver::kMaxCirclesPerStep / 4);
    branch_risk_[z].resize(risk_n);
    const bool reveal = risk_reveal_ && risk_n > 0;
    if (reveal) predict_sight_path(obs, z);
    solver::InputCheck added = branch::add_visible_obstacles(obs, obstacle_order_, body, shared_.safety_margin,
                                                             solver::kMaxCirclesPerStep - risk_n, shared_.obstacle_range, b,
                                                             &stop_times_);
    for (std::size_t i = 0; added.ok() && i < branch_risk_[z].size(); ++i) {
      const RiskCircle& rc = branch_risk_[z][i];
      solver::MovingCircle c;
      c.c0 = Eigen::Vector2d(rc.circle.c.x, rc.circle.c.y);
      c.r = rc.circle.r;
      if (rc.speed_gain > 0.0 || rc.speed_gain2 > 0.0) {
        c.speed_gain = rc.speed_gain;
        c.speed_gain2 = rc.speed_gain2;
      } else if (rc.growth > 0.0) {
        c.r_start = rc.r_start;
        c.growth = rc.growth;
      }
      branch::fit_to_body(body, shared_.safety_margin, c);
      // Cut after the first planned state that sees the centre (risk_reveal.hpp); blind points stay whole.
      if (reveal && rc.region >= 0) {
        const int seen = first_state_seeing(obs, rc.circle.c, regions_[static_cast<std::size_t>(rc.region)].obstacle_index,
                                            sight_.data(), shared_.horizon);
        if (seen <= shared_.horizon) c.last_step = seen;
      }
      // Identity: the occluder piece of its region, the tangent line and i of eq. (centers); a
      // blind point's cell.
      c.id = rc.region < 0 ? branch::circle_id(branch::CircleKind::kBlind, static_cast<int>(rc.blind_key), 0)
                           : branch::circle_id(branch::CircleKind::kRisk, rc.obstacle_id,
                                               (static_cast<std::int64_t>(regions_[rc.region].piece) << 12) |
                                                   (rc.line << 11) | (rc.index & 0x7FF));
      added = b.add_risk(c);
    }
    if (!added.ok()) return added;
  }
  return {};
}

int CmpcPlanner::apply_first_input(Plan& out) const {
  const int pick = pick_executed_branch();
  out.executed_branch = std::max(pick, 0);
  const solver::Input u0 = pick >= 0 ? solver::Input(solver_.input(pick, 0)) : branch::weighted_first_input(solver_, problem_);
  out.v_cmd = u0(0);
  out.omega_cmd = u0(1);
  return pick;
}

int CmpcPlanner::pick_executed_branch() const {
  const int n = static_cast<int>(branch_vobs_.size());
  if (n == 1) return 0;
  if (executed_rule_ == "mean") return -1;  // the mean of the branches' first inputs
  if (executed_rule_ == "consensus" && problem_.n_consensus > 0) return -1;  // the consensus segment
  // "consensus" without a consensus segment (T_c = 0) is CMPC-0: the most conservative branch,
  // so that `cmpc` at consensus_steps = 0 and `cmpc0` are one configuration.
  if (executed_rule_ == "efficient")
    return static_cast<int>(std::min_element(branch_vobs_.begin(), branch_vobs_.end()) - branch_vobs_.begin());
  if (executed_rule_ == "conservative" || executed_rule_ == "consensus")
    return static_cast<int>(std::max_element(branch_vobs_.begin(), branch_vobs_.end()) - branch_vobs_.begin());
  return -1;
}

void CmpcPlanner::fill_plan(const Observation& obs, const solver::SolveReport& rep, Plan& out) const {
  out.consensus_steps = problem_.n_consensus;
  out.branches.resize(problem_.n_branches);
  for (int z = 0; z < problem_.n_branches; ++z) {
    PlannedTrajectory& t = out.branches[z];
    t.label = branch_label(branch_vobs_[z]);
    t.probability = 1.0 / problem_.n_branches;
    branch::copy_trajectory(solver_, z, shared_.horizon, t, shared_.plan_offset(*obs.robot));
    for (const RiskCircle& rc : branch_risk_[z]) out.risk_regions.push_back({z, rc.circle});
  }
  for (const OccludedRegion& r : regions_) branch::record_occluded_region(r, obs, out);
  branch::copy_telemetry(rep, out.telemetry);
}

void CmpcPlanner::do_plan(const Observation& obs, Plan& out) {
  // Guidance point for the horizon end (C_guide), seeded per step for determinism.
  const GuidanceResult guide = guidance_.plan(obs, derive_seed(obs.seed, static_cast<std::uint64_t>(obs.step)));
  // What the sensor has seen so far (blind hiding points; seen_space.hpp).
  if (seen_.params().points > 0) {
    if (obs.step == 0) seen_.clear();
    seen_.update(obs);
  }
  out.guidance_path = guidance_.path();
  out.guidance_point = guide.point;

  // Backing out of a dead end (reverse_manoeuvre.hpp): while a manoeuvre runs, or when the robot
  // is stuck (a failed solve, or 5 held ones, while standing) and no forward arc is free.
  const bool stuck = failures_ >= 1 || held_ >= 5;
  if (reverse_.active() || (stuck && reverse_.try_start(obs, guide.point))) {
    reverse_.command(obs, out);
    solver_.reset();  // the next solve starts from the new pose, cold
    have_plan_ = false;
    failures_ = 0;
    held_ = 0;
    return;
  }

  const solver::InputCheck built = build_problem(obs, guide);
  solver::SolverOptions& o = solver_.options();
  // Bounded effort while recovering from a failed solve (the next solve starts from the braking plan).
  o.max_iterations = failures_ > 0 && recovery_iterations_ > 0 ? std::min(max_iterations_, recovery_iterations_)
                                                               : max_iterations_;
  o.warm_start_shift = shared_.shift_for(obs.control_period);

  // Bad numbers in the problem (e.g. a non-finite obstacle, a circle that did not fit): a failed
  // step like any other, braked through, with the warm start dropped.
  const solver::SolveReport* rep = built.ok() ? &solver_.solve(problem_) : nullptr;
  have_plan_ = rep != nullptr && rep->status != solver::SolveStatus::kBadInput && rep->usable(o.feasibility_tol);
  if (rep == nullptr || rep->status == solver::SolveStatus::kBadInput) {
    solver_.reset();
    fallback_.apply(obs, out);
    note_outcome(false);
    return;
  }
  fill_plan(obs, *rep, out);
  if (!rep->usable(o.feasibility_tol)) {
    note_outcome(false);
    // A roll-out feasible for this very problem (rollout_recovery.hpp), when one makes progress:
    // executed, and the next solve starts from it.
    // After 10 failed solves in a row (1 s at 10 Hz) any feasible roll-out that moves will do.
    constexpr int kEscapeAfter = 10;
    if (risk_escape_ && escape_without_risk(obs, out)) return;
    if (recovery_rollout_ && rollout_search_.best(problem_, failures_ >= kEscapeAfter, rollout_)) {
      // Still a fallback step (the optimiser failed): counted and traced as one.
      out.v_cmd = rollout_.inputs[0](0);
      out.omega_cmd = rollout_.inputs[0](1);
      out.status = PlanStatus::kFallback;
      out.telemetry.fallback = true;
      solver_.seed_rollout(rollout_.inputs.data(), static_cast<int>(rollout_.inputs.size()));
      return;
    }
    // Never warm-start from a failed iterate (an infeasible step can leave it far off): the next
    // solve starts from the braking plan applied now.
    fallback_.apply(obs, out);
    seed_braking(obs, out);
    return;
  }

  // Executed control: the first input of the consensus segment (weighted mean of u_z(0)), or the
  // branch the rule picks when there is no consensus.
  const int pick = apply_first_input(out);
  out.status = rep->converged ? PlanStatus::kConverged : PlanStatus::kMaxIterations;
  // Held: crawling below a fifth of the reference speed, and commanded to.
  const double held_speed = 0.2 * branch::nominal_v_ref(obs, shared_.v_ref_param);
  note_outcome(true, obs.v < held_speed && out.v_cmd < held_speed);

  // Remember this plan's inputs for a later fallback.
  fallback_.remember(solver_, std::max(pick, 0), shared_.horizon, obs.t, shared_.dt);
}

}  // namespace occnav
