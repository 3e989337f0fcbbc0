// Consensus ADMM over branches with an ALM-Newton branch solver (see the header).
#include "occnav/solver/consensus_solver.hpp"

#include "occnav/core/deadline.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>

namespace occnav::solver {

namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

// ---- schedule ----

double ConsensusSchedule::rho_at(int iteration) const {
  if (iteration == 0) return rho_first;
  double rho = rho_init;
  for (int i = 1; i < iteration && rho < rho_max; ++i) rho *= rho_growth;
  return std::min(rho, rho_max);
}

ConsensusSchedule ConsensusSchedule::paper(double rho_cons) {
  ConsensusSchedule s;
  s.rho_first = s.rho_init = rho_cons;
  s.rho_growth = 1.0;
  s.stop = StopRule::kPaper;
  return s;
}

ConsensusSchedule ConsensusSchedule::control_tree(double mu_init, double mu_inc) {
  ConsensusSchedule s;
  s.rho_first = 0.0;            // μ = 0: independent branch solves first
  s.rho_init = 0.5 * mu_init;   // ρ = μ/2
  s.rho_growth = mu_inc;
  s.stop = StopRule::kControlTree;
  return s;
}

SolverOptions SolverOptions::control_tree() {
  SolverOptions o;
  o.schedule = ConsensusSchedule::control_tree();
  o.max_iterations = 100;
  o.inner.max_newton_steps = 20;
  o.inner.grad_tol = 1e-2;
  o.inner.step_tol = 1e-2;
  o.inner.max_step = 0.2;
  o.inner.max_al_rounds = 10;
  o.inner.al_tol = 1e-2;
  o.inner.lm_init = 1.0;  // Levenberg–Marquardt damping from 1, as the original
  o.penalty_check_every = 0;  // the original's fixed penalties
  return o;
}

const char* to_string(SolveStatus s) {
  switch (s) {
    case SolveStatus::kConverged: return "converged";
    case SolveStatus::kStopped: return "stopped";
    case SolveStatus::kMaxIterations: return "max_iterations";
    case SolveStatus::kNonFinite: return "non_finite";
    case SolveStatus::kBadInput: return "bad_input";
  }
  return "?";
}

// ---- workspace (allocated once, in the constructor) ----

namespace {

struct BranchWork {
  std::array<StageVec, kMaxHorizon> x{};        // current iterate x_0 … x_{N−1}
  std::array<StageVec, kMaxHorizon> x_trial{};  // line-search trial point
  std::array<StageVec, kMaxHorizon> grad{};     // ∇L_z
  std::array<StageVec, kMaxHorizon> step{};     // Newton direction
  std::array<StageMat, kMaxHorizon> d{};        // Hessian diagonal blocks
  std::array<StageMat, kMaxHorizon> e{};        // Hessian sub-diagonal blocks
  BlockTridiagonalFactor factor;
  BranchDuals duals;
  double lm = 1e-4;      // Levenberg–Marquardt damping, carried across iterations of one solve
  double checked_violation = 0.0;  // max violation at the last penalty-escalation check
  BranchReport report;
};

double squared_norm(const StageVec* v, int n) {
  double s = 0.0;
  for (int k = 0; k < n; ++k) s += v[k].squaredNorm();
  return s;
}

bool all_finite(const StageVec* v, int n) {
  for (int k = 0; k < n; ++k)
    if (!v[k].allFinite()) return false;
  return true;
}

// One Newton step on L_z from b.x, given the linearisation already in b.grad/b.d/b.e with value
// l0. Returns the ‖Δx‖∞ of the accepted step (0 when no descent step was found).
double newton_step(const ProblemSpec& p, int z, BranchWork& b, const ConsensusTerm& cons, PenaltyRule rule,
                   const InnerOptions& in, double l0) {
  const int n = p.horizon;
  for (int attempt = 0; attempt < 8; ++attempt) {
    // (H + μ_LM·I)·Δx = −∇L_z, block-tridiagonal Cholesky
    if (!factor_block_tridiagonal(b.d.data(), b.e.data(), n, b.lm, b.factor)) {
      b.lm = std::min(in.lm_max, std::max(b.lm * 10.0, 1e-6));
      continue;
    }
    solve_block_tridiagonal(b.factor, b.grad.data(), b.step.data());
    double step_inf = 0.0, slope = 0.0;
    for (int k = 0; k < n; ++k) {
      b.step[k] = -b.step[k];
      step_inf = std::max(step_inf, b.step[k].cwiseAbs().maxCoeff());
    }
    // Cap ‖Δx‖∞ (control tree: 0.2)
    if (step_inf > in.max_step) {
      const double s = in.max_step / step_inf;
      for (int k = 0; k < n; ++k) b.step[k] *= s;
      step_inf = in.max_step;
    }
    for (int k = 0; k < n; ++k) slope += b.grad[k].dot(b.step[k]);
    if (!(slope < 0.0)) {  // not a descent direction (or NaN): damp harder
      b.lm = std::min(in.lm_max, std::max(b.lm * 10.0, 1e-6));
      continue;
    }
    // Armijo backtracking on L_z
    double alpha = 1.0;
    for (int bt = 0; bt <= in.max_backtracks; ++bt, alpha *= 0.5) {
      for (int k = 0; k < n; ++k) b.x_trial[k] = b.x[k] + alpha * b.step[k];
      const double lt = lagrangian(p, z, b.x_trial.data(), b.duals, cons, rule);
      if (lt <= l0 + in.armijo_c * alpha * slope) {
        std::copy_n(b.x_trial.begin(), n, b.x.begin());
        b.lm = alpha == 1.0 ? std::max(in.lm_min, b.lm * (1.0 / 3.0)) : std::min(in.lm_max, b.lm * 2.0);
        ++b.report.newton_steps;
        return alpha * step_inf;
      }
    }
    b.lm = std::min(in.lm_max, std::max(b.lm * 10.0, 1e-6));
  }
  return 0.0;
}

// Warm start: moves the previous solution of one branch (primal and multipliers) `shift` stages
// earlier in time. The integer part shifts whole stages, the new last stages repeating the last
// input rolled out through eq. (ctrl system detail) and the last multipliers; a fractional part f
// then interpolates, stage k becoming (1 − f)·stage k + f·stage k+1 (beyond the horizon: one more
// roll-out stage). `n_circles`: the previous solve's circle count (the multiplier rows in use).
void shift_warm_start(const ProblemSpec& p, double shift, int n_circles, BranchWork& b) {
  const int n = p.horizon;
  const int whole = static_cast<int>(shift);
  const double f = shift - whole;
  BranchDuals& du = b.duals;
  auto roll_out = [&](const StageVec& prev) {
    StageVec x;
    x.head<kNu>() = prev.head<kNu>();
    x.tail<kNs>() = unicycle_step(state_of(prev), input_of(prev), p.dt);
    return x;
  };
  if (whole > 0) {
    for (int k = 0; k + whole < n; ++k) {
      b.x[k] = b.x[k + whole];
      du.kin[k] = du.kin[k + whole];
      du.circle[k] = du.circle[k + whole];
      du.input[k] = du.input[k + whole];
      du.cons[k] = du.cons[k + whole];
    }
    for (int k = n - whole; k < n; ++k) {
      b.x[k] = roll_out(b.x[k - 1]);
      du.kin[k] = du.kin[k - 1];
      du.circle[k] = du.circle[k - 1];
      du.input[k] = du.input[k - 1];
      du.cons[k].setZero();
    }
  }
  if (f > 0.0) {
    const double g = 1.0 - f;
    const StageVec beyond = roll_out(b.x[n - 1]);
    for (int k = 0; k < n; ++k) {
      const bool last = k + 1 == n;  // the next stage is the roll-out; multipliers repeat
      b.x[k] = g * b.x[k] + f * (last ? beyond : b.x[k + 1]);
      if (last) {
        du.cons[k] = g * du.cons[k];
        continue;
      }
      du.kin[k] = g * du.kin[k] + f * du.kin[k + 1];
      du.input[k] = g * du.input[k] + f * du.input[k + 1];
      du.cons[k] = g * du.cons[k] + f * du.cons[k + 1];
      for (int j = 0; j < n_circles; ++j) du.circle[k][j] = g * du.circle[k][j] + f * du.circle[k + 1][j];
    }
  }
}

// Warm start: the circle multipliers of the previous solve (ids old_ids[0, old_n), the first
// old_obstacles of them obstacles) moved to the slots of the same circles in `now` by
// MovingCircle::id, kind by kind; circles not matched start at 0 (MovingCircle::id documents the
// rule for circles without an id).
void remap_circle_duals(const BranchSpec& now, const std::int64_t* old_ids, int old_obstacles, int old_n, int horizon,
                        BranchDuals& du) {
  const int n_now = now.n_circles();
  std::array<int, kMaxCirclesPerStep> src{};
  std::array<bool, kMaxCirclesPerStep> used{};
  bool identity = n_now == old_n;
  for (int j = 0; j < n_now; ++j) {
    const bool obstacle = j < now.n_obstacles;
    const int lo = obstacle ? 0 : old_obstacles, hi = obstacle ? old_obstacles : old_n;
    const std::int64_t id = now.circles[j].id;
    src[j] = -1;
    if (id < 0) {
      if (n_now == old_n && j >= lo && j < hi && old_ids[j] < 0) src[j] = j;
    } else if (j >= lo && j < hi && !used[j] && old_ids[j] == id) {
      src[j] = j;  // same slot: the common case
    } else {
      for (int i = lo; i < hi; ++i)
        if (!used[i] && old_ids[i] == id) {
          src[j] = i;
          break;
        }
    }
    if (src[j] >= 0) used[src[j]] = true;
    identity = identity && src[j] == j;
  }
  if (identity) return;
  for (int k = 0; k < horizon; ++k) {
    auto& row = du.circle[k];
    const auto old = row;
    for (int j = 0; j < n_now; ++j) row[j] = src[j] >= 0 ? old[src[j]] : 0.0;
    for (int j = n_now; j < kMaxCirclesPerStep; ++j) row[j] = 0.0;
  }
}

// Eq. (unconstrainted) and eqs. (constrained1)–(constrained3) for one branch in one ADMM iteration.
void branch_iteration(const ProblemSpec& p, int z, BranchWork& b, const ConsensusTerm& cons, PenaltyRule rule,
                      const InnerOptions& in) {
  const int n = p.horizon;
  for (int round = 0; round < in.max_al_rounds; ++round) {
    // Newton phase: linearise, test, step; the last linearisation gives ‖∇L_z‖ at the result.
    for (int it = 0;; ++it) {
      // No Newton step follows the last linearisation: its Hessian blocks would go unused.
      const double l0 = it >= in.max_newton_steps
                            ? gradient(p, z, b.x.data(), b.duals, cons, rule, b.grad.data())
                            : linearize(p, z, b.x.data(), b.duals, cons, rule, b.grad.data(), b.d.data(), b.e.data());
      b.report.grad_norm = std::sqrt(squared_norm(b.grad.data(), n));
      if (!std::isfinite(b.report.grad_norm) || b.report.grad_norm <= in.grad_tol || it >= in.max_newton_steps) break;
      const double moved = newton_step(p, z, b, cons, rule, in, l0);
      if (moved <= in.step_tol) {  // converged in x (or stuck): refresh the gradient and stop
        gradient(p, z, b.x.data(), b.duals, cons, rule, b.grad.data());
        b.report.grad_norm = std::sqrt(squared_norm(b.grad.data(), n));
        break;
      }
    }
    // ALM multiplier updates
    b.report.violation = update_constraint_duals(p, z, b.x.data(), b.duals);  // feasibility of b.x
    if (round + 1 < in.max_al_rounds && in.al_tol > 0.0 && b.report.violation.max() <= in.al_tol) break;
  }
}

}  // namespace

struct ConsensusSolver::Workspace {
  std::array<BranchWork, kMaxBranches> branch{};
  std::array<StageVec, kMaxHorizon> target{};       // x̃ on the consensus stages
  std::array<StageVec, kMaxHorizon> target_prev{};  // x̃ of the previous iteration
  ProblemSpec problem;                              // last problem solved
  SolveReport report;
  bool has_warm = false;
  int warm_horizon = 0, warm_branches = 0;
  std::array<int, kMaxBranches> warm_circles{};    // circle count of each branch at the last solve
  std::array<int, kMaxBranches> warm_obstacles{};  // obstacle count of each branch at the last solve
  std::array<std::array<std::int64_t, kMaxCirclesPerStep>, kMaxBranches> warm_ids{};  // their MovingCircle::id
  std::array<Input, kMaxHorizon> seed{};  // seed_rollout() inputs
  int seed_n = 0;
  int calls = 0;
};

ConsensusSolver::ConsensusSolver(SolverOptions options)
    : options_(std::move(options)), ws_(std::make_unique<Workspace>()) {}
ConsensusSolver::~ConsensusSolver() = default;
ConsensusSolver::ConsensusSolver(ConsensusSolver&&) noexcept = default;
ConsensusSolver& ConsensusSolver::operator=(ConsensusSolver&&) noexcept = default;

void ConsensusSolver::reset() { ws_->has_warm = false; }
void ConsensusSolver::seed_rollout(const Input* u, int n) {
  ws_->seed_n = std::clamp(n, 0, kMaxHorizon);
  for (int k = 0; k < ws_->seed_n; ++k) ws_->seed[k] = u[k];
}
const SolveReport& ConsensusSolver::report() const { return ws_->report; }
const ProblemSpec& ConsensusSolver::problem() const { return ws_->problem; }
const StageVec* ConsensusSolver::stages(int branch) const { return ws_->branch[branch].x.data(); }
const BranchDuals& ConsensusSolver::duals(int branch) const { return ws_->branch[branch].duals; }
State ConsensusSolver::state(int branch, int k) const {
  return k == 0 ? ws_->problem.s0 : state_of(ws_->branch[branch].x[k - 1]);
}
Input ConsensusSolver::input(int branch, int k) const { return input_of(ws_->branch[branch].x[k]); }

const SolveReport& ConsensusSolver::solve(const ProblemSpec& problem) {
  Workspace& w = *ws_;
  if (const InputCheck check = problem.validate(); !check.ok()) {
    // Refused: nothing else changes (warm start, last problem, call count).
    w.report = SolveReport{};
    w.report.status = SolveStatus::kBadInput;
    w.report.call_index = w.calls;
    w.report.input = check;
    return w.report;
  }
  const auto t_start = std::chrono::steady_clock::now();
  w.problem = problem;
  const ProblemSpec& p = w.problem;
  const SolverOptions& o = options_;
  const int n = p.horizon;
  const int nb = p.n_branches;
  const int call = w.calls++;
  const bool fault_now = o.fault.kind != FaultInjection::Kind::kNone && (o.fault.at_call < 0 || o.fault.at_call == call);

  SolveReport& rep = w.report;
  rep = SolveReport{};
  rep.call_index = call;
  rep.n_branches = nb;

  // Consensus is meaningful with ≥ 2 branches and N_c ≥ 1 (one branch agrees with itself).
  const bool use_consensus = nb >= 2 && p.n_consensus > 0;
  const int nc = use_consensus ? p.n_consensus : 0;
  const StageVec mask = consensus_mask(p);
  double weight_sum = 0.0;
  for (int z = 0; z < nb; ++z) weight_sum += p.branches[z].consensus_weight;

  // ---- initial point: shifted warm start or cold roll-out ----
  const bool seeded = w.seed_n > 0;
  const bool warm = !seeded && o.warm_start && w.has_warm && w.warm_horizon == n && w.warm_branches == nb;
  rep.warm_started = warm;
  rep.seeded = seeded;
  const double shift = std::isfinite(o.warm_start_shift) ? std::clamp(o.warm_start_shift, 0.0, n - 1.0) : 0.0;
  for (int z = 0; z < nb; ++z) {
    BranchWork& b = w.branch[z];
    b.report = BranchReport{};
    b.lm = o.inner.lm_init;
    b.checked_violation = std::numeric_limits<double>::infinity();
    if (seeded) {
      // Roll-out of the seed inputs, clamped to the limits; all duals 0.
      b.duals.set_zero();
      State s = p.s0;
      for (int k = 0; k < n; ++k) {
        Input u = w.seed[std::min(k, w.seed_n - 1)];
        u(0) = std::clamp(u(0), p.limits.v_min, p.limits.v_max);
        u(1) = std::clamp(u(1), -p.limits.kappa_max * u(0), p.limits.kappa_max * u(0));
        s = unicycle_step(s, u, p.dt);
        b.x[k] << u, s;
      }
    } else if (warm) {
      shift_warm_start(p, shift, w.warm_circles[z], b);
      remap_circle_duals(p.branches[z], w.warm_ids[z].data(), w.warm_obstacles[z], w.warm_circles[z], n, b.duals);
      // Heading unwrapping: the measured θ may have jumped by a multiple of 2π (the car wraps its
      // heading to (−π, π]); shift the warm start's headings by the same multiple so that s(1)
      // stays next to s(0), otherwise H_kin sees a 2π turn in one step.
      const double turns = std::round((b.x[0](kItheta) - p.s0(2)) / (2.0 * kPi));
      if (turns != 0.0)
        for (int k = 0; k < n; ++k) b.x[k](kItheta) -= turns * 2.0 * kPi;
      for (int k = nc; k < n; ++k) b.duals.cons[k].setZero();
      b.duals.penalty_scale = 1.0;
    } else {
      // Cold start: constant input u_prev clamped to the limits, rolled out; all duals 0.
      b.duals.set_zero();
      Input u = p.u_prev;
      u(0) = std::clamp(u(0), p.limits.v_min, p.limits.v_max);
      u(1) = std::clamp(u(1), -p.limits.kappa_max * u(0), p.limits.kappa_max * u(0));
      State s = p.s0;
      for (int k = 0; k < n; ++k) {
        s = unicycle_step(s, u, p.dt);
        b.x[k] << u, s;
      }
    }
  }

  // Consensus target x̃ from the initial points, eq. (consensus update)
  auto weighted_mean = [&](std::array<StageVec, kMaxHorizon>& out) {
    for (int k = 0; k < nc; ++k) {
      StageVec m = StageVec::Zero();
      for (int z = 0; z < nb; ++z) m += (p.branches[z].consensus_weight / weight_sum) * w.branch[z].x[k];
      out[k] = m.cwiseProduct(mask);
    }
  };
  weighted_mean(w.target);

  // ---- ADMM iterations, Algorithm 1 lines 4–10 ----
  const int m_cons = nc * static_cast<int>(mask.sum());
  for (int it = 0; it < o.max_iterations; ++it) {
    // The episode's wall-clock limit, inside the solve: stop with the iterate of the last
    // iteration (unconverged). Reads no clock unless a deadline is set on this thread.
    if (it > 0 && deadline_passed()) {
      rep.deadline_stop = true;
      break;
    }
    ConsensusTerm cons;
    cons.target = w.target.data();
    cons.n_steps = nc;
    cons.rho = use_consensus ? o.schedule.rho_at(it) : 0.0;
    cons.mask = mask;

    // Parallel optimisation of all sub-problems (lines 5–7)
    auto one_branch = [&](int z) { branch_iteration(p, z, w.branch[z], cons, o.penalty_rule, o.inner); };
    if (o.parallel && nb > 1)
      tbb::parallel_for(0, nb, one_branch);
    else
      for (int z = 0; z < nb; ++z) one_branch(z);
    rep.iterations = it + 1;

    // Fault seam: NaN into branch 0
    if ((fault_now && o.fault.kind == FaultInjection::Kind::kNaN && it == 0) ||
        (o.fault.nan_hook && o.fault.nan_hook(call, it)))
      w.branch[0].x[0](kIv) = std::numeric_limits<double>::quiet_NaN();

    // Non-finite iterate: stop, report, drop the warm start
    bool finite = true;
    for (int z = 0; z < nb; ++z) {
      BranchWork& b = w.branch[z];
      b.report.finite = all_finite(b.x.data(), n) && std::isfinite(b.report.grad_norm);
      finite = finite && b.report.finite;
    }
    if (!finite) {
      rep.status = SolveStatus::kNonFinite;
      rep.finite = false;
      break;
    }

    // Consensus update and ADMM dual update (lines 8–9), eqs. (consensus update), (ADMMupdate)
    double primal = 0.0, primal_mean = 0.0, dual = 0.0, dual_inf = 0.0, max_target = 0.0, max_lambda = 0.0;
    if (use_consensus) {
      std::copy_n(w.target.begin(), nc, w.target_prev.begin());
      weighted_mean(w.target);
      for (int k = 0; k < nc; ++k) {
        const StageVec dz = w.target[k] - w.target_prev[k];
        dual += dz.squaredNorm();
        dual_inf = std::max(dual_inf, dz.cwiseAbs().maxCoeff());
        max_target = std::max(max_target, w.target[k].cwiseAbs().maxCoeff());
      }
      dual = std::sqrt(dual);
      for (int z = 0; z < nb; ++z) {
        BranchWork& b = w.branch[z];
        double r2 = 0.0;
        for (int k = 0; k < nc; ++k) {
          const StageVec r = mask.cwiseProduct(b.x[k] - w.target[k]);
          b.duals.cons[k] += 2.0 * cons.rho * r;  // eq. (ADMMupdate)
          r2 += r.squaredNorm();
          max_lambda = std::max(max_lambda, b.duals.cons[k].cwiseAbs().maxCoeff());
        }
        b.report.consensus_residual = std::sqrt(r2);
        primal = std::max(primal, b.report.consensus_residual);
        primal_mean += (1.0 / nb) * b.report.consensus_residual;
      }
    }
    rep.primal_residual = primal;
    rep.dual_residual = dual;

    // Per-branch gradient and feasibility
    bool grads_ok = true, feasible = true;
    rep.max_grad_norm = 0.0;
    rep.max_violation = 0.0;
    for (int z = 0; z < nb; ++z) {
      BranchWork& b = w.branch[z];
      // b.report.violation: feasibility of b.x, from the multiplier update of branch_iteration
      // (b.x is unchanged since: the fault seam's NaN ends the iteration above).
      b.report.max_violation = b.report.violation.max();
      rep.max_grad_norm = std::max(rep.max_grad_norm, b.report.grad_norm);
      rep.max_violation = std::max(rep.max_violation, b.report.max_violation);
      grads_ok = grads_ok && b.report.grad_norm <= o.eps_dual;     // eq. (ALMdualtol)
      feasible = feasible && b.report.max_violation <= o.feasibility_tol;
    }
    // Penalty escalation for branches whose violation stagnates (see SolverOptions).
    if (o.penalty_check_every > 0 && (it + 1) % o.penalty_check_every == 0)
      for (int z = 0; z < nb; ++z) {
        BranchWork& b = w.branch[z];
        const double v = b.report.max_violation;
        if (v > o.feasibility_tol && v > o.penalty_stagnation * b.checked_violation)
          b.duals.penalty_scale = std::min(o.penalty_scale_max, b.duals.penalty_scale * o.penalty_growth);
        b.checked_violation = v;
        b.report.penalty_scale = b.duals.penalty_scale;
      }

    // Stopping rule (line 10)
    if (fault_now && o.fault.kind == FaultInjection::Kind::kNoConvergence) continue;
    if (o.schedule.stop == ConsensusSchedule::StopRule::kPaper) {
      // eqs. (ALMdualtol)–(ADMMdualtol) and feasibility
      if (grads_ok && primal <= o.xi_pri && dual <= o.xi_dual && feasible) {
        rep.status = SolveStatus::kConverged;
        break;
      }
    } else {
      const ConsensusSchedule& s = o.schedule;
      const double mu = 2.0 * cons.rho;
      const double root_m = std::sqrt(static_cast<double>(std::max(m_cons, 1)));
      const bool pri_ok = primal_mean < s.ct_abs_pri * root_m + s.ct_rel * max_target;
      const bool dual_ok = mu * dual < s.ct_abs_dual * root_m + s.ct_rel * max_lambda;
      const bool stall = dual_inf < s.ct_stall;
      if (it >= 1 || !use_consensus) {
        if ((pri_ok && dual_ok) || stall || !use_consensus) {
          if (feasible) {
            rep.status = SolveStatus::kConverged;
            break;
          }
          if (stall && it >= 1) {
            rep.status = SolveStatus::kStopped;
            break;
          }
        }
      }
    }
  }

  rep.converged = rep.status == SolveStatus::kConverged;
  for (int z = 0; z < nb; ++z) rep.branches[z] = w.branch[z].report;

  // Warm start bookkeeping: keep only finite solutions; a seed is used once.
  w.seed_n = 0;
  w.has_warm = rep.finite;
  w.warm_horizon = n;
  w.warm_branches = nb;
  for (int z = 0; z < nb; ++z) {
    const BranchSpec& br = p.branches[z];
    w.warm_circles[z] = br.n_circles();
    w.warm_obstacles[z] = br.n_obstacles;
    for (int j = 0; j < br.n_circles(); ++j) w.warm_ids[z][j] = br.circles[j].id;
  }
  rep.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return rep;
}

}  // namespace occnav::solver
