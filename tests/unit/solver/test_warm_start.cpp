// The warm start between solve() calls: circle multipliers follow their circle by MovingCircle::id
// when the visible set changes order or membership, and a fractional shift interpolates the
// previous solution. With max_iterations = 0 solve() runs no ADMM iteration, so stages() and
// duals() show the warm start itself.
#include "occnav/solver/consensus_solver.hpp"
#include "solver_test_problems.hpp"

#include <gtest/gtest.h>

namespace occnav::solver {
namespace {

// A straight run with a circle on the way (active at the optimum: its multipliers are positive
// somewhere), one beside it and a far one.
ProblemSpec two_obstacles() {
  ProblemSpec p = testing::straight_run(10.8);
  MovingCircle a{{5.0, 0.5}, {0.0, 0.0}, 1.0};
  a.id = 11;
  MovingCircle b{{9.0, -0.6}, {0.0, 0.0}, 0.8};
  b.id = 22;
  MovingCircle far{{4.0, 30.0}, {0.0, 0.0}, 0.5};
  far.id = 33;
  EXPECT_TRUE(p.branches[0].add_obstacle(a).ok());
  EXPECT_TRUE(p.branches[0].add_obstacle(b).ok());
  EXPECT_TRUE(p.branches[0].add_obstacle(far).ok());
  return p;
}

// Solves `p` to convergence, then returns the solver ready for a warm start without iterating.
void solve_then_freeze(ConsensusSolver& s, const ProblemSpec& p) {
  s.options().warm_start_shift = 0.0;
  const SolveReport& r = s.solve(p);
  ASSERT_TRUE(r.converged) << to_string(r.status);
  s.options().max_iterations = 0;
}

double max_dual(const BranchDuals& d, int j, int horizon) {
  double m = 0.0;
  for (int k = 0; k < horizon; ++k) m = std::max(m, d.circle[k][j]);
  return m;
}

TEST(WarmStart, CircleMultipliersFollowTheirIdWhenTheSetChanges) {
  const ProblemSpec p = two_obstacles();
  ConsensusSolver s;
  solve_then_freeze(s, p);
  const BranchDuals before = s.duals(0);
  ASSERT_GT(max_dual(before, 0, p.horizon), 0.0);  // slot 0 (id 11) will hold a new circle

  // New visible set: the far circle gone, a new one first, then b and a swapped.
  ProblemSpec q = p;
  BranchSpec& br = q.branches[0];
  br = BranchSpec{};
  br.guidance = p.branches[0].guidance;
  MovingCircle fresh{{6.0, 3.0}, {0.0, 0.0}, 0.5};
  fresh.id = 44;
  ASSERT_TRUE(br.add_obstacle(fresh).ok());
  ASSERT_TRUE(br.add_obstacle(p.branches[0].circles[1]).ok());
  ASSERT_TRUE(br.add_obstacle(p.branches[0].circles[0]).ok());
  s.solve(q);
  const BranchDuals& after = s.duals(0);
  for (int k = 0; k < p.horizon; ++k) {
    EXPECT_EQ(after.circle[k][0], 0.0) << "k = " << k;                  // id 44: new, starts at 0
    EXPECT_EQ(after.circle[k][1], before.circle[k][1]) << "k = " << k;  // id 22 moved from slot 1
    EXPECT_EQ(after.circle[k][2], before.circle[k][0]) << "k = " << k;  // id 11 moved from slot 0
  }
}

TEST(WarmStart, CirclesWithoutIdKeepTheirSlotOnlyWhileTheCountHolds) {
  ProblemSpec p = two_obstacles();
  for (int j = 0; j < 3; ++j) p.branches[0].circles[j].id = -1;
  ConsensusSolver s;
  solve_then_freeze(s, p);
  const BranchDuals before = s.duals(0);
  ASSERT_GT(max_dual(before, 0, p.horizon), 0.0);

  s.solve(p);  // same count: slot by slot
  for (int k = 0; k < p.horizon; ++k)
    for (int j = 0; j < 3; ++j) EXPECT_EQ(s.duals(0).circle[k][j], before.circle[k][j]);

  ProblemSpec q = p;
  q.branches[0].n_obstacles = 2;  // the far circle dropped: count changed, every circle restarts
  s.solve(q);
  for (int k = 0; k < p.horizon; ++k)
    for (int j = 0; j < 2; ++j) EXPECT_EQ(s.duals(0).circle[k][j], 0.0);
}

TEST(WarmStart, RiskIdsDoNotMatchObstacleIds) {
  ProblemSpec p = two_obstacles();
  ConsensusSolver s;
  solve_then_freeze(s, p);
  // The same ids, now as risk circles: another kind, so no multiplier carries over.
  ProblemSpec q = p;
  BranchSpec& br = q.branches[0];
  br = BranchSpec{};
  br.guidance = p.branches[0].guidance;
  for (int j = 0; j < 2; ++j) {
    ASSERT_TRUE(br.add_risk(p.branches[0].circles[j].c0, p.branches[0].circles[j].r).ok());
    br.circles[j].id = p.branches[0].circles[j].id;
  }
  s.solve(q);
  for (int k = 0; k < p.horizon; ++k)
    for (int j = 0; j < 2; ++j) EXPECT_EQ(s.duals(0).circle[k][j], 0.0);
}

TEST(WarmStart, FractionalShiftInterpolatesBetweenStages) {
  const ProblemSpec p = two_obstacles();
  ConsensusSolver s;
  solve_then_freeze(s, p);
  std::array<StageVec, kMaxHorizon> x;
  std::copy_n(s.stages(0), p.horizon, x.begin());
  const BranchDuals before = s.duals(0);

  s.options().warm_start_shift = 1.25;
  s.solve(p);
  const StageVec* y = s.stages(0);
  const int n = p.horizon;
  // Stage k of the warm start is the previous solution at k + 1.25: 0.75·x[k+1] + 0.25·x[k+2].
  for (int k = 0; k + 2 < n; ++k) {
    const StageVec want = 0.75 * x[k + 1] + 0.25 * x[k + 2];
    EXPECT_LT((y[k] - want).cwiseAbs().maxCoeff(), 1e-12) << "k = " << k;
    EXPECT_NEAR(s.duals(0).circle[k][0], 0.75 * before.circle[k + 1][0] + 0.25 * before.circle[k + 2][0], 1e-12);
  }
  // The last stages extend by the last input rolled out: the input part is that input.
  EXPECT_LT((y[n - 1].head<kNu>() - x[n - 1].head<kNu>()).cwiseAbs().maxCoeff(), 1e-12);
  const State beyond = unicycle_step(state_of(x[n - 1]), input_of(x[n - 1]), p.dt);
  const State want_last = 0.75 * beyond + 0.25 * unicycle_step(beyond, input_of(x[n - 1]), p.dt);
  EXPECT_LT((state_of(y[n - 1]) - want_last).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace occnav::solver
