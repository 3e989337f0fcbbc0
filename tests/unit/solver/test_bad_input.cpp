// Bad problem data are an outcome, not an exception: each kind of bad field gives
// SolveStatus::kBadInput with the field named (its path in ProblemSpec), the value and the kind;
// the solver's state is left as it was; BranchSpec's add_* methods report a full branch or an
// obstacle after a risk circle and leave the branch unchanged.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "occnav/solver/consensus_solver.hpp"
#include "solver_test_problems.hpp"

namespace occnav::solver {
namespace {

using Kind = InputCheck::Kind;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Case {
  const char* name;
  std::function<void(ProblemSpec&)> spoil;  // applied to three_branch()
  Kind kind;
  std::string path;
  double value;  // NaN: the value must be NaN
};

// One bad field per case; the expected path and value are read off the spoiling line.
const Case kCases[] = {
    {"zero horizon", [](ProblemSpec& p) { p.horizon = 0; }, Kind::kOutOfRange, "horizon", 0.0},
    {"negative horizon", [](ProblemSpec& p) { p.horizon = -3; }, Kind::kOutOfRange, "horizon", -3.0},
    {"horizon over capacity", [](ProblemSpec& p) { p.horizon = kMaxHorizon + 1; }, Kind::kCapacityExceeded,
     "horizon", kMaxHorizon + 1.0},
    {"zero dt", [](ProblemSpec& p) { p.dt = 0.0; }, Kind::kOutOfRange, "dt", 0.0},
    {"NaN dt", [](ProblemSpec& p) { p.dt = kNaN; }, Kind::kNonFinite, "dt", kNaN},
    {"consensus longer than the horizon", [](ProblemSpec& p) { p.n_consensus = 30; }, Kind::kOutOfRange,
     "n_consensus", 30.0},
    {"no branch", [](ProblemSpec& p) { p.n_branches = 0; }, Kind::kOutOfRange, "n_branches", 0.0},
    {"too many branches", [](ProblemSpec& p) { p.n_branches = kMaxBranches + 1; }, Kind::kCapacityExceeded,
     "n_branches", kMaxBranches + 1.0},
    {"NaN in the state", [](ProblemSpec& p) { p.s0(2) = kNaN; }, Kind::kNonFinite, "s0[2]", kNaN},
    {"infinite previous input", [](ProblemSpec& p) { p.u_prev(0) = kInf; }, Kind::kNonFinite, "u_prev[0]", kInf},
    {"NaN reference speed", [](ProblemSpec& p) { p.v_ref = kNaN; }, Kind::kNonFinite, "v_ref", kNaN},
    {"negative weight", [](ProblemSpec& p) { p.weights.w_vel = -1.0; }, Kind::kOutOfRange, "weights.w_vel", -1.0},
    {"zero penalty", [](ProblemSpec& p) { p.penalties.rho_risk = 0.0; }, Kind::kOutOfRange, "penalties.rho_risk", 0.0},
    {"negative v_min", [](ProblemSpec& p) { p.limits.v_min = -0.5; }, Kind::kOutOfRange, "limits.v_min", -0.5},
    {"v_max not above v_min", [](ProblemSpec& p) { p.limits.v_max = p.limits.v_min; }, Kind::kOutOfRange,
     "limits.v_max", 0.0},
    {"infinite curvature", [](ProblemSpec& p) { p.limits.kappa_max = kInf; }, Kind::kNonFinite, "limits.kappa_max", kInf},
    {"negative a_max", [](ProblemSpec& p) { p.limits.a_max = -1.0; }, Kind::kOutOfRange, "limits.a_max", -1.0},
    {"negative obstacle count", [](ProblemSpec& p) { p.branches[2].n_obstacles = -1; }, Kind::kOutOfRange,
     "branches[2].n_obstacles", -1.0},
    {"too many circles set by hand", [](ProblemSpec& p) { p.branches[1].n_obstacles = kMaxCirclesPerStep; },
     Kind::kCapacityExceeded, "branches[1].n_obstacles + n_risk", kMaxCirclesPerStep + 4.0},
    {"NaN obstacle velocity", [](ProblemSpec& p) { p.branches[0].circles[1].vel(1) = kNaN; }, Kind::kNonFinite,
     "branches[0].circles[1].vel[1]", kNaN},
    {"infinite obstacle centre", [](ProblemSpec& p) { p.branches[2].circles[0].c0(0) = -kInf; }, Kind::kNonFinite,
     "branches[2].circles[0].c0[0]", -kInf},
    {"negative radius", [](ProblemSpec& p) { p.branches[1].circles[2].r = -0.5; }, Kind::kOutOfRange,
     "branches[1].circles[2].r", -0.5},
    {"negative growth", [](ProblemSpec& p) { p.branches[1].circles[7].growth = -1.0; }, Kind::kOutOfRange,
     "branches[1].circles[7].growth", -1.0},
    {"negative robot axis", [](ProblemSpec& p) { p.branches[2].circles[3].body_half_length = -0.4; },
     Kind::kOutOfRange, "branches[2].circles[3].body_half_length", -0.4},
    {"NaN robot axis", [](ProblemSpec& p) { p.branches[0].circles[0].body_half_length = kNaN; }, Kind::kNonFinite,
     "branches[0].circles[0].body_half_length", kNaN},
    {"NaN guidance", [](ProblemSpec& p) { p.branches[1].guidance(0) = kNaN; }, Kind::kNonFinite,
     "branches[1].guidance[0]", kNaN},
    {"negative consensus weight", [](ProblemSpec& p) { p.branches[0].consensus_weight = -0.1; }, Kind::kOutOfRange,
     "branches[0].consensus_weight", -0.1},
    {"all consensus weights zero",
     [](ProblemSpec& p) {
       for (int z = 0; z < p.n_branches; ++z) p.branches[z].consensus_weight = 0.0;
     },
     Kind::kOutOfRange, "branches[*].consensus_weight", 0.0},
};

TEST(BadInput, EachBadFieldIsNamedInTheReportNeverThrown) {
  for (const Case& c : kCases) {
    SCOPED_TRACE(c.name);
    ProblemSpec p = testing::three_branch();
    ASSERT_TRUE(p.validate().ok());
    c.spoil(p);
    const InputCheck check = p.validate();
    EXPECT_EQ(check.kind, c.kind) << to_string(check.kind);
    EXPECT_EQ(check.path(), c.path);
    if (std::isnan(c.value))
      EXPECT_TRUE(std::isnan(check.value));
    else
      EXPECT_EQ(check.value, c.value);
    EXPECT_NE(check.describe().find(c.path), std::string::npos) << check.describe();

    ConsensusSolver s;
    const SolveReport* rep = nullptr;
    EXPECT_NO_THROW(rep = &s.solve(p));
    ASSERT_NE(rep, nullptr);
    EXPECT_EQ(rep->status, SolveStatus::kBadInput);
    EXPECT_EQ(rep->input.path(), c.path);
    EXPECT_EQ(rep->iterations, 0);
    EXPECT_FALSE(rep->converged);
    EXPECT_FALSE(rep->usable());
    EXPECT_FALSE(rep->usable(1e9));  // no violation was measured: still not usable
  }
}

TEST(BadInput, LimitsOfTheRangesAreAccepted) {
  ProblemSpec p = testing::three_branch();
  p.horizon = kMaxHorizon;
  p.n_consensus = kMaxHorizon;  // N_c = N
  p.limits.a_max = 0.0;         // disabled, not bad
  p.weights = {0.0, 0.0, 0.0};
  p.branches[0].consensus_weight = 0.0;  // one zero weight, the others carry the mean
  p.branches[1].circles[0].r = 0.0;
  EXPECT_TRUE(p.validate().ok()) << p.validate().describe();
  EXPECT_EQ(p.validate().describe(), "solver: ok");
}

TEST(BadInput, RefusedProblemLeavesTheSolverAsItWas) {
  ConsensusSolver s;
  ProblemSpec good = testing::three_branch();
  const SolveReport first = s.solve(good);
  ASSERT_NE(first.status, SolveStatus::kBadInput);
  EXPECT_EQ(first.call_index, 0);
  const double x_before = s.state(1, 5)(0);

  ProblemSpec bad = good;
  bad.s0(0) = kNaN;
  const SolveReport& refused = s.solve(bad);
  EXPECT_EQ(refused.status, SolveStatus::kBadInput);
  EXPECT_EQ(refused.call_index, 1);  // the index the call would have had; not counted
  EXPECT_EQ(s.problem().s0(0), good.s0(0));  // the last problem solved is still the good one
  EXPECT_EQ(s.state(1, 5)(0), x_before);     // and so is its solution

  testing::advance(good, s);
  const SolveReport& next = s.solve(good);
  EXPECT_TRUE(next.warm_started);  // the warm start survived the refused call
  EXPECT_EQ(next.call_index, 1);
  EXPECT_TRUE(next.input.ok());
}

TEST(BadInput, FullBranchRefusesAnotherCircleAndStaysUnchanged) {
  BranchSpec b;
  for (int j = 0; j < kMaxCirclesPerStep; ++j) ASSERT_TRUE(b.add_risk({0.0, 0.0}, 1.0).ok());
  const InputCheck risk = b.add_risk({1.0, 2.0}, 3.0, 0.5, 1.0);
  EXPECT_EQ(risk.kind, Kind::kCapacityExceeded);
  EXPECT_EQ(risk.path(), "circles");
  EXPECT_EQ(risk.value, kMaxCirclesPerStep);
  EXPECT_EQ(b.n_risk, kMaxCirclesPerStep);
  EXPECT_EQ(b.circles[kMaxCirclesPerStep - 1].r, 1.0);

  BranchSpec full_of_obstacles;
  for (int j = 0; j < kMaxCirclesPerStep; ++j) ASSERT_TRUE(full_of_obstacles.add_obstacle({}).ok());
  EXPECT_EQ(full_of_obstacles.add_obstacle({}).kind, Kind::kCapacityExceeded);
  EXPECT_EQ(full_of_obstacles.add_risk({0.0, 0.0}, 1.0).kind, Kind::kCapacityExceeded);
  EXPECT_EQ(full_of_obstacles.n_obstacles, kMaxCirclesPerStep);
  EXPECT_EQ(full_of_obstacles.n_risk, 0);
}

TEST(BadInput, ObstacleAfterARiskCircleIsOutOfOrder) {
  BranchSpec b;
  ASSERT_TRUE(b.add_obstacle({{1.0, 0.0}, {0.0, 0.0}, 0.5}).ok());
  ASSERT_TRUE(b.add_risk({2.0, 0.0}, 0.7).ok());
  const InputCheck late = b.add_obstacle({{3.0, 0.0}, {0.0, 0.0}, 0.5});
  EXPECT_EQ(late.kind, Kind::kOutOfOrder);
  EXPECT_EQ(late.path(), "n_risk");
  EXPECT_EQ(late.value, 1.0);
  EXPECT_EQ(b.n_obstacles, 1);
  EXPECT_EQ(b.n_risk, 1);
  EXPECT_EQ(b.circles[1].c0.x(), 2.0);  // the risk circle is where it was
}

TEST(BadInput, GrowingRiskCircleIsStoredWhole) {
  BranchSpec b;
  ASSERT_TRUE(b.add_risk({1.0, 2.0}, 3.0, 0.5, 1.5).ok());
  const MovingCircle& c = b.circles[0];
  EXPECT_EQ(c.c0, Eigen::Vector2d(1.0, 2.0));
  EXPECT_EQ(c.vel, Eigen::Vector2d::Zero());
  EXPECT_EQ(c.r, 3.0);
  EXPECT_EQ(c.r_start, 0.5);
  EXPECT_EQ(c.growth, 1.5);
  ASSERT_TRUE(b.add_risk({4.0, 5.0}, 0.8).ok());
  EXPECT_EQ(b.circles[1].r_start, 0.0);
  EXPECT_EQ(b.circles[1].growth, 0.0);
}

}  // namespace
}  // namespace occnav::solver
