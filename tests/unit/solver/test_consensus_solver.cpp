// The consensus ADMM solver on small crafted problems: known optimum, detours, consensus, input
// limits, warm start, determinism across thread counts, fault injection (bad input: test_bad_input.cpp).
#include "occnav/solver/consensus_solver.hpp"
#include "solver_test_problems.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cstring>

namespace occnav::solver {
namespace {

// Independent optimum of the straight run: with θ ≡ 0 and ω ≡ 0 the problem is the quadratic
//   Σ w_vel(v_k − v_ref)² + (w_acc/Δt²)Σ(v_k − v_{k−1})² + w_guide(Δt·Σv_k − g_x)²,  v_{−1} = 0,
// solved here by its normal equations with a dense LDLT.
Eigen::VectorXd straight_run_optimum(const ProblemSpec& p) {
  const int n = p.horizon;
  const double ca = p.weights.w_acc / (p.dt * p.dt);
  Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < n; ++k) {
    Q(k, k) += p.weights.w_vel;
    b(k) += p.weights.w_vel * p.v_ref;
    Q(k, k) += ca;  // (v_k − v_{k−1})², v_{−1} = u_prev = 0
    if (k > 0) {
      Q(k - 1, k - 1) += ca;
      Q(k, k - 1) -= ca;
      Q(k - 1, k) -= ca;
    }
  }
  const double gx = p.branches[0].guidance.x();
  Q += p.weights.w_guide * p.dt * p.dt * Eigen::MatrixXd::Ones(n, n);
  b += Eigen::VectorXd::Constant(n, p.weights.w_guide * p.dt * gx);
  return Q.ldlt().solve(b);
}

TEST(ConsensusSolver, StraightRunFindsTheClosedFormOptimum) {
  ProblemSpec p = testing::straight_run(10.8);
  const Eigen::VectorXd v_star = straight_run_optimum(p);
  // Tight tolerances: the ALM limit is the exact optimum whatever ρ_kin; a larger ρ_kin makes the
  // multiplier iteration converge in fewer iterations (with ρ_kin = 1 it gains ~2× per 30).
  ProblemSpec p_tight = p;
  p_tight.penalties.rho_kin = 20.0;
  SolverOptions o;
  o.eps_dual = 1e-7;
  o.feasibility_tol = 1e-8;
  o.inner.grad_tol = 1e-8;
  o.inner.max_newton_steps = 5;
  ConsensusSolver tight(o);
  const SolveReport& r = tight.solve(p_tight);
  ASSERT_TRUE(r.converged) << to_string(r.status) << " after " << r.iterations;
  double err = 0.0;
  for (int k = 0; k < p.horizon; ++k) {
    err = std::max(err, std::abs(tight.input(0, k)(0) - v_star(k)));
    EXPECT_NEAR(tight.input(0, k)(1), 0.0, 1e-9);
    EXPECT_NEAR(tight.state(0, k + 1)(1), 0.0, 1e-9);
  }
  EXPECT_LT(err, 1e-5);
  // The profile accelerates from rest towards v_ref.
  EXPECT_LT(v_star(0), v_star(5));
  EXPECT_NEAR(v_star(p.horizon - 1), p.v_ref, 0.3);

  // Paper tolerances: converged, close to the optimum.
  ConsensusSolver paper;
  const SolveReport& rp = paper.solve(p);
  EXPECT_TRUE(rp.converged) << to_string(rp.status);
  double err_paper = 0.0;
  for (int k = 0; k < p.horizon; ++k) err_paper = std::max(err_paper, std::abs(paper.input(0, k)(0) - v_star(k)));
  EXPECT_LT(err_paper, 0.1);
  EXPECT_LT(rp.max_violation, paper.options().feasibility_tol);
}

TEST(ConsensusSolver, CircleOnTheLineForcesADetour) {
  ProblemSpec p = testing::straight_run(10.8);
  ASSERT_TRUE(p.branches[0].add_obstacle({{5.0, 0.5}, {0.0, 0.0}, 1.0}).ok());
  ConsensusSolver s;
  const SolveReport& r = s.solve(p);
  ASSERT_TRUE(r.converged) << to_string(r.status) << " after " << r.iterations << " its, viol " << r.max_violation;
  const double tol = s.options().feasibility_tol;
  EXPECT_LE(r.branches[0].violation.kin, tol);
  EXPECT_LE(r.branches[0].violation.circle, tol);
  double min_y = 0.0;
  for (int k = 1; k <= p.horizon; ++k) {
    const State st = s.state(0, k);
    EXPECT_GE((st.head<2>() - Eigen::Vector2d(5.0, 0.5)).norm(), 1.0 - tol) << "k = " << k;
    min_y = std::min(min_y, st(1));
  }
  EXPECT_LT(min_y, -0.45);  // passes below the circle (its centre is 0.5 m above the line)
}

TEST(ConsensusSolver, BranchesWithDifferentRiskCirclesShareTheirFirstStates) {
  ProblemSpec p = testing::straight_run(10.8);
  p.n_branches = 2;
  p.branches[1] = p.branches[0];
  ASSERT_TRUE(p.branches[1].add_risk({6.0, 1.0}, 1.2).ok());  // only branch 1 sees this risk region
  ConsensusSolver s;
  const SolveReport& r = s.solve(p);
  ASSERT_TRUE(r.converged) << to_string(r.status) << " after " << r.iterations;
  EXPECT_LE(r.primal_residual, s.options().xi_pri);
  for (int z = 0; z < 2; ++z) EXPECT_LE(r.branches[z].max_violation, s.options().feasibility_tol);
  double max_gap = 0.0;
  for (int k = 1; k <= p.n_consensus; ++k) max_gap = std::max(max_gap, (s.state(0, k) - s.state(1, k)).norm());
  EXPECT_LT(max_gap, s.options().xi_pri);
  // After the consensus segment branch 1 keeps away from its risk region, branch 0 need not.
  double gap_late = 0.0;
  for (int k = p.n_consensus + 1; k <= p.horizon; ++k) gap_late = std::max(gap_late, (s.state(0, k) - s.state(1, k)).norm());
  EXPECT_GT(gap_late, 0.05);
  double closest[2] = {1e9, 1e9};
  for (int z = 0; z < 2; ++z)
    for (int k = 1; k <= p.horizon; ++k)
      closest[z] = std::min(closest[z], (s.state(z, k).head<2>() - Eigen::Vector2d(6.0, 1.0)).norm());
  EXPECT_GE(closest[1], 1.2 - s.options().feasibility_tol);
  EXPECT_LT(closest[0], closest[1] - 0.05);  // branch 0 is free to pass closer
}

TEST(ConsensusSolver, ThreeBranchProblemConvergesAndWarmStartHelps) {
  ProblemSpec p = testing::three_branch(10);
  ConsensusSolver s;
  const SolveReport r0 = s.solve(p);
  ASSERT_TRUE(r0.converged) << to_string(r0.status) << " its " << r0.iterations << " viol " << r0.max_violation
                            << " grad " << r0.max_grad_norm << " pri " << r0.primal_residual;
  EXPECT_FALSE(r0.warm_started);
  int warm_iterations = 0, steps = 0;
  for (; steps < 10; ++steps) {
    testing::advance(p, s);
    const SolveReport& r = s.solve(p);
    EXPECT_TRUE(r.warm_started);
    EXPECT_TRUE(r.converged) << "step " << steps << ": " << to_string(r.status) << " viol " << r.max_violation;
    warm_iterations += r.iterations;
  }
  EXPECT_LT(warm_iterations, steps * r0.iterations);
}

TEST(ConsensusSolver, RespectsInputLimits) {
  ProblemSpec p = testing::straight_run(10.8);
  p.limits.v_max = 1.0;
  p.limits.a_max = 1.5;
  ConsensusSolver s;
  const SolveReport& r = s.solve(p);
  ASSERT_TRUE(r.converged) << to_string(r.status);
  const double tol = s.options().feasibility_tol;
  double v_before = 0.0;
  for (int k = 0; k < p.horizon; ++k) {
    const Input u = s.input(0, k);
    EXPECT_LE(u(0), 1.0 + tol);
    EXPECT_LE(std::abs(u(0) - v_before), 1.5 * p.dt + tol) << "k = " << k;
    v_before = u(0);
  }
}

TEST(ConsensusSolver, BitIdenticalWithOneAndTwoThreads) {
  auto run = [](int threads) {
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism, threads);
    ProblemSpec p = testing::three_branch(10);
    ConsensusSolver s;
    std::vector<double> out;
    for (int step = 0; step < 4; ++step) {
      const SolveReport& r = s.solve(p);
      out.push_back(r.iterations);
      for (int z = 0; z < p.n_branches; ++z)
        for (int k = 0; k < p.horizon; ++k)
          for (int i = 0; i < kNx; ++i) out.push_back(s.stages(z)[k](i));
      testing::advance(p, s);
    }
    return out;
  };
  const std::vector<double> a = run(1), b = run(2);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
}

TEST(ConsensusSolver, FaultNaNIsReportedNotThrown) {
  SolverOptions o;
  o.fault.kind = FaultInjection::Kind::kNaN;
  o.fault.at_call = 1;
  ConsensusSolver s(o);
  ProblemSpec p = testing::three_branch(6);
  EXPECT_TRUE(s.solve(p).finite);
  testing::advance(p, s);
  const SolveReport& bad = s.solve(p);
  EXPECT_FALSE(bad.finite);
  EXPECT_FALSE(bad.converged);
  EXPECT_FALSE(bad.usable());
  EXPECT_EQ(bad.status, SolveStatus::kNonFinite);
  EXPECT_FALSE(bad.branches[0].finite);
  // The next call starts cold and succeeds.
  const SolveReport& next = s.solve(p);
  EXPECT_FALSE(next.warm_started);
  EXPECT_TRUE(next.finite);
  EXPECT_TRUE(next.converged);
}

TEST(ConsensusSolver, FaultNoConvergenceRunsTheBudget) {
  SolverOptions o;
  o.max_iterations = 7;
  o.fault.kind = FaultInjection::Kind::kNoConvergence;
  ConsensusSolver s(o);
  const SolveReport& r = s.solve(testing::three_branch(6));
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.status, SolveStatus::kMaxIterations);
  EXPECT_EQ(r.iterations, 7);
  EXPECT_TRUE(r.finite);
}

TEST(ConsensusSolver, FaultHookAtAChosenIteration) {
  SolverOptions o;
  o.fault.nan_hook = [](int call, int iteration) { return call == 0 && iteration == 2; };
  ConsensusSolver s(o);
  const SolveReport& r = s.solve(testing::three_branch(6));
  EXPECT_EQ(r.status, SolveStatus::kNonFinite);
  EXPECT_EQ(r.iterations, 3);
}

TEST(ConsensusSolver, ControlTreeScheduleSharesTheTrunk) {
  SolverOptions o = SolverOptions::control_tree();
  ConsensusSolver s(o);
  ProblemSpec p = testing::straight_run(10.8);
  p.horizon = 20;
  p.n_consensus = 4;  // trunk of 1 s
  p.n_branches = 2;
  p.branches[1] = p.branches[0];
  ASSERT_TRUE(p.branches[1].add_obstacle({{5.0, 0.8}, {0.0, 0.0}, 1.0}).ok());  // hypothesised obstacle present
  // The inner AL runs 10 multiplier rounds; with ρ_kin = 1 the kinematic residual is still
  // ~0.1 m after them, with ρ_kin = 10 it is below 1e-2 (the control-tree planner should set it).
  p.penalties.rho_kin = 10.0;
  p.branches[0].consensus_weight = 0.75;
  p.branches[1].consensus_weight = 0.25;
  const SolveReport& r = s.solve(p);
  EXPECT_TRUE(r.finite);
  EXPECT_NE(r.status, SolveStatus::kNonFinite);
  EXPECT_TRUE(r.converged) << to_string(r.status) << " viol " << r.max_violation;
  EXPECT_LE(r.max_violation, o.feasibility_tol);
  for (int k = 1; k <= p.n_consensus; ++k) EXPECT_LT((s.state(0, k) - s.state(1, k)).norm(), 0.1) << "k = " << k;
  EXPECT_EQ(o.schedule.rho_at(0), 0.0);
  EXPECT_EQ(o.schedule.rho_at(1), 1.0);  // μ_init = 2 → ρ = 1
  EXPECT_EQ(o.schedule.rho_at(3), 4.0);  // μ = 2·2² = 8
}

}  // namespace
}  // namespace occnav::solver
