// occnav's consensus ADMM against Ipopt on the same small problems from the same cold start:
// where both converge to the same local solution, occnav's trajectories and objective are within
// the ADMM tolerances of Ipopt's, and occnav's constraint violation is within its feasibility
// tolerance. Problems: a straight run, one obstacle detour, two branches with consensus.
#include "support/ipopt_oracle.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "occnav/solver/consensus_solver.hpp"

namespace occnav::oracle {
namespace {

struct Both {
  OracleResult ipopt;
  SolutionQuality ipopt_q, occnav_q;
  solver::SolveReport report;
  double max_position_diff = 0.0;
  double relative_gap = 0.0;
};

Both solve_both(const solver::ProblemSpec& p, solver::SolverOptions o = {}) {
  const CmpcNlp nlp(p);
  Both b;
  IpoptOracle ipopt;
  b.ipopt = ipopt.solve(nlp);
  b.ipopt_q = assess(nlp, b.ipopt.x.data());

  o.parallel = false;
  solver::ConsensusSolver occ(o);
  b.report = occ.solve(p);
  std::vector<const solver::StageVec*> st;
  for (int z = 0; z < p.n_branches; ++z) st.push_back(occ.stages(z));
  const std::vector<double> x = nlp.pack(st);
  b.occnav_q = assess(nlp, x.data());
  b.max_position_diff = max_position_difference(nlp, x.data(), b.ipopt.x.data());
  // Relative to |J_ipopt|, floored at 1 (cost units) so near-zero optima do not divide by ~0 (as
  // tests/bench/ipopt_compare.cpp).
  b.relative_gap = (b.occnav_q.objective - b.ipopt_q.objective) / std::max(std::abs(b.ipopt_q.objective), 1.0);
  return b;
}

solver::ProblemSpec base_problem() {
  solver::ProblemSpec p;  // paper settings: N = 24, Δt = 0.25 s, weights, v_ref = 1.8
  p.s0 = {0.0, 0.0, 0.0};
  p.u_prev = {1.8, 0.0};
  p.limits.a_max = 2.0;
  p.n_branches = 1;
  p.n_consensus = 0;
  p.branches[0].guidance = {p.horizon * p.dt * 1.8, 0.0};
  return p;
}

// Tolerances from occnav's defaults (SolverOptions): feasibility 0.02, ξ_pri 0.1 m. Positions of the
// two solutions are compared at 0.15 m: ξ_pri bounds how far a branch may sit from the consensus,
// and occnav's kinematic slack (≤ 0.02 per step) lets its states drift further from the exactly
// feasible optimum (measured: 0.07–0.11 m); 0.15 m is half the bench's 0.3 m "same solution".
// Objective: occnav must not stop above Ipopt's optimum by more than 2 % (the target). It
// may end below it: its point satisfies the kinematics only to feasibility_tol (2 cm / 0.02 rad
// per step), and that slack buys cost (measured: up to −35 % on a 0.5-cost problem). The measured
// values are printed.
const solver::SolverOptions kDefaults;
constexpr double kPositionTol = 0.15;  // m

void expect_agreement(const Both& b, const char* what) {
  std::printf("[%s] ipopt %s J=%.5f (%d it, %.1f ms) | occnav %s J=%.5f (%d it, %.2f ms) | gap %+.3f%% "
              "max|dp| %.4f m | viol %.2e / %.2e (occnav kin %.3f circle %.3f input %.3f) | cons %.3f / %.3f\n",
              what, b.ipopt.status_text.c_str(), b.ipopt_q.objective, b.ipopt.iterations, 1e3 * b.ipopt.solve_time_s,
              solver::to_string(b.report.status), b.occnav_q.objective, b.report.iterations,
              1e3 * b.report.solve_time_s, 100 * b.relative_gap, b.max_position_diff, b.occnav_q.max_violation,
              b.ipopt_q.max_violation, b.occnav_q.worst.kin, b.occnav_q.worst.circle, b.occnav_q.worst.input, b.occnav_q.consensus_residual, b.ipopt_q.consensus_residual);
  ASSERT_TRUE(b.ipopt.converged) << what;
  ASSERT_TRUE(b.report.converged) << what;
  EXPECT_LT(b.max_position_diff, kPositionTol) << what;
  EXPECT_LT(b.relative_gap, 0.02) << what;
  EXPECT_LE(b.occnav_q.max_violation, kDefaults.feasibility_tol) << what;
  EXPECT_LE(b.occnav_q.consensus_residual, kDefaults.xi_pri) << what;
  EXPECT_LE(b.ipopt_q.max_violation, 1e-5) << what;
  EXPECT_LE(b.ipopt_q.consensus_residual, 1e-5) << what;
}

TEST(OracleAgreement, StraightRun) {
  const Both b = solve_both(base_problem());
  expect_agreement(b, "straight");
  // The optimum drives straight at v_ref: J ≈ 0 for both.
  EXPECT_LT(b.ipopt_q.objective, 1e-6);
}

TEST(OracleAgreement, StraightRunFromRest) {
  solver::ProblemSpec p = base_problem();
  p.u_prev = {0.0, 0.0};
  expect_agreement(solve_both(p), "from rest");
}

TEST(OracleAgreement, OneObstacleDetour) {
  solver::ProblemSpec p = base_problem();
  ASSERT_TRUE(p.branches[0].add_obstacle({{5.0, 0.8}, {0.0, 0.0}, 1.0}).ok());  // the straight line cuts 0.2 m into it
  const Both b = solve_both(p);
  expect_agreement(b, "detour");
  EXPECT_GT(b.ipopt_q.objective, 1e-3);  // a real detour, not the straight run
}

// A guidance point 3 m to the left of the straight run and keep-in rows y ≤ 1 on every state
// (BranchSpec::keep_in, the path corridor's form): the soft corridor and C_guide pull against each
// other, so the optimum ends between the corridor's edge and the guidance point; the two solvers
// must find the same one.
TEST(OracleAgreement, KeepInCorridorAgainstAnOffsetGuidancePoint) {
  solver::ProblemSpec p = base_problem();
  p.branches[0].guidance = {p.horizon * p.dt * 1.8, 3.0};
  p.branches[0].keep_in_weight = 10.0;
  for (int k = 0; k < p.horizon; ++k) p.branches[0].keep_in[k] = {Eigen::Vector2d(0.0, 1.0), -1.0};
  // At the default tolerances occnav stops 0.24 m and 2.3 % below Ipopt (its kinematic slack,
  // above); at tighter ones the two meet, which checks the term itself.
  solver::SolverOptions tight;
  tight.feasibility_tol = 1e-3;
  tight.xi_pri = 1e-3;
  tight.xi_dual = 1e-3;
  tight.max_iterations = 2000;
  const Both b = solve_both(p, tight);
  expect_agreement(b, "keep-in");
  // The last state sits between the corridor's edge and the guidance point: the corridor works.
  const double y_end = b.ipopt.x[solver::kNx * (p.horizon - 1) + solver::kIpy];
  EXPECT_GT(y_end, 1.0);
  EXPECT_LT(y_end, 2.5);
}

// Known difference, kept as documentation: an obstacle almost centred on the cold start's straight
// line. Ipopt detours; occnav spends its 300 iterations with the kinematic residual stuck near
// 0.09 (> feasibility_tol) and a trajectory 2.2 m from Ipopt's (measured). Only Ipopt is checked.
TEST(OracleAgreement, CentredObstacleOccnavDoesNotConvergeCold) {
  solver::ProblemSpec p = base_problem();
  ASSERT_TRUE(p.branches[0].add_obstacle({{5.0, 0.3}, {0.0, 0.0}, 1.0}).ok());
  const Both b = solve_both(p);
  std::printf("[centred] ipopt %s J=%.4f | occnav %s J=%.4f viol %.3f max|dp| %.3f m\n", b.ipopt.status_text.c_str(),
              b.ipopt_q.objective, solver::to_string(b.report.status), b.occnav_q.objective, b.occnav_q.max_violation,
              b.max_position_diff);
  EXPECT_TRUE(b.ipopt.converged);
  EXPECT_LE(b.ipopt_q.max_violation, 1e-5);
}

TEST(OracleAgreement, TwoBranchesWithConsensus) {
  solver::ProblemSpec p = base_problem();
  p.n_branches = 2;
  p.n_consensus = 8;
  for (int z = 0; z < 2; ++z) {
    p.branches[z].guidance = {10.8, 0.0};
    p.branches[z].consensus_weight = 0.5;
    ASSERT_TRUE(p.branches[z].add_obstacle({{8.0, -0.8}, {0.0, 0.0}, 1.0}).ok());  // both: cut 0.2 m into the line
  }
  ASSERT_TRUE(p.branches[1].add_risk({3.5, 0.85}, 1.0).ok());  // cautious branch: a risk circle inside the consensus
                                             // segment (first 8 steps ≈ 3.6 m), 0.15 m into the line
  const Both b = solve_both(p);
  expect_agreement(b, "2 branches");
  EXPECT_GT(b.ipopt_q.objective, 1e-3);
}

TEST(OracleAgreement, MovingObstacleCrossing) {
  solver::ProblemSpec p = base_problem();
  ASSERT_TRUE(p.branches[0].add_obstacle({{6.0, 3.0}, {0.0, -0.8}, 1.0}).ok());  // crosses the lane ahead
  expect_agreement(solve_both(p), "mover");
}

}  // namespace
}  // namespace occnav::oracle
