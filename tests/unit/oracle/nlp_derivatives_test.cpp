// Exact derivatives of the stacked CMPC NLP (ipopt_oracle.hpp) against central finite differences:
// the objective gradient, every constraint row's Jacobian, the objective's Hessian and every row's
// Hessian (the unicycle's cos/sin curvature and the circles' −2I included), for a point robot and
// a capsule one. Also the triplet
// structure Ipopt relies on: lower triangle, no duplicates, and rows/bounds as documented.
#include "support/ipopt_oracle.hpp"
#include "support/problem_io.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace occnav::oracle {
namespace {

using Dense = std::vector<std::vector<double>>;

// Two branches, N = 6, a moving obstacle and a static one in both, risk circles in branch 1,
// consensus on states and inputs over 3 stages, acceleration rows on. With `capsule` > 0 every
// circle keeps out a robot axis segment of that half-length (MovingCircle::body_half_length),
// its midpoint `offset` ahead of the state point (body_offset: a car planned at its rear axle);
// with `speed` the risk circles are braking regions, their radius growing with the speed driven
// into the state (MovingCircle::speed_gain, speed_gain2).
solver::ProblemSpec small_problem(double capsule = 0.0, double offset = 0.0, bool speed = false) {
  solver::ProblemSpec p;
  p.horizon = 6;
  p.dt = 0.25;
  p.n_consensus = 3;
  p.consensus_on_inputs = true;
  p.s0 = {0.3, -0.2, 0.15};
  p.u_prev = {1.2, 0.1};
  p.limits.a_max = 2.0;
  p.n_branches = 2;
  for (int z = 0; z < 2; ++z) {
    solver::BranchSpec& b = p.branches[z];
    b.guidance = {3.5, 0.4 * z};
    solver::demand_ok(b.add_obstacle({{2.0, 0.5}, {0.0, -0.6}, 0.9}));
    solver::demand_ok(b.add_obstacle({{1.5, -1.4}, {0.0, 0.0}, 0.7}));
    if (z == 1) {
      solver::demand_ok(b.add_risk({2.5, 1.2}, 0.8));
      solver::demand_ok(b.add_risk({1.0, 1.0}, 0.5));
    }
    b.consensus_weight = z == 0 ? 0.3 : 0.7;
    for (int j = 0; j < b.n_circles(); ++j) {
      b.circles[j].body_half_length = capsule;
      b.circles[j].body_offset = offset;
      if (speed && j >= b.n_obstacles) {
        b.circles[j].speed_gain = 0.35;
        b.circles[j].speed_gain2 = 0.125;
      }
    }
  }
  return p;
}

// The capsule half-length of each derivative test: the paper's point robot, and an axis long
// enough that the nearest axis point is inside the segment for some rows and at an end for others.
// (half-length, offset, braking regions): the paper's point robot, a centred axis, one a quarter
// metre ahead of the state point, and that one against speed-dependent risk circles.
struct Body {
  double capsule, offset;
  bool speed;
};
constexpr Body kCapsules[] = {{0.0, 0.0, false}, {0.6, 0.0, false}, {0.6, 0.25, false}, {0.6, 0.25, true}};

// A generic point near the cold start (inputs and states perturbed, so no term vanishes).
std::vector<double> test_point(const CmpcNlp& nlp, unsigned seed) {
  std::vector<double> x = nlp.cold_start();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (double& xi : x) xi += u(rng);
  return x;
}

Dense dense_hessian(const CmpcNlp& nlp, const std::vector<double>& x, double obj_factor, const std::vector<double>& lam) {
  const int n = nlp.n_variables();
  std::vector<double> vals(nlp.nnz_hessian());
  nlp.hessian_values(x.data(), obj_factor, lam.data(), vals.data());
  Dense h(n, std::vector<double>(n, 0.0));
  for (int i = 0; i < nlp.nnz_hessian(); ++i) {
    const int r = nlp.hessian_rows()[i], c = nlp.hessian_cols()[i];
    h[r][c] += vals[i];
    if (r != c) h[c][r] += vals[i];
  }
  return h;
}

Dense dense_jacobian(const CmpcNlp& nlp, const std::vector<double>& x) {
  std::vector<double> vals(nlp.nnz_jacobian());
  nlp.jacobian_values(x.data(), vals.data());
  Dense j(nlp.n_constraints(), std::vector<double>(nlp.n_variables(), 0.0));
  for (int i = 0; i < nlp.nnz_jacobian(); ++i) j[nlp.jacobian_rows()[i]][nlp.jacobian_cols()[i]] += vals[i];
  return j;
}

constexpr double kStep = 1e-6;

TEST(CmpcNlp, ObjectiveGradientMatchesFiniteDifferences) {
  const CmpcNlp nlp(small_problem());
  for (unsigned seed : {1u, 2u, 3u}) {
    std::vector<double> x = test_point(nlp, seed);
    std::vector<double> grad(nlp.n_variables());
    nlp.objective_gradient(x.data(), grad.data());
    for (int i = 0; i < nlp.n_variables(); ++i) {
      std::vector<double> xp = x, xm = x;
      xp[i] += kStep;
      xm[i] -= kStep;
      const double fd = (nlp.objective(xp.data()) - nlp.objective(xm.data())) / (2 * kStep);
      EXPECT_NEAR(grad[i], fd, 1e-5 * std::max(1.0, std::abs(fd))) << "variable " << i;
    }
  }
}

TEST(CmpcNlp, ObjectiveIsTheWeightedBranchCost) {
  const CmpcNlp nlp(small_problem());
  const std::vector<double> x = test_point(nlp, 4);
  EXPECT_NEAR(nlp.objective(x.data()), 0.3 * nlp.branch_cost(0, x.data()) + 0.7 * nlp.branch_cost(1, x.data()), 1e-12);
}

TEST(CmpcNlp, ConstraintJacobianMatchesFiniteDifferences) {
  for (const auto& [capsule, offset, speed] : kCapsules) {
  const CmpcNlp nlp(small_problem(capsule, offset, speed));
  const int n = nlp.n_variables(), m = nlp.n_constraints();
  for (unsigned seed : {5u, 6u}) {
    const std::vector<double> x = test_point(nlp, seed);
    const Dense jac = dense_jacobian(nlp, x);
    for (int i = 0; i < n; ++i) {
      std::vector<double> xp = x, xm = x, gp(m), gm(m);
      xp[i] += kStep;
      xm[i] -= kStep;
      nlp.constraints(xp.data(), gp.data());
      nlp.constraints(xm.data(), gm.data());
      for (int r = 0; r < m; ++r) {
        const double fd = (gp[r] - gm[r]) / (2 * kStep);
        EXPECT_NEAR(jac[r][i], fd, 1e-6 * std::max(1.0, std::abs(fd))) << "row " << r << " variable " << i;
      }
    }
  }
  }
}

// ∇²(objective) and ∇²(row r) one at a time: obj_factor/λ picks the term, the finite difference
// is taken on the exact gradient (objective) or the exact Jacobian row (constraints).
TEST(CmpcNlp, LagrangianHessianMatchesFiniteDifferencesTermByTerm) {
  for (const auto& [capsule, offset, speed] : kCapsules) {
  SCOPED_TRACE("capsule half-length " + std::to_string(capsule) + ", offset " + std::to_string(offset) +
               (speed ? ", braking regions" : ""));
  const CmpcNlp nlp(small_problem(capsule, offset, speed));
  const int n = nlp.n_variables(), m = nlp.n_constraints();
  const std::vector<double> x = test_point(nlp, 7);
  if (capsule > 0.0) {
    // Both cases of the nearest axis point occur at this point: inside the segment and at an end.
    int inside = 0, at_end = 0;
    for (int r = 0; r < m; ++r) {
      if (nlp.row(r).kind != CmpcNlp::RowKind::kCircle) continue;
      const int z = nlp.row(r).branch, k = nlp.row(r).stage;
      const solver::MovingCircle& c = nlp.problem().branches[z].circles[nlp.row(r).component];
      const double th = x[nlp.index(z, k, solver::kItheta)];
      double sigma = 0.0;
      c.body_point({x[nlp.index(z, k, solver::kIpx)], x[nlp.index(z, k, solver::kIpy)]}, std::cos(th), std::sin(th),
                   c.centre_at(k + 1, nlp.problem().dt), &sigma);
      (sigma > offset - capsule && sigma < offset + capsule ? inside : at_end) += 1;
    }
    EXPECT_GT(inside, 0);
    EXPECT_GT(at_end, 0);
  }

  // Objective
  {
    const Dense h = dense_hessian(nlp, x, 1.0, std::vector<double>(m, 0.0));
    for (int i = 0; i < n; ++i) {
      std::vector<double> xp = x, xm = x, gp(n), gm(n);
      xp[i] += kStep;
      xm[i] -= kStep;
      nlp.objective_gradient(xp.data(), gp.data());
      nlp.objective_gradient(xm.data(), gm.data());
      for (int j = 0; j < n; ++j) EXPECT_NEAR(h[j][i], (gp[j] - gm[j]) / (2 * kStep), 1e-4) << j << "," << i;
    }
  }
  // Each constraint row
  std::vector<Dense> jp(n), jm(n);
  for (int i = 0; i < n; ++i) {
    std::vector<double> xp = x, xm = x;
    xp[i] += kStep;
    xm[i] -= kStep;
    jp[i] = dense_jacobian(nlp, xp);
    jm[i] = dense_jacobian(nlp, xm);
  }
  int curved_rows = 0;
  for (int r = 0; r < m; ++r) {
    std::vector<double> lam(m, 0.0);
    lam[r] = 1.0;
    const Dense h = dense_hessian(nlp, x, 0.0, lam);
    bool any = false;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const double fd = (jp[i][r][j] - jm[i][r][j]) / (2 * kStep);
        EXPECT_NEAR(h[j][i], fd, 1e-5) << "row " << r << " entry " << j << "," << i;
        any = any || std::abs(fd) > 1e-3;
      }
    curved_rows += any ? 1 : 0;
  }
  // Rows with curvature: x/y kinematics at stages 1..N−1 (2·5 per branch) and every circle row.
  const solver::ProblemSpec& p = nlp.problem();
  const int circles = p.horizon * (p.branches[0].n_circles() + p.branches[1].n_circles());
  EXPECT_EQ(curved_rows, 2 * 2 * (p.horizon - 1) + circles);
  }
}

TEST(CmpcNlp, HessianIsLowerTriangleWithoutDuplicates) {
  const CmpcNlp nlp(small_problem(0.6));
  std::set<std::pair<int, int>> seen;
  for (int i = 0; i < nlp.nnz_hessian(); ++i) {
    const int r = nlp.hessian_rows()[i], c = nlp.hessian_cols()[i];
    EXPECT_GE(r, c);
    EXPECT_TRUE(seen.insert({r, c}).second) << "duplicate " << r << "," << c;
  }
  std::set<std::pair<int, int>> jac;
  for (int i = 0; i < nlp.nnz_jacobian(); ++i)
    EXPECT_TRUE(jac.insert({nlp.jacobian_rows()[i], nlp.jacobian_cols()[i]}).second);
}

TEST(CmpcNlp, RowsAndBoundsAsDocumented) {
  const solver::ProblemSpec p = small_problem();
  const CmpcNlp nlp(p);
  // Per branch and stage: 3 kinematic + circles + 2 curvature + 1 accel; then consensus rows for
  // branch 1 on N_c stages × 5 components (inputs included).
  const int per_stage0 = 3 + 2 + 2 + 1, per_stage1 = 3 + 4 + 2 + 1;
  EXPECT_EQ(nlp.n_constraints(), p.horizon * (per_stage0 + per_stage1) + 3 * 5);
  EXPECT_EQ(nlp.n_variables(), 2 * p.horizon * 5);
  std::vector<double> xl(nlp.n_variables()), xu(nlp.n_variables()), gl(nlp.n_constraints()), gu(nlp.n_constraints());
  nlp.bounds(xl.data(), xu.data(), gl.data(), gu.data());
  EXPECT_EQ(xl[nlp.index(1, 2, solver::kIv)], p.limits.v_min);
  EXPECT_EQ(xu[nlp.index(1, 2, solver::kIv)], p.limits.v_max);
  EXPECT_LE(xl[nlp.index(1, 2, solver::kIw)], -CmpcNlp::kInfinity);
  for (int r = 0; r < nlp.n_constraints(); ++r) {
    switch (nlp.row(r).kind) {
      case CmpcNlp::RowKind::kKinematics:
      case CmpcNlp::RowKind::kConsensus: EXPECT_EQ(gl[r], 0.0); EXPECT_EQ(gu[r], 0.0); break;
      case CmpcNlp::RowKind::kCircle:
      case CmpcNlp::RowKind::kCurvature: EXPECT_EQ(gu[r], 0.0); EXPECT_LE(gl[r], -CmpcNlp::kInfinity); break;
      case CmpcNlp::RowKind::kAccel: EXPECT_NEAR(gu[r], p.limits.a_max * p.dt, 1e-15); EXPECT_NEAR(gl[r], -gu[r], 1e-15); break;
    }
  }
}

// The cold start is occnav's: the rolled-out constant input is kinematically exact and agrees
// with ConsensusSolver's first iterate inputs.
TEST(CmpcNlp, ColdStartIsAFeasibleRollOut) {
  solver::ProblemSpec p = small_problem();
  p.u_prev = {3.0, 9.0};  // clamped to v_max and κ·v_max
  const CmpcNlp nlp(p);
  const std::vector<double> x = nlp.cold_start();
  std::vector<double> g(nlp.n_constraints());
  nlp.constraints(x.data(), g.data());
  for (int r = 0; r < nlp.n_constraints(); ++r) {
    if (nlp.row(r).kind == CmpcNlp::RowKind::kKinematics || nlp.row(r).kind == CmpcNlp::RowKind::kConsensus) {
      EXPECT_NEAR(g[r], 0.0, 1e-12);
    }
  }
  EXPECT_EQ(x[nlp.index(0, 0, solver::kIv)], p.limits.v_max);
  EXPECT_NEAR(x[nlp.index(0, 0, solver::kIw)], p.limits.kappa_max * p.limits.v_max, 1e-12);
}

}  // namespace
}  // namespace occnav::oracle
