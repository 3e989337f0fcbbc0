// The augmented Lagrangian's gradient against central finite differences, and the Gauss-Newton
// Hessian's structure.
#include "occnav/solver/lagrangian.hpp"
#include "solver_test_problems.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace occnav::solver {
namespace {

// A branch point near active circles, with non-zero multipliers and a consensus target.
struct Fixture {
  ProblemSpec p = testing::three_branch(10);
  std::array<StageVec, kMaxHorizon> x{}, target{};
  BranchDuals duals;
  ConsensusTerm cons;

  explicit Fixture(int branch, bool with_accel_limit) {
    if (with_accel_limit) p.limits.a_max = 1.0;
    std::mt19937 rng(11);
    std::normal_distribution<double> nd(0.0, 1.0);
    State s = p.s0;
    for (int k = 0; k < p.horizon; ++k) {
      const Input u(1.0 + 0.6 * nd(rng), 0.4 * nd(rng));
      s = unicycle_step(s, u, p.dt);
      x[k] << u, s + 0.05 * State(nd(rng), nd(rng), nd(rng));  // off the dynamics: H_kin ≠ 0
      target[k] = x[k] + 0.1 * StageVec::NullaryExpr([&](Eigen::Index) { return nd(rng); });
    }
    duals.set_zero();
    for (int k = 0; k < p.horizon; ++k) {
      duals.kin[k] = 0.3 * State(nd(rng), nd(rng), nd(rng));
      for (int j = 0; j < p.branches[branch].n_circles(); ++j) duals.circle[k][j] = (k + j) % 3 == 0 ? 0.2 : 0.0;
      for (int i = 0; i < kNumInputLimits; ++i) duals.input[k](i) = (k + i) % 4 == 0 ? 0.1 : 0.0;
      duals.cons[k] = 0.2 * StageVec::NullaryExpr([&](Eigen::Index) { return nd(rng); });
    }
    cons.target = target.data();
    cons.n_steps = p.n_consensus;
    cons.rho = 1.0;
    cons.mask = consensus_mask(p);
  }
};

// Makes every risk circle of `branch` speed-dependent (braking regions, risk_regions.hpp).
void make_speed_dependent(ProblemSpec& p, int branch) {
  BranchSpec& b = p.branches[branch];
  ASSERT_GT(b.n_risk, 0);
  for (int j = b.n_obstacles; j < b.n_circles(); ++j) {
    b.circles[j].speed_gain = 0.35;
    b.circles[j].speed_gain2 = 0.125;
  }
}

// Gives every circle of `branch` the robot's axis segment of half-length `a` (a capsule robot,
// MovingCircle::body_half_length), so both the interior and the clamped case occur.
void make_capsule(ProblemSpec& p, int branch, double a, double offset = 0.0) {
  BranchSpec& b = p.branches[branch];
  for (int j = 0; j < b.n_circles(); ++j) {
    b.circles[j].body_half_length = a;
    b.circles[j].body_offset = offset;
  }
}

// Keep-in rows (BranchSpec::keep_in) on every state of `branch`, about half of them active at the
// fixture's point: a random unit normal through a point 0.3 m off the state either way.
void add_keep_in(Fixture& f, int branch) {
  BranchSpec& b = f.p.branches[branch];
  b.keep_in_weight = 7.0;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  for (int k = 0; k < f.p.horizon; ++k) {
    const double phi = angle(rng);
    b.keep_in[k].a = {std::cos(phi), std::sin(phi)};
    const Eigen::Vector2d pk = f.x[k].segment<2>(kIpx);
    b.keep_in[k].b = -b.keep_in[k].a.dot(pk) + (k % 2 == 0 ? 0.3 : -0.3);
  }
}

void check_gradient(int branch, bool with_accel_limit, PenaltyRule rule, bool speed_risk = false, double capsule = 0.0,
                    double offset = 0.0, bool keep_in = false) {
  Fixture f(branch, with_accel_limit);
  if (keep_in) add_keep_in(f, branch);
  if (speed_risk) make_speed_dependent(f.p, branch);
  if (capsule > 0.0 || offset != 0.0) make_capsule(f.p, branch, capsule, offset);
  const int n = f.p.horizon;
  std::array<StageVec, kMaxHorizon> grad;
  std::array<StageMat, kMaxHorizon> d, e;
  const double l = linearize(f.p, branch, f.x.data(), f.duals, f.cons, rule, grad.data(), d.data(), e.data());
  EXPECT_DOUBLE_EQ(l, lagrangian(f.p, branch, f.x.data(), f.duals, f.cons, rule));
  const double h = 1e-6;
  double max_err = 0.0, max_g = 0.0;
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < kNx; ++i) {
      auto xp = f.x, xm = f.x;
      xp[k](i) += h;
      xm[k](i) -= h;
      const double fd = (lagrangian(f.p, branch, xp.data(), f.duals, f.cons, rule) -
                         lagrangian(f.p, branch, xm.data(), f.duals, f.cons, rule)) / (2.0 * h);
      max_err = std::max(max_err, std::abs(fd - grad[k](i)));
      max_g = std::max(max_g, std::abs(grad[k](i)));
    }
  EXPECT_LT(max_err, 1e-5 * std::max(1.0, max_g)) << "max |∇L| = " << max_g;
}

TEST(Lagrangian, GradientMatchesFiniteDifferences) {
  for (int branch : {0, 2})
    for (bool accel : {false, true})
      for (PenaltyRule rule : {PenaltyRule::kPositive, PenaltyRule::kActiveOrDual}) check_gradient(branch, accel, rule);
}

TEST(Lagrangian, GradientMatchesFiniteDifferencesWithKeepInRows) {
  for (int branch : {0, 2})
    for (PenaltyRule rule : {PenaltyRule::kPositive, PenaltyRule::kActiveOrDual})
      check_gradient(branch, true, rule, false, 0.0, 0.0, true);
}

// The keep-in term by hand at one state: only the active rows count, w·g² each.
TEST(Lagrangian, KeepInRowsAddTheirSquaredExcess) {
  Fixture f(0, false);
  const double base = lagrangian(f.p, 0, f.x.data(), f.duals, f.cons, PenaltyRule::kPositive);
  add_keep_in(f, 0);
  const double with = lagrangian(f.p, 0, f.x.data(), f.duals, f.cons, PenaltyRule::kPositive);
  // Rows of even k are 0.3 m violated, odd ones 0.3 m inside: ⌈N/2⌉ active rows of 7·0.09.
  const int active = (f.p.horizon + 1) / 2;
  EXPECT_NEAR(with - base, active * 7.0 * 0.09, 1e-9);
}

TEST(Lagrangian, GradientMatchesFiniteDifferencesWithSpeedDependentRisk) {
  for (PenaltyRule rule : {PenaltyRule::kPositive, PenaltyRule::kActiveOrDual}) check_gradient(2, true, rule, true);
}

TEST(Lagrangian, GradientMatchesFiniteDifferencesWithACapsuleRobot) {
  // Half-lengths that put the nearest axis point inside the segment for some circles and at an
  // end for others (the fixture's circles lie 0.5–3 m from the path).
  for (double a : {0.3, 1.5})
    for (PenaltyRule rule : {PenaltyRule::kPositive, PenaltyRule::kActiveOrDual}) {
      check_gradient(0, false, rule, false, a);
      check_gradient(2, true, rule, true, a);
    }
}

// A robot planned at its rear axle: the segment sits `offset` ahead of the state point (the car's
// footprint centre half a wheelbase ahead), and a point robot offset ahead (a zero-length segment).
TEST(Lagrangian, GradientMatchesFiniteDifferencesWithTheSegmentAheadOfTheState) {
  for (const auto& [a, o] : {std::pair{0.4, 0.25}, std::pair{1.5, 0.25}, std::pair{0.0, 0.3}})
    for (PenaltyRule rule : {PenaltyRule::kPositive, PenaltyRule::kActiveOrDual}) {
      check_gradient(0, false, rule, false, a, o);
      check_gradient(2, true, rule, true, a, o);
    }
}

TEST(Lagrangian, GaussNewtonHessianIsSymmetricPositiveSemidefinite) {
  for (int variant = 0; variant < 4; ++variant) {
    const bool speed_risk = variant >= 1;
    Fixture f(2, true);
    if (speed_risk) make_speed_dependent(f.p, 2);
    if (variant == 2) make_capsule(f.p, 2, 0.4);
    if (variant == 3) make_capsule(f.p, 2, 0.4, 0.25);
    const int n = f.p.horizon;
    std::array<StageVec, kMaxHorizon> grad;
    std::array<StageMat, kMaxHorizon> d, e;
    linearize(f.p, 2, f.x.data(), f.duals, f.cons, PenaltyRule::kPositive, grad.data(), d.data(), e.data());
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(5 * n, 5 * n);
    for (int k = 0; k < n; ++k) {
      H.block<5, 5>(5 * k, 5 * k) = d[k];
      if (k > 0) {
        H.block<5, 5>(5 * k, 5 * (k - 1)) = e[k];
        H.block<5, 5>(5 * (k - 1), 5 * k) = e[k].transpose();
      }
    }
    for (int k = 0; k < n; ++k) EXPECT_LT((d[k] - d[k].transpose()).norm(), 1e-12);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(H);
    EXPECT_GT(es.eigenvalues().minCoeff(), -1e-9);
  }
}

// On the dynamics (H_kin = 0), with λ_kin = 0, no circle and every input limit inactive, the
// curvature that Gauss-Newton drops (Σ(λ + 2ρh)·∇²h) vanishes, so the assembled blocks must equal
// the exact Hessian of L_z, here by central differences of the gradient: checks the written-out
// 2ρ_kin·JᵀJ entries of H_kin, the cost terms and the consensus diagonal.
TEST(Lagrangian, GaussNewtonBlocksEqualTheHessianOnTheDynamics) {
  ProblemSpec p = testing::straight_run();
  p.penalties.rho_kin = 3.0;
  p.limits.v_max = 10.0;
  p.limits.kappa_max = 10.0;
  p.limits.a_max = 0.0;
  const int n = p.horizon;
  std::array<StageVec, kMaxHorizon> x, target;
  State s = p.s0;
  for (int k = 0; k < n; ++k) {
    const Input u(1.2 + 0.05 * k, 0.3 * std::sin(0.4 * k));  // turning: cos θ, sin θ vary
    s = unicycle_step(s, u, p.dt);
    x[k] << u, s;
    target[k] = x[k] + StageVec::Constant(0.05);
  }
  BranchDuals duals;
  duals.set_zero();
  ConsensusTerm cons;
  cons.target = target.data();
  cons.n_steps = 4;
  cons.rho = 0.7;
  cons.mask = consensus_mask(p);
  std::array<StageVec, kMaxHorizon> grad, gp, gm;
  std::array<StageMat, kMaxHorizon> d, e;
  linearize(p, 0, x.data(), duals, cons, PenaltyRule::kPositive, grad.data(), d.data(), e.data());
  const double h = 1e-6;
  double max_err = 0.0, max_h = 0.0;
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < kNx; ++i) {
      auto xp = x, xm = x;
      xp[k](i) += h;
      xm[k](i) -= h;
      gradient(p, 0, xp.data(), duals, cons, PenaltyRule::kPositive, gp.data());
      gradient(p, 0, xm.data(), duals, cons, PenaltyRule::kPositive, gm.data());
      // Column (k, i) of the Hessian: rows of stages k−1, k, k+1 (zero elsewhere).
      for (int r = 0; r < n; ++r)
        for (int c = 0; c < kNx; ++c) {
          const double fd = (gp[r](c) - gm[r](c)) / (2.0 * h);
          double gn = 0.0;
          if (r == k) gn = d[k](c, i);
          else if (r == k + 1) gn = e[k + 1](c, i);
          else if (r + 1 == k) gn = e[k](i, c);
          max_err = std::max(max_err, std::abs(fd - gn));
          max_h = std::max(max_h, std::abs(gn));
        }
    }
  EXPECT_LT(max_err, 1e-5 * max_h) << "max |H| = " << max_h;
}

// The multiplier update reports the feasibility of its point: the same values feasibility()
// computes (the solver reads them instead of a second pass), off the dynamics and inside circles.
TEST(Lagrangian, MultiplierUpdateReportsTheFeasibilityOfItsPoint) {
  for (int branch : {0, 2}) {
    Fixture f(branch, true);
    const Feasibility want = feasibility(f.p, branch, f.x.data());
    ASSERT_GT(want.kin, 0.0);
    const Feasibility got = update_constraint_duals(f.p, branch, f.x.data(), f.duals);
    EXPECT_EQ(got.kin, want.kin);
    EXPECT_EQ(got.circle, want.circle);
    EXPECT_EQ(got.input, want.input);
  }
}

// The exact unicycle roll-out of a constant input from p.s0, as stage vectors.
std::array<StageVec, kMaxHorizon> exact_rollout(const ProblemSpec& p, const Input& u) {
  std::array<StageVec, kMaxHorizon> x;
  State s = p.s0;
  for (int k = 0; k < p.horizon; ++k) {
    s = unicycle_step(s, u, p.dt);
    x[k] << u, s;
  }
  return x;
}

TEST(Lagrangian, FeasibilityOfAnExactRollOut) {
  ProblemSpec p = testing::straight_run();
  const std::array<StageVec, kMaxHorizon> x = exact_rollout(p, Input(1.0, 0.1));
  const Feasibility f = feasibility(p, 0, x.data());
  EXPECT_LT(f.kin, 1e-12);
  EXPECT_EQ(f.circle, 0.0);
  EXPECT_LE(f.input, 0.0);
  // A circle over the path is reported with its penetration depth, metres.
  ASSERT_TRUE(p.branches[0].add_obstacle({{x[3](kIpx), x[3](kIpy) + 0.2}, {0.0, 0.0}, 0.5}).ok());
  EXPECT_NEAR(feasibility(p, 0, x.data()).circle, 0.3, 1e-12);
}

TEST(Lagrangian, FeasibilityOfASpeedDependentCircle) {
  ProblemSpec p = testing::straight_run();
  std::array<StageVec, kMaxHorizon> x = exact_rollout(p, Input(1.0, 0.0));
  // 0.7 m beside s(4) (stage 3), radius 0.5 + 0.3·v + 0.1·v² = 0.9 at v = 1 m/s: 0.2 m inside.
  ASSERT_TRUE(p.branches[0].add_speed_risk({x[3](kIpx), x[3](kIpy) + 0.7}, 0.5, 0.3, 0.1).ok());
  EXPECT_NEAR(feasibility(p, 0, x.data()).circle, 0.2, 1e-12);
  // At half the speed everywhere (positions unchanged): 0.5 + 0.15 + 0.025 = 0.675 < 0.7.
  for (int k = 0; k < p.horizon; ++k) x[k](kIv) = 0.5;
  EXPECT_LE(feasibility(p, 0, x.data()).circle, 0.0);
}

TEST(Lagrangian, FeasibilityOfACapsuleRobot) {
  // One step: s(1) = (0.25, 0) heading +x. A circle of radius r centred at (1.15, 0.6): the state
  // point is √(0.9² + 0.6²) = 1.0817 m from its centre, an axis of half-length 0.4 reaches to
  // √(0.5² + 0.6²) = 0.7810 m, one of half-length 1.2 passes 0.6 m beside it. feasibility()
  // reports the penetration r − distance when positive.
  ProblemSpec p = testing::straight_run();
  p.horizon = 1;
  const std::array<StageVec, kMaxHorizon> x = exact_rollout(p, Input(1.0, 0.0));
  ASSERT_NEAR(x[0](kIpx), 0.25, 1e-15);
  const std::array<std::pair<double, double>, 3> cases = {
      {{0.0, std::hypot(0.9, 0.6)}, {0.4, std::hypot(0.5, 0.6)}, {1.2, 0.6}}};
  for (const auto& [a, dist] : cases) {
    for (double r : {0.5, dist + 0.05}) {
      ProblemSpec q = p;
      MovingCircle circle;
      circle.c0 = {1.15, 0.6};
      circle.r = r;
      circle.body_half_length = a;
      ASSERT_TRUE(q.branches[0].add_obstacle(circle).ok());
      EXPECT_NEAR(feasibility(q, 0, x.data()).circle, std::max(0.0, r - dist), 1e-12) << "a = " << a << ", r = " << r;
    }
  }
  // Turned to face +y: s(1) = (0, 0.25), the axis runs from y = −0.95 to y = 1.45 along x = 0; a
  // circle of radius 1 at (0.9, 1.45) is 0.9 m from the axis end, so 0.1 m inside.
  ProblemSpec q = p;
  q.s0(2) = M_PI / 2;
  const std::array<StageVec, kMaxHorizon> y = exact_rollout(q, Input(1.0, 0.0));
  MovingCircle circle;
  circle.c0 = {0.9, 1.45};
  circle.r = 1.0;
  circle.body_half_length = 1.2;
  ASSERT_TRUE(q.branches[0].add_obstacle(circle).ok());
  EXPECT_NEAR(feasibility(q, 0, y.data()).circle, 0.1, 1e-12);
}

TEST(Lagrangian, FeasibilityOfASegmentAheadOfTheState) {
  // s(1) = (0.25, 0) heading +x, a segment of half-length 0.4 whose midpoint is 0.25 ahead of the
  // state (a car planned at its rear axle): it runs from x = 0.1 to x = 0.9. A circle at
  // (1.15, 0.6) is √(0.25² + 0.6²) = 0.65 m from its front end (0.7810 m from the centred
  // segment's); at (−0.1, 0.5), behind, √(0.2² + 0.5²) = 0.5385 m from its rear end (0.5 m beside
  // the centred one, which reaches back to x = −0.15). A radius of 0.7 is 0.05 m into the first.
  ProblemSpec p = testing::straight_run();
  p.horizon = 1;
  const std::array<StageVec, kMaxHorizon> x = exact_rollout(p, Input(1.0, 0.0));
  struct Case {
    Eigen::Vector2d c;
    double offset, dist;
  };
  for (const Case& k : {Case{{1.15, 0.6}, 0.25, std::hypot(0.25, 0.6)}, Case{{1.15, 0.6}, 0.0, std::hypot(0.5, 0.6)},
                        Case{{-0.1, 0.5}, 0.25, std::hypot(0.2, 0.5)}, Case{{-0.1, 0.5}, 0.0, 0.5}})
    for (double r : {0.3, k.dist + 0.05}) {
      ProblemSpec q = p;
      MovingCircle circle;
      circle.c0 = k.c;
      circle.r = r;
      circle.body_half_length = 0.4;
      circle.body_offset = k.offset;
      ASSERT_TRUE(q.branches[0].add_obstacle(circle).ok());
      EXPECT_NEAR(feasibility(q, 0, x.data()).circle, std::max(0.0, r - k.dist), 1e-12)
          << k.c.transpose() << " offset " << k.offset << " r " << r;
    }
  // A non-finite offset is refused by validation.
  ProblemSpec bad = p;
  MovingCircle circle;
  circle.r = 0.5;
  circle.c0 = {3.0, 0.0};
  circle.body_offset = std::nan("");
  ASSERT_TRUE(bad.branches[0].add_obstacle(circle).ok());
  EXPECT_FALSE(bad.validate().ok());
}

}  // namespace
}  // namespace occnav::solver
