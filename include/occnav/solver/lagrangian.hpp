// The augmented Lagrangian L_z of one branch, eq. (ALM), its gradient and its Gauss-Newton
// Hessian in stage ordering. The consensus solver (consensus_admm.hpp) builds on these; they are
// public so tests (and curious callers) can evaluate L_z at any point.
//
//   L_z = J                                                          eq. (cost)
//       + Σ λ_kin·H_kin + ρ_kin‖H_kin‖²                              eq. (Hkin), equality
//       + Σ λ_obs·g_obs + ρ_obs‖I₊(g_obs)·g_obs‖²                    eq. (Gobs)
//       + Σ λ_risk·g_risk + ρ_risk‖I₊(g_risk)·g_risk‖²               eq. (Grisk)
//       + Σ λ_in·g_in + ρ_input‖I₊(g_in)·g_in‖²                      input limits (problem.hpp)
//       + Σ_{k<N_c} λ_cons·(x_k − x̃_k) + ρ_cons‖x_k − x̃_k‖²          eq. (consensus_), proximal
//
// (consensus terms on the state components of x_k, and also the input ones when
// ProblemSpec::consensus_on_inputs.) With PenaltyRule::kActiveOrDual the squared penalty of an
// inequality is also on while its multiplier is positive (Toussaint 2014).
//
// Gauss-Newton Hessian: every squared penalty ρ‖r‖² contributes 2ρ·JᵀJ; the curvature of the
// multiplier terms (λᵀ∇²g, e.g. the negative −2λI of a circle) and of the unicycle's cos/sin is
// dropped, so the matrix is positive semidefinite (positive definite with the cost and damping).
#pragma once

#include "occnav/solver/problem.hpp"

namespace occnav::solver {

// Multipliers of one branch (all start at 0, eq. (ALM) set-up of the paper).
struct BranchDuals {
  std::array<State, kMaxHorizon> kin{};  // λ_kin of H_kin at stage k (3 per stage)
  // λ_obs / λ_risk of circle j at state s(k+1): index [k][j], same order as BranchSpec::circles.
  std::array<std::array<double, kMaxCirclesPerStep>, kMaxHorizon> circle{};
  std::array<Eigen::Matrix<double, kNumInputLimits, 1>, kMaxHorizon> input{};  // λ of input rows
  std::array<StageVec, kMaxHorizon> cons{};  // λ_cons of stage k < N_c (masked components)
  // Factor on every constraint penalty ρ_kin, ρ_obs, ρ_risk, ρ_input of this branch: 1 unless the
  // solver escalated it because the branch's violation stagnated (SolverOptions::penalty_*).
  double penalty_scale = 1.0;

  void set_zero();  // multipliers to 0 and penalty_scale to 1
};

// When the squared penalty of an inequality is active.
enum class PenaltyRule {
  kPositive,      // I₊(g): only while g > 0, eq. (ALM) as printed
  kActiveOrDual,  // while g > 0 or λ > 0 (Toussaint 2014); smoother near the boundary
};

// Consensus target and proximal weight seen by one branch during one ADMM iteration.
struct ConsensusTerm {
  const StageVec* target = nullptr;  // x̃_k for k < n_steps (only the masked components matter)
  int n_steps = 0;                   // stages under consensus (0: no consensus term)
  double rho = 0.0;                  // ρ_cons of this iteration (0: term off, multiplier kept)
  StageVec mask = StageVec::Zero();  // 1 for components under consensus, 0 otherwise
};

// Makes the consensus mask of a problem: the state components, plus the inputs if asked.
StageVec consensus_mask(const ProblemSpec& p);

// L_z at primal point x[0..N) with multipliers `duals` (no derivatives).
double lagrangian(const ProblemSpec& p, int branch, const StageVec* x, const BranchDuals& duals,
                  const ConsensusTerm& cons, PenaltyRule rule);

// L_z, its gradient grad[0..N) and Gauss-Newton Hessian blocks d[0..N) (diagonal) and
// e[1..N) (stage k row, stage k−1 column). Returns L_z.
double linearize(const ProblemSpec& p, int branch, const StageVec* x, const BranchDuals& duals,
                 const ConsensusTerm& cons, PenaltyRule rule, StageVec* grad, StageMat* d, StageMat* e);

// L_z and its gradient only (the same values linearize() gives, without the Hessian blocks; for
// a final gradient-norm test).
double gradient(const ProblemSpec& p, int branch, const StageVec* x, const BranchDuals& duals,
                const ConsensusTerm& cons, PenaltyRule rule, StageVec* grad);

// Residual summary of a primal point (units as stated; all ≥ 0).
struct Feasibility {
  double kin = 0.0;      // max |H_kin| component, m or rad
  double circle = 0.0;   // max penetration r − ‖p − c‖ of any obstacle or risk circle, m
  double input = 0.0;    // max input-limit violation, m/s or rad/s
  double max() const { return kin > circle ? (kin > input ? kin : input) : (circle > input ? circle : input); }
};
Feasibility feasibility(const ProblemSpec& p, int branch, const StageVec* x);

// ALM multiplier updates after a minimisation, eqs. (constrained1)–(constrained3):
//   λ_kin ← λ_kin + 2ρ_kin·H_kin;  λ_ineq ← max(0, λ_ineq + 2ρ·g)  (docs/DESIGN.md §3: with the max).
// Returns feasibility(p, branch, x) (the same values, computed in the same pass, so the solver
// needs no second sweep over the constraints).
Feasibility update_constraint_duals(const ProblemSpec& p, int branch, const StageVec* x, BranchDuals& duals);

// States s(0..N) of a primal point: s(0) = p.s0, s(k+1) = state part of x_k.
inline State state_of(const StageVec& x) { return x.tail<kNs>(); }
inline Input input_of(const StageVec& x) { return x.head<kNu>(); }

}  // namespace occnav::solver
