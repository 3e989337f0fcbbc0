// Consensus ADMM over branches, each branch an augmented-Lagrangian problem minimised by a
// structured Newton method (paper Section IV-C, Algorithm 1). This is the solver core shared by the
// CMPC family (cmpc, cmpc0, mpc-best, mpc-worst) and the control-tree baseline; their differences
// are the ConsensusSchedule and InnerOptions below, not separate code.
//
// One ADMM iteration ι (Algorithm 1, lines 5–9):
//   1. in parallel over branches z (TBB; each branch's arithmetic is independent of the thread
//      count, so results are bit-identical with 1 or N threads):
//        x_z ← argmin L_z(x; x̃, λ_z, ρ_cons)  by damped Gauss-Newton          eq. (unconstrainted)
//        λ_kin, λ_obs, λ_risk, λ_input ← ALM updates                           eqs. (constrained1–3)
//   2. x̃ ← Σ_z w_z·x_z / Σ_z w_z  on the consensus stages                     eq. (consensus update)
//   3. λ_cons,z ← λ_cons,z + 2ρ_cons·(x_z − x̃)                                eq. (ADMMupdate)
//   4. stop when the stopping rule holds (SolveReport says which quantities were measured).
//
// Branch minimisation: Newton steps on L_z with the Gauss-Newton Hessian (lagrangian.hpp),
// Levenberg–Marquardt damping, a block-tridiagonal Cholesky in stage order (O(N), 5×5 blocks,
// block_tridiagonal.hpp) and an Armijo backtracking line search on L_z, so each accepted step
// decreases L_z.
//
// Memory: the constructor allocates the whole workspace for the capacities of problem.hpp; solve()
// does not touch the heap (tests/unit/solver checks this by counting operator new).
//
// Usage (a 3-branch CMPC solve):
//
//   solver::ConsensusSolver solver;                        // paper defaults
//   solver::ProblemSpec p;                                 // N = 24, Δt = 0.25 s, N_c = 8
//   p.s0 = {x, y, theta};  p.u_prev = {v, omega};
//   p.n_branches = 3;
//   for (int z = 0; z < 3; ++z) {
//     p.branches[z].guidance = {gx, gy};
//     InputCheck c = p.branches[z].add_obstacle({c0, vel, r_obs + r_robot});
//     if (c.ok()) c = p.branches[z].add_risk(centre, r_risk);  // per branch configuration
//   }
//   const solver::SolveReport& rep = solver.solve(p);      // warm-starts from the previous call
//   if (rep.status == solver::SolveStatus::kBadInput) log(rep.input.describe());
//   if (rep.usable()) apply(solver.input(/*branch*/ 0, /*k*/ 0));
//
// A DeadlineScope on the calling thread (core/deadline.hpp) ends solve() between two ADMM
// iterations once its deadline passes (SolveReport::deadline_stop); without one nothing changes.
//
// Between control steps call solve() again with the new measured state: the previous solution,
// shifted by SolverOptions::warm_start_shift stages, is the starting point (primal and duals;
// circle multipliers follow their circle by MovingCircle::id).
#pragma once

#include "occnav/solver/block_tridiagonal.hpp"
#include "occnav/solver/lagrangian.hpp"
#include "occnav/solver/problem.hpp"

#include <functional>
#include <limits>
#include <memory>

namespace occnav::solver {

// The outer (consensus) schedule. ρ_cons of iteration ι is
//   ι = 0: rho_first;   ι ≥ 1: min(rho_max, rho_init·rho_growth^(ι−1)).
// The control tree's μ of "λᵀ(x − z) + (μ/2)‖x − z‖², λ += μ(x − z)" is μ = 2ρ_cons here.
struct ConsensusSchedule {
  enum class StopRule {
    // eqs. (ALMdualtol)–(ADMMdualtol) plus feasibility: every branch ‖∇L_z‖ ≤ eps_dual, every
    // branch ‖x_z − x̃‖ ≤ xi_pri, ‖x̃^{ι+1} − x̃^ι‖ ≤ xi_dual (our reading of "‖∇s̃‖"), and every
    // branch's max violation ≤ feasibility_tol.
    kPaper,
    // ControlTrees/icra2021: mean_z‖x_z − x̃‖ < ct_abs_pri·√m + ct_rel·max|x̃| and
    // μ‖x̃ − x̃_prev‖ < ct_abs_dual·√m + ct_rel·max|λ_cons| (m = consensus scalars), or the stall
    // exit ‖Δx̃‖∞ < ct_stall; both from iteration 1 on. "converged" still needs feasibility.
    kControlTree,
  };
  double rho_first = 1.0;   // ρ_cons in iteration 0
  double rho_init = 1.0;    // ρ_cons in iteration 1
  double rho_growth = 1.0;  // factor per iteration after iteration 1
  double rho_max = 1e6;     // cap on ρ_cons
  StopRule stop = StopRule::kPaper;
  double ct_abs_pri = 1e-2, ct_abs_dual = 1e-3, ct_rel = 1e-3, ct_stall = 1e-2;

  double rho_at(int iteration) const;

  // Paper: fixed ρ_cons = 1 (Jacobi-proximal ADMM).
  static ConsensusSchedule paper(double rho_cons = 1.0);
  // Control tree: μ = 0 in iteration 0, then μ_init·μ_inc^(ι−1).
  static ConsensusSchedule control_tree(double mu_init = 2.0, double mu_inc = 2.0);
};

// How each branch minimises L_z inside one ADMM iteration.
//   repeat max_al_rounds times:
//     up to max_newton_steps Newton steps, stopping early when ‖∇L_z‖ ≤ grad_tol or ‖Δx‖∞ ≤ step_tol;
//     ALM multiplier update;
//     stop the rounds early when the branch's max violation ≤ al_tol.
// Paper: 1 round per ADMM iteration (Algorithm 1 updates the multipliers once per iteration).
struct InnerOptions {
  int max_newton_steps = 2;
  double grad_tol = 0.15;  // ‖∇L_z‖₂ at which Newton stops (paper: ε_dual)
  double step_tol = 0.0;   // ‖Δx‖∞ at which Newton stops (control tree: 1e-2)
  double max_step = std::numeric_limits<double>::infinity();  // cap on ‖Δx‖∞ (control tree: 0.2)
  int max_al_rounds = 1;
  double al_tol = 0.0;     // violation (m, rad, m/s) ending the rounds early; 0: run all rounds
  double lm_init = 1e-4;   // initial Levenberg–Marquardt damping added to the diagonal
  double lm_min = 1e-8, lm_max = 1e8;
  double armijo_c = 1e-4;  // sufficient-decrease constant of the line search
  int max_backtracks = 12; // halvings of the step before giving up and raising the damping
};

// Test seam: make a chosen solve() call fail on purpose (the planner's fallback must handle it).
struct FaultInjection {
  enum class Kind {
    kNone,
    kNaN,             // poison branch 0's iterate with NaN in the first ADMM iteration
    kNoConvergence,   // ignore the stopping rule: run to max_iterations, report not converged
  };
  Kind kind = Kind::kNone;
  int at_call = -1;  // 0-based index of the solve() call to break; -1 = every call
  // Optional hook called after every ADMM iteration (call index, iteration); returning true
  // forces a NaN into branch 0 at that point. Called on the solving thread; must not allocate if
  // the no-allocation guarantee matters to the caller.
  std::function<bool(int call, int iteration)> nan_hook;
};

struct SolverOptions {
  int max_iterations = 300;      // ADMM iterations ι_max
  double eps_dual = 0.15;        // ε_dual of eq. (ALMdualtol)
  double xi_pri = 0.1;           // ξ_pri of eq. (ADMMpritol), m / rad
  double xi_dual = 0.1;          // ξ_dual of eq. (ADMMdualtol), m / rad
  double feasibility_tol = 0.02; // max |H_kin|, circle penetration (m) and input-limit violation
  ConsensusSchedule schedule = ConsensusSchedule::paper();
  InnerOptions inner;
  // kActiveOrDual by default: with the squared-distance circles of eqs. (Gobs)/(Grisk), λ·g is a
  // concave quadratic in p, so under the printed I₊(g) rule L_z is unbounded below once λ > 0 and
  // the point leaves the circle; measured: the iterate diverges (‖∇L_z‖ ~ 1e11 after 300 iterations
  // on a one-circle detour). Keeping the penalty on while λ > 0 bounds L_z (λg + ρg² ≥ −λ²/4ρ).
  PenaltyRule penalty_rule = PenaltyRule::kActiveOrDual;
  // ALM penalty escalation (ours; the paper keeps every ρ fixed). Every `penalty_check_every` ADMM
  // iterations, a branch whose max violation is above feasibility_tol and has not fallen below
  // penalty_stagnation × its value at the previous check gets all its constraint penalties
  // multiplied by penalty_growth, up to penalty_scale_max; the scale restarts at 1 every solve.
  // Measured on 200 recorded CMPC problems (bench_ipopt_compare): fixed penalties leave a few
  // cold solves at a violation of 0.03–0.09 after 300 iterations where Ipopt finds a feasible
  // optimum. 0 turns it off (the control-tree baseline keeps its original fixed penalties).
  int penalty_check_every = 50;
  double penalty_stagnation = 0.5;
  double penalty_growth = 4.0;
  double penalty_scale_max = 256.0;
  bool warm_start = true;        // start from the previous solution (primal and duals)
  // Stages the previous solution is shifted by (the time since the last solve over Δt; may be
  // fractional: a control period of 0.1 s at Δt = 0.25 s is 0.4, the warm start is then
  // interpolated linearly between consecutive stages, primal and multipliers).
  double warm_start_shift = 1.0;
  bool parallel = true;          // branches in a tbb::parallel_for (caller's arena)
  FaultInjection fault;

  // The control-tree baseline's settings (notes/control-tree.md): growing μ, belief-weighted
  // consensus (set BranchSpec::consensus_weight), its stopping rule, inner AL by damped GN to 1e-2
  // with max step 0.2.
  static SolverOptions control_tree();
};

enum class SolveStatus {
  kConverged,      // stopping rule met and every branch feasible
  kStopped,        // control-tree stall exit without feasibility
  kMaxIterations,  // iteration budget spent (the iterate is returned anyway)
  kNonFinite,      // NaN/Inf appeared; the iterate is unusable and the warm start is dropped
  kBadInput,       // the problem failed ProblemSpec::validate (SolveReport::input says where);
                   // nothing was solved and the solver's state is unchanged
};
const char* to_string(SolveStatus s);

struct BranchReport {
  double grad_norm = 0.0;          // ‖∇L_z‖₂ after the last Newton phase (eq. ALMdualtol)
  double consensus_residual = 0.0; // ‖x_z − x̃‖₂ over the consensus stages (eq. ADMMpritol)
  Feasibility violation;           // kinematic, circle and input violation at the final iterate
  double max_violation = 0.0;      // violation.max()
  bool finite = true;
  int newton_steps = 0;            // accepted Newton steps in this solve
  double penalty_scale = 1.0;      // final factor on the constraint penalties (escalation)
};

struct SolveReport {
  SolveStatus status = SolveStatus::kMaxIterations;
  bool converged = false;       // status == kConverged
  bool finite = true;           // every branch finite
  int iterations = 0;           // ADMM iterations run
  double primal_residual = 0.0; // max_z ‖x_z − x̃‖ (eq. ADMMpritol), 0 without consensus
  double dual_residual = 0.0;   // ‖x̃^{ι+1} − x̃^ι‖ (eq. ADMMdualtol), 0 without consensus
  double max_grad_norm = 0.0;   // max_z ‖∇L_z‖
  double max_violation = 0.0;   // max over branches
  double solve_time_s = 0.0;    // wall time of solve(), s
  bool warm_started = false;
  bool seeded = false;          // started from seed_rollout()
  // The thread's wall-clock deadline (core/deadline.hpp: an episode's --wall-clock-limit) passed
  // between two ADMM iterations and the solve stopped there (status kMaxIterations).
  bool deadline_stop = false;
  int call_index = 0;           // 0-based index of this solve() call
  int n_branches = 0;
  std::array<BranchReport, kMaxBranches> branches{};
  InputCheck input;             // the validation of the problem (not ok() with kBadInput)

  // Solved, finite, and either converged or at least feasible to SolverOptions::feasibility_tol.
  bool usable(double feasibility_tol) const {
    return status != SolveStatus::kBadInput && finite && (converged || max_violation <= feasibility_tol);
  }
  bool usable() const { return finite && converged; }
};

class ConsensusSolver {
 public:
  explicit ConsensusSolver(SolverOptions options = {});
  ~ConsensusSolver();
  ConsensusSolver(const ConsensusSolver&) = delete;
  ConsensusSolver& operator=(const ConsensusSolver&) = delete;
  ConsensusSolver(ConsensusSolver&&) noexcept;
  ConsensusSolver& operator=(ConsensusSolver&&) noexcept;

  // Solves `p`. It is validated first: bad data give status kBadInput with SolveReport::input
  // naming the field, and leave the warm start, the last problem and the call count as they were
  // (never an exception). The returned reference stays valid until the next call. Warm-starts when the previous solve had the same horizon and
  // branch count and was finite; circle multipliers follow MovingCircle::id (circles without an id
  // keep theirs only where a branch's circle count is unchanged).
  const SolveReport& solve(const ProblemSpec& p);

  // Forgets the warm start (next solve starts cold: inputs u_prev clamped to limits, rolled out).
  void reset();

  // The next solve (only) starts from the roll-out of inputs u[0 … n−1] (the last one repeated to
  // the horizon; speeds clamped to the limits, |ω| to κ_max·v) from that problem's measured state,
  // with all multipliers 0, in every branch: the recovery start after a failed solve (the braking
  // plan being executed) instead of a warm start from a failed iterate. n ≤ 0 clears the seed.
  void seed_rollout(const Input* u, int n);

  SolverOptions& options() { return options_; }
  const SolverOptions& options() const { return options_; }
  const SolveReport& report() const;

  // ---- the last solution ----
  const ProblemSpec& problem() const;          // copy of the last problem solved
  State state(int branch, int k) const;        // s(k), k = 0 … N (s(0) = measured state)
  Input input(int branch, int k) const;        // u(k), k = 0 … N−1
  const StageVec* stages(int branch) const;    // x_0 … x_{N−1}
  const BranchDuals& duals(int branch) const;

 private:
  struct Workspace;
  SolverOptions options_;
  std::unique_ptr<Workspace> ws_;
};

}  // namespace occnav::solver
