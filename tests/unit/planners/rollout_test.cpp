// Recovery roll-outs (rollout_recovery.hpp) against hand-computed unicycle motion.
#include <gtest/gtest.h>

#include <cmath>

#include "occnav/planners/rollout_recovery.hpp"

namespace occnav::branch {
namespace {

solver::ProblemSpec straight_problem() {
  solver::ProblemSpec p;
  p.horizon = 4;
  p.dt = 0.5;
  p.n_branches = 1;
  p.s0 = solver::State(0.0, 0.0, 0.0);
  p.limits.v_max = 2.0;
  p.limits.kappa_max = 1.0;
  return p;
}

// straight_problem() over 12 steps of 0.25 s at v_ref 1.6 m/s, guided towards `g`.
solver::ProblemSpec long_problem(Eigen::Vector2d g) {
  solver::ProblemSpec p = straight_problem();
  p.horizon = 12;
  p.dt = 0.25;
  p.v_ref = 1.6;
  p.branches[0].guidance = g;
  return p;
}

// 16 circles of radius r with centres on a circle of `radius` about the origin, as obstacles or
// as risk circles.
void add_ring(solver::BranchSpec& b, double radius, double r, bool risk) {
  for (int i = 0; i < 16; ++i) {
    const double a = 2.0 * 3.141592653589793 * i / 16;
    const Eigen::Vector2d c(radius * std::cos(a), radius * std::sin(a));
    if (risk) {
      ASSERT_TRUE(b.add_risk(c, r).ok());
    } else {
      solver::MovingCircle m;
      m.c0 = c;
      m.r = r;
      ASSERT_TRUE(b.add_obstacle(m).ok());
    }
  }
}

TEST(Rollout, MarginOfAStraightRunAgainstACircle) {
  solver::ProblemSpec p = straight_problem();
  solver::MovingCircle c;
  c.c0 = Eigen::Vector2d(3.0, 0.0);
  c.r = 0.5;
  ASSERT_TRUE(p.branches[0].add_obstacle(c).ok());
  // v = 1 m/s, Δt = 0.5 s: x = 0.5, 1, 1.5, 2 at s(1..4); nearest 1 m from the centre.
  const std::vector<solver::Input> u(4, solver::Input(1.0, 0.0));
  EXPECT_NEAR(rollout_margin(p, u), 1.0 - 0.5, 1e-12);
  // A circle moving toward the robot at 1 m/s: centre at 3 − 0.5·j at s(j), x = 0.5·j, so the
  // distance is |3 − j|: 0 at j = 3, where the robot's centre meets the circle's.
  solver::ProblemSpec q = straight_problem();
  c.vel = Eigen::Vector2d(-1.0, 0.0);
  ASSERT_TRUE(q.branches[0].add_obstacle(c).ok());
  EXPECT_NEAR(rollout_margin(q, u), 0.0 - 0.5, 1e-12);
}

TEST(Rollout, BestCandidateIsFeasibleAndNearsTheTarget) {
  solver::ProblemSpec p = long_problem(Eigen::Vector2d(6.0, 3.0));
  // A disc straight ahead.
  solver::MovingCircle c;
  c.c0 = Eigen::Vector2d(1.6, 0.0);
  c.r = 0.8;
  ASSERT_TRUE(p.branches[0].add_obstacle(c).ok());
  Rollout r;
  ASSERT_TRUE(best_feasible_rollout(p, r));
  ASSERT_EQ(r.inputs.size(), 12u);
  // Replay it by hand: every state clear of the disc, the end nearer the target, at rest.
  double x = 0, y = 0, th = 0;
  for (const solver::Input& uk : r.inputs) {
    EXPECT_LE(std::abs(uk(1)), p.limits.kappa_max * uk(0) + 1e-12);
    x += p.dt * uk(0) * std::cos(th);
    y += p.dt * uk(0) * std::sin(th);
    th += p.dt * uk(1);
    EXPECT_GE(std::hypot(x - 1.6, y) - 0.8, 0.0);
  }
  EXPECT_NEAR(std::hypot(x - 6.0, y - 3.0), r.end_distance, 1e-9);
  EXPECT_LT(r.end_distance, std::hypot(6.0, 3.0));
  EXPECT_EQ(r.inputs.back()(0), 0.0);
}

TEST(Rollout, NoneWhenEnclosed) {
  solver::ProblemSpec p = straight_problem();
  p.horizon = 8;
  p.branches[0].guidance = Eigen::Vector2d(5.0, 0.0);
  // A ring of discs 0.3 m around the robot: every moving candidate enters one.
  add_ring(p.branches[0], 0.6, 0.3, false);
  Rollout r;
  EXPECT_FALSE(best_feasible_rollout(p, r));
  EXPECT_FALSE(best_feasible_rollout(p, r, /*escape=*/true));
}

// Evasion: risk circles all round make every candidate infeasible, and a seen mover crosses the
// robot's spot: (0, −3) moving +y at 1.5 m/s with radius 0.5 reaches the origin at t = 2 s, so a
// robot that stops where it is has margin 0 − 0.5 = −0.5 against it (at s(8), 2 s in). The
// evasion takes the candidate with the best margin against the mover alone, which clears it,
// though it enters a risk circle; without the mover nothing is taken (the enclosure stands).
TEST(Rollout, EvadesASeenMoverWhenNoCandidateIsFeasible) {
  solver::ProblemSpec p = long_problem(Eigen::Vector2d(5.0, 0.0));
  solver::MovingCircle mover;
  mover.c0 = Eigen::Vector2d(0.0, -3.0);
  mover.vel = Eigen::Vector2d(0.0, 1.5);
  mover.r = 0.5;
  ASSERT_TRUE(p.branches[0].add_obstacle(mover).ok());
  solver::ProblemSpec ring = p;  // the mover and the ring of risk circles
  add_ring(ring.branches[0], 0.9, 0.35, true);
  const std::vector<solver::Input> stop(12, solver::Input(0.0, 0.0));
  EXPECT_NEAR(rollout_margin(p, stop), -0.5, 1e-12);
  Rollout r;
  ASSERT_TRUE(best_feasible_rollout(ring, r));
  ASSERT_EQ(r.inputs.size(), 12u);
  EXPECT_GT(rollout_margin(p, r.inputs), 0.0);     // clear of the mover
  EXPECT_LT(rollout_margin(ring, r.inputs), 0.0);  // through a risk circle
  // The ring alone (no mover): the stop keeps every circle, so there is nothing to evade.
  solver::ProblemSpec only_ring = ring;
  only_ring.branches[0] = solver::BranchSpec{};
  add_ring(only_ring.branches[0], 0.9, 0.35, true);
  EXPECT_FALSE(best_feasible_rollout(only_ring, r));
  // Static blocks all round instead, 0.15 m from the robot's centre: every candidate moves at
  // least 0.3 m (three steps of 0.1 m before it brakes) and so touches one, and evading the mover
  // never means driving into a block, so the robot stops.
  solver::ProblemSpec blocks = p;
  add_ring(blocks.branches[0], 0.45, 0.3, false);
  EXPECT_FALSE(best_feasible_rollout(blocks, r));
  EXPECT_FALSE(best_feasible_rollout(blocks, r, /*escape=*/true));
}

}  // namespace
}  // namespace occnav::branch
