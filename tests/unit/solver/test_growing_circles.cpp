// Growing (time-indexed) risk circles, the seeded restart after a failure and the heading
// unwrapping of the warm start: hand-derived values on small problems.
#include "occnav/solver/consensus_solver.hpp"
#include "support/problem_io.hpp"
#include "solver_test_problems.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

namespace occnav::solver {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(GrowingCircle, RadiusGrowsLinearlyUpToItsFinalRadius) {
  MovingCircle c;
  c.r = 2.0;
  c.r_start = 0.5;
  c.growth = 1.0;
  // r(j) = min(2, 0.5 + 1·j·0.25)
  EXPECT_DOUBLE_EQ(c.radius_at(0, 0.25), 0.5);
  EXPECT_DOUBLE_EQ(c.radius_at(2, 0.25), 1.0);
  EXPECT_DOUBLE_EQ(c.radius_at(6, 0.25), 2.0);
  EXPECT_DOUBLE_EQ(c.radius_at(20, 0.25), 2.0);
  c.growth = 0.0;  // fixed circle: r at every step, r_start unused
  EXPECT_DOUBLE_EQ(c.radius_at(0, 0.25), 2.0);
}

TEST(GrowingCircle, FeasibilityUsesTheRadiusOfEachStep) {
  // Straight run at 1 m/s from the origin: s(j) = (0.25·j, 0). A growing circle centred at
  // (3, 0) with r(j) = 0.5 + 0.25·j (cap 10) penetrates by 0.5 + 0.25j − |3 − 0.25j|:
  // 0.5j − 2.5 for j ≤ 12, 3.5 for j ≥ 12, so the largest penetration is 3.5.
  ProblemSpec p = testing::straight_run();
  ASSERT_TRUE(p.branches[0].add_risk({3.0, 0.0}, 10.0, 0.5, 1.0).ok());
  StageVec x[kMaxHorizon];
  for (int k = 0; k < p.horizon; ++k) x[k] << 1.0, 0.0, 0.25 * (k + 1), 0.0, 0.0;
  EXPECT_NEAR(feasibility(p, 0, x).circle, 3.5, 1e-12);
  // The same circle with a fixed radius 10 penetrates by 10 − 0 = 10 at j = 12 (on the centre).
  ProblemSpec q = testing::straight_run();
  ASSERT_TRUE(q.branches[0].add_risk({3.0, 0.0}, 10.0).ok());
  EXPECT_NEAR(feasibility(q, 0, x).circle, 10.0, 1e-12);
}

TEST(GrowingCircle, SolverStopsBeforeTheGrowingCircle) {
  // A circle ahead at (6, 0) whose radius grows from 0.5 at 1 m/s up to 3 m. The robot, driving
  // along the x axis toward it, must be outside it at every step; with its final radius of 3 m
  // reached at t = 2.5 s, p_x(k) ≤ 6 − min(3, 0.5 + t_k) for every k (to the feasibility tolerance).
  ProblemSpec p = testing::straight_run(8.0);
  p.penalties = {1000.0, 10.0, 10.0, 1.0};  // the cmpc planner's penalties
  ASSERT_TRUE(p.branches[0].add_risk({6.0, 0.0}, 3.0, 0.5, 1.0).ok());
  ConsensusSolver s;
  const SolveReport& r = s.solve(p);
  ASSERT_TRUE(r.usable(s.options().feasibility_tol)) << to_string(r.status) << " violation " << r.max_violation << " after " << r.iterations;
  for (int k = 1; k <= p.horizon; ++k) {
    const State st = s.state(0, k);
    const double rk = std::min(3.0, 0.5 + 0.25 * k);
    EXPECT_GE(std::hypot(st(0) - 6.0, st(1)), rk - s.options().feasibility_tol) << "k = " << k;
  }
}

TEST(GrowingCircle, RecordedProblemsKeepTheGrowth) {
  std::vector<RecordedProblem> probs(1);
  probs[0].source = "test";
  probs[0].problem = testing::straight_run();
  ASSERT_TRUE(probs[0].problem.branches[0].add_risk({3.0, 1.0}, 2.5, 0.75, 0.5).ok());
  ASSERT_TRUE(probs[0].problem.branches[0].add_risk({4.0, -1.0}, 1.5).ok());
  ASSERT_TRUE(probs[0].problem.branches[0].add_speed_risk({5.0, 0.5}, 1.25, 0.35, 0.125).ok());
  std::stringstream ss;
  write_problems(ss, probs);
  const std::vector<RecordedProblem> back = read_problems(ss, "mem");
  ASSERT_EQ(back.size(), 1u);
  const BranchSpec& b = back[0].problem.branches[0];
  ASSERT_EQ(b.n_risk, 3);
  EXPECT_EQ(b.circles[0].r, 2.5);
  EXPECT_EQ(b.circles[0].r_start, 0.75);
  EXPECT_EQ(b.circles[0].growth, 0.5);
  EXPECT_EQ(b.circles[1].growth, 0.0);
  EXPECT_FALSE(b.circles[1].speed_dependent());
  EXPECT_EQ(b.circles[2].r, 1.25);
  EXPECT_EQ(b.circles[2].speed_gain, 0.35);
  EXPECT_EQ(b.circles[2].speed_gain2, 0.125);
}

TEST(GrowingCircle, RecordedProblemsKeepTheRobotAxis) {
  std::vector<RecordedProblem> probs(1);
  probs[0].source = "test";
  probs[0].problem = testing::straight_run();
  MovingCircle obstacle;
  obstacle.c0 = {3.0, 1.0};
  obstacle.vel = {0.0, -0.5};
  obstacle.r = 1.2;
  obstacle.body_half_length = 0.4;
  obstacle.body_offset = 0.25;
  ASSERT_TRUE(probs[0].problem.branches[0].add_obstacle(obstacle).ok());
  MovingCircle risk;
  risk.c0 = {5.0, 0.5};
  risk.r = 2.0;
  risk.r_start = 1.0;
  risk.growth = 0.5;
  risk.body_half_length = 2.25;
  ASSERT_TRUE(probs[0].problem.branches[0].add_risk(risk).ok());
  ASSERT_TRUE(probs[0].problem.branches[0].add_risk({6.0, 0.0}, 1.0).ok());
  std::stringstream ss;
  write_problems(ss, probs);
  const std::vector<RecordedProblem> back = read_problems(ss, "mem");
  ASSERT_EQ(back.size(), 1u);
  const BranchSpec& b = back[0].problem.branches[0];
  ASSERT_EQ(b.n_obstacles, 1);
  ASSERT_EQ(b.n_risk, 2);
  EXPECT_EQ(b.circles[0].body_half_length, 0.4);
  EXPECT_EQ(b.circles[0].body_offset, 0.25);
  EXPECT_EQ(b.circles[1].body_offset, 0.0);
  EXPECT_EQ(b.circles[0].vel.y(), -0.5);
  EXPECT_EQ(b.circles[1].body_half_length, 2.25);
  EXPECT_EQ(b.circles[1].growth, 0.5);
  EXPECT_EQ(b.circles[2].body_half_length, 0.0);
  // A malformed tail is refused with the record named.
  std::stringstream bad(ss.str().replace(ss.str().find("segment 0.4"), 11, "segment x"));
  EXPECT_THROW(read_problems(bad, "bad.txt"), std::runtime_error);
  std::stringstream bad_offset(ss.str().replace(ss.str().find("offset 0.25"), 11, "offset 0.25 9"));
  EXPECT_THROW(read_problems(bad_offset, "bad-offset.txt"), std::runtime_error);
  // A negative half-length is refused by the problem's own check.
  std::stringstream negative(ss.str().replace(ss.str().find("segment 0.4"), 11, "segment -1"));
  EXPECT_THROW(read_problems(negative, "negative.txt"), std::runtime_error);
}

TEST(SeededStart, StartsFromTheRollOutOfTheSeedInputs) {
  // One iteration only, so the iterate is the seed's roll-out after one ADMM iteration; the report
  // says it was seeded and not warm-started, and the seed is used once.
  ProblemSpec p = testing::straight_run();
  ConsensusSolver s;
  s.solve(p);
  Input seed[3] = {Input(0.5, 0.0), Input(0.25, 0.0), Input(0.0, 0.0)};
  s.seed_rollout(seed, 3);
  s.options().max_iterations = 1;
  const SolveReport& r1 = s.solve(p);
  EXPECT_TRUE(r1.seeded);
  EXPECT_FALSE(r1.warm_started);
  const SolveReport& r2 = s.solve(p);
  EXPECT_FALSE(r2.seeded);
  EXPECT_TRUE(r2.warm_started);
}

TEST(SeededStart, SeedRollOutIsTheInitialIterate) {
  // With zero iterations allowed the returned iterate is the seed's roll-out itself: v = 0.5,
  // then 0.25, then 0 (the last repeated), ω clamped to κ_max·v; positions integrate v·Δt.
  ProblemSpec p = testing::straight_run();
  SolverOptions o;
  o.max_iterations = 0;
  ConsensusSolver s(o);
  Input seed[3] = {Input(0.5, 5.0), Input(0.25, 0.0), Input(0.0, 0.0)};
  s.seed_rollout(seed, 3);
  s.solve(p);
  EXPECT_DOUBLE_EQ(s.input(0, 0)(0), 0.5);
  EXPECT_DOUBLE_EQ(s.input(0, 0)(1), p.limits.kappa_max * 0.5);
  EXPECT_DOUBLE_EQ(s.input(0, 1)(0), 0.25);
  EXPECT_DOUBLE_EQ(s.input(0, 5)(0), 0.0);
  EXPECT_NEAR(s.state(0, 1)(0), 0.125, 1e-15);
}

TEST(WarmStart, HeadingWrapOfTheMeasuredStateIsUnwrapped) {
  // Heading west, θ = π − 0.005. The next measured state is the first planned state with its
  // heading written 2π lower (the car wraps θ to (−π, π]). The warm start must be shifted by −2π
  // so that the second solve's iterate stays next to s(0): converged, no 2π turn in the plan.
  ProblemSpec p = testing::straight_run();
  p.s0 = {0.0, 0.0, kPi - 0.005};
  p.u_prev = {1.0, 0.0};
  p.branches[0].guidance = {-10.8, 0.0};
  ConsensusSolver s;
  ASSERT_TRUE(s.solve(p).converged);
  const State end_first = s.state(0, p.horizon);
  ProblemSpec q = p;
  q.s0 = {s.state(0, 1)(0), s.state(0, 1)(1), s.state(0, 1)(2) - 2.0 * kPi};
  const SolveReport& r = s.solve(q);
  EXPECT_TRUE(r.warm_started);
  EXPECT_TRUE(r.converged);
  for (int k = 1; k <= q.horizon; ++k) EXPECT_LT(std::abs(s.state(0, k)(2) - q.s0(2)), 0.5) << "k = " << k;
  EXPECT_NEAR(s.state(0, q.horizon)(0), end_first(0), 1.0);
}

TEST(CutCircle, StatesPastLastStepAreFreeOfIt) {
  // The straight run s(j) = (0.25·j, 0) against a fixed circle of radius 10 at (3, 0): it
  // penetrates by 10 − |3 − 0.25j|, most at j = 12 (10). Cut after s(4), the largest penetration
  // is that of j = 4: 10 − 2 = 8; past it the radius is 0 (speed terms included).
  ProblemSpec p = testing::straight_run();
  MovingCircle c;
  c.c0 = {3.0, 0.0};
  c.r = 10.0;
  c.speed_gain = 0.5;
  c.last_step = 4;
  ASSERT_TRUE(p.branches[0].add_risk(c).ok());
  EXPECT_DOUBLE_EQ(c.radius_at(4, 0.25, 2.0), 10.0 + 0.5 * 2.0);
  EXPECT_DOUBLE_EQ(c.radius_at(5, 0.25, 2.0), 0.0);
  EXPECT_DOUBLE_EQ(c.radius_speed_slope(5, 2.0), 0.0);
  StageVec x[kMaxHorizon];
  for (int k = 0; k < p.horizon; ++k) x[k] << 0.0, 0.0, 0.25 * (k + 1), 0.0, 0.0;  // v = 0: no speed term
  EXPECT_NEAR(feasibility(p, 0, x).circle, 8.0, 1e-12);
  p.branches[0].circles[0].last_step = 0;
  EXPECT_FALSE(p.validate().ok());
}

TEST(StoppedMover, CentreMovesUntilItsStopTimeAndStandsAfter) {
  MovingCircle c;
  c.c0 = {0.0, 3.0};
  c.vel = {0.0, -1.0};
  c.stop_time = 1.0;
  // t = 0.5 s: (0, 2.5); t = 1 s and later: (0, 2).
  EXPECT_DOUBLE_EQ(c.centre_at(2, 0.25).y(), 2.5);
  EXPECT_DOUBLE_EQ(c.centre_at(4, 0.25).y(), 2.0);
  EXPECT_DOUBLE_EQ(c.centre_at(20, 0.25).y(), 2.0);
  c.stop_time = std::numeric_limits<double>::infinity();
  EXPECT_DOUBLE_EQ(c.centre_at(20, 0.25).y(), -2.0);
  ProblemSpec p = testing::straight_run();
  c.stop_time = -0.1;
  c.r = 0.5;
  ASSERT_TRUE(p.branches[0].add_obstacle(c).ok());
  EXPECT_FALSE(p.validate().ok());
}

}  // namespace
}  // namespace occnav::solver
