// An external oracle for the CMPC solver: the problem of one control step, all branches at once,
// stated as ONE nonlinear program and solved by Ipopt (interior point, exact derivatives). It is
// built only when Ipopt is found (CMake: OCCNAV_HAVE_IPOPT); the planners never use it. Its job is
// to tell whether occnav's consensus ADMM (consensus_solver.hpp) reaches the optimum it should, and
// how much faster it gets there (tests/bench/ipopt_compare.cpp).
//
// The NLP (the same data and formulas as problem.hpp / lagrangian.hpp):
//
//   variables   x_{z,k} = (v_k, ω_k, px_{k+1}, py_{k+1}, θ_{k+1}) for every branch z and stage
//               k = 0 … N−1, stacked branch by branch: index (z·N + k)·5 + component.
//   objective   J = Σ_z ŵ_z·J_z,  ŵ_z = consensus_weight_z / Σ consensus weights, J_z of eq. (cost)
//               as documented in CostWeights. The weighting is the one ADMM's fixed point
//               optimises: with λ_cons starting at 0, Σ_z ŵ_z·λ_cons,z stays 0, so at consensus
//               Σ_z ŵ_z·∇J_z + (constraint terms) = 0. For CMPC (equal weights) J is the mean
//               branch cost.
//   bounds      v_min ≤ v_k ≤ v_max (input-limit rows 0–1 of InputLimits)
//   rows, per branch z and stage k, in this order:
//     3 × kinematics   s(k+1) − f(s(k), u(k), Δt) = 0                              eq. (Hkin)
//     n_circles × circle  r² − ‖p(k+1) − c(k+1)‖² ≤ 0 (obstacles, then risk)       eqs. (Gobs), (Grisk)
//     2 × curvature    ω − κ_max·v ≤ 0,  −ω − κ_max·v ≤ 0                          rows 2–3
//     1 × accel        −a_max·Δt ≤ v_k − v_{k−1} ≤ a_max·Δt  (only when a_max > 0)  rows 4–5
//   then consensus rows (only with ≥ 2 branches and N_c ≥ 1), for z = 1 … n_branches−1,
//   k < N_c and each component under consensus (consensus_mask): x_{z,k} − x_{0,k} = 0.   eq. (consensus_)
//
// Derivatives are exact: the Hessian of the Lagrangian carries the unicycle's cos/sin curvature
// (∂²/∂v∂θ and ∂²/∂θ² of the x/y kinematic rows) and the −2I of each circle row, which occnav's
// Gauss-Newton Hessian drops (lagrangian.hpp). Sparse triplets, lower triangle.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "occnav/solver/lagrangian.hpp"
#include "occnav/solver/problem.hpp"

namespace occnav::oracle {

// The stacked NLP of one ProblemSpec, independent of Ipopt (the TNLP adapter in the .cpp calls
// these; the unit tests check them against finite differences). Set-up allocates; evaluation
// does not.
class CmpcNlp {
 public:
  enum class RowKind { kKinematics, kCircle, kCurvature, kAccel, kConsensus };
  struct Row {
    RowKind kind;
    int branch;     // z (for consensus rows: the branch tied to branch 0)
    int stage;      // k
    int component;  // kinematics: 0 px, 1 py, 2 θ; circle: circle index; curvature: 0 (+ω), 1 (−ω);
                    // consensus: StageVec component
  };

  // Validates `p`: std::invalid_argument with InputCheck::describe() on bad data (a test's
  // set-up error; the solver itself reports the same check as SolveStatus::kBadInput).
  explicit CmpcNlp(const solver::ProblemSpec& p);

  const solver::ProblemSpec& problem() const { return p_; }
  int n_variables() const { return n_; }
  int n_constraints() const { return static_cast<int>(rows_.size()); }
  int nnz_jacobian() const { return static_cast<int>(jac_rows_.size()); }
  int nnz_hessian() const { return static_cast<int>(hess_rows_.size()); }
  const Row& row(int i) const { return rows_[i]; }
  bool has_consensus() const { return use_consensus_; }
  double branch_weight(int z) const { return weight_[z]; }  // ŵ_z, sums to 1
  int index(int branch, int stage, int component) const { return (branch * p_.horizon + stage) * solver::kNx + component; }

  // Variable bounds and row bounds (±kInfinity where unbounded).
  static constexpr double kInfinity = 1e19;  // Ipopt's default "infinite" bound
  void bounds(double* x_lower, double* x_upper, double* g_lower, double* g_upper) const;

  double objective(const double* x) const;
  double branch_cost(int branch, const double* x) const;  // J_z, unweighted
  double keep_in_cost(int branch, const double* x) const;  // C_keep of branch (problem.hpp), in J_z
  void objective_gradient(const double* x, double* grad) const;
  void constraints(const double* x, double* g) const;
  // Jacobian of the rows, triplets (row, column) fixed at set-up; values in the same order.
  const std::vector<int>& jacobian_rows() const { return jac_rows_; }
  const std::vector<int>& jacobian_cols() const { return jac_cols_; }
  void jacobian_values(const double* x, double* values) const;
  // Lower triangle of obj_factor·∇²J + Σ_i λ_i·∇²g_i, triplets fixed at set-up (row ≥ column).
  const std::vector<int>& hessian_rows() const { return hess_rows_; }
  const std::vector<int>& hessian_cols() const { return hess_cols_; }
  void hessian_values(const double* x, double obj_factor, const double* lambda, double* values) const;

  // ---- initial guesses and conversions ----
  // occnav's cold start (consensus_solver.cpp): u_prev clamped to the limits, held and rolled out
  // through the unicycle, the same for every branch.
  std::vector<double> cold_start() const;
  // Stacks per-branch stage vectors (stages[z][k], k < N) into an NLP vector.
  std::vector<double> pack(const std::vector<const solver::StageVec*>& stages) const;
  solver::StageVec stage(const double* x, int branch, int k) const;

 private:
  template <class Emit>
  void walk_jacobian(const double* x, Emit&& emit) const;
  int hess_slot(int branch, int stage, int entry) const;
  double keep_in_excess(int branch, int stage, const double* x) const;  // max(0, aᵀp + b) of a keep-in row

  solver::ProblemSpec p_;
  int n_ = 0;
  bool use_consensus_ = false;
  std::vector<double> weight_;
  std::vector<Row> rows_;
  std::vector<int> jac_rows_, jac_cols_;
  std::vector<int> hess_rows_, hess_cols_;
};

// How good a stacked point is, in occnav's own measures (so both solvers are judged alike).
struct SolutionQuality {
  double objective = 0.0;            // J = Σ_z ŵ_z·J_z (see CmpcNlp)
  std::vector<double> branch_cost;   // J_z
  solver::Feasibility worst;         // per-kind max over branches (solver::feasibility)
  double max_violation = 0.0;        // worst.max(): m, rad, m/s
  double consensus_residual = 0.0;   // max_z ‖mask·(x_z − x̃)‖₂ over the consensus stages, x̃ the
                                     // ŵ-weighted mean (ConsensusSolver's primal residual), m/rad
};
SolutionQuality assess(const CmpcNlp& nlp, const double* x);

// Largest |difference| of the positions (px, py) of two stacked points over all branches and
// states s(1 … N), m.
double max_position_difference(const CmpcNlp& nlp, const double* a, const double* b);

struct OracleOptions {
  double tol = 1e-6;                   // Ipopt "tol" (scaled NLP error)
  double constr_viol_tol = 1e-6;       // Ipopt "constr_viol_tol" (absolute, NLP units: m, rad, m²)
  int max_iter = 1000;                 // Ipopt "max_iter"
  double max_cpu_time = 10.0;          // Ipopt "max_cpu_time", s
  std::string mu_strategy = "monotone";  // Ipopt default; "adaptive" is often faster on MPC
  std::string linear_solver = "mumps";   // Debian's Ipopt ships MUMPS only
  int print_level = 0;                 // 0: silent; 5: Ipopt's usual log
  bool exact_hessian = true;           // false: L-BFGS ("hessian_approximation limited-memory")
};

struct OracleResult {
  bool converged = false;       // Ipopt reported Solve_Succeeded or Solved_To_Acceptable_Level
  int status = 0;               // Ipopt::ApplicationReturnStatus
  std::string status_text;
  int iterations = 0;
  double objective = 0.0;       // J at the returned point
  double solve_time_s = 0.0;    // wall time of OptimizeTNLP (options set once, outside)
  std::vector<double> x;        // the returned point (stacked, see CmpcNlp)
};

// Reusable Ipopt application (created once; each solve builds the TNLP and runs it).
class IpoptOracle {
 public:
  explicit IpoptOracle(OracleOptions options = {});
  ~IpoptOracle();
  IpoptOracle(const IpoptOracle&) = delete;
  IpoptOracle& operator=(const IpoptOracle&) = delete;

  // Solves from `x0` (stacked; e.g. CmpcNlp::cold_start()). Ipopt pushes x0 strictly inside the
  // bounds (bound_push) before iterating. All multipliers start from Ipopt's defaults.
  OracleResult solve(const CmpcNlp& nlp, const std::vector<double>& x0);
  // Cold start, the same point occnav's ConsensusSolver starts from after reset().
  OracleResult solve(const CmpcNlp& nlp) { return solve(nlp, nlp.cold_start()); }

  const OracleOptions& options() const { return options_; }

 private:
  struct Impl;
  OracleOptions options_;
  std::unique_ptr<Impl> impl_;
};

// Ipopt's version string (e.g. "3.11.9"), for reports.
std::string ipopt_version();

}  // namespace occnav::oracle
