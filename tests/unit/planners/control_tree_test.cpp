// The control-tree baseline: branch set and probabilities, the shared trunk, belief resolution from
// visibility, and the braking fallback.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numeric>

#include "occnav/planners/control_tree.hpp"
#include "support/scene_builder.hpp"

namespace occnav {
namespace {

Scenario road() { return test::straight_road("control-tree-test", 30.0); }

VisibleObstacle block(int id, Vec2 c) { return test::visible_block(id, c); }

Observation observe(const Scenario& s, int step, Pose pose, double v, std::vector<VisibleObstacle> obstacles) {
  return test::observe(s, step, 11, pose, v, 0.0, std::move(obstacles));
}

ParamSet defaults() { return ParamSet(control_tree_params()); }

double sum_of(const std::vector<PlannedTrajectory>& bs) {
  double s = 0.0;
  for (const auto& b : bs) s += b.probability;
  return s;
}

TEST(ControlTreeBranches, ProductOfClampedBeliefsRenormalised) {
  std::vector<double> p;
  std::vector<unsigned> m;
  control_tree_branches({}, 0.1, 0.9, 0.01, p, m);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_DOUBLE_EQ(p[0], 1.0);

  control_tree_branches({0.25}, 0.1, 0.9, 0.01, p, m);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_DOUBLE_EQ(p[0], 0.75);  // mask 0: absent
  EXPECT_DOUBLE_EQ(p[1], 0.25);
  EXPECT_EQ(m[1], 1u);

  control_tree_branches({0.25, 0.25}, 0.1, 0.9, 0.01, p, m);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_NEAR(p[0], 0.5625, 1e-12);
  EXPECT_NEAR(p[1], 0.1875, 1e-12);
  EXPECT_NEAR(p[2], 0.1875, 1e-12);
  EXPECT_NEAR(p[3], 0.0625, 1e-12);
  EXPECT_NEAR(std::accumulate(p.begin(), p.end(), 0.0), 1.0, 1e-12);

  // Clamping: a belief of 0.02 counts as 0.1.
  control_tree_branches({0.02}, 0.1, 0.9, 0.01, p, m);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_NEAR(p[1], 0.1, 1e-12);

  // Dropping: three beliefs of 0.1 give 0.001 (all present) and 0.009 (two present), dropped;
  // the four kept branches are renormalised.
  control_tree_branches({0.1, 0.1, 0.1}, 0.1, 0.9, 0.01, p, m);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(m[0], 0u);
  EXPECT_EQ(m[1], 1u);
  EXPECT_EQ(m[2], 2u);
  EXPECT_EQ(m[3], 4u);
  EXPECT_NEAR(p[0], 0.729 / 0.972, 1e-12);
  EXPECT_NEAR(std::accumulate(p.begin(), p.end(), 0.0), 1.0, 1e-12);
}

TEST(ControlTreePlanner, BranchCountFollowsTheOccludedRegions) {
  const Scenario s = road();
  const std::vector<std::vector<VisibleObstacle>> scenes = {
      {},                                                 // 0 occluded regions
      {block(0, {8.0, 2.0})},                             // 1
      {block(0, {8.0, 2.0}), block(1, {10.0, -2.2})},     // 2
      {block(0, {8.0, 2.0}), block(1, {10.0, -2.2}), block(2, {11.0, 3.0})},  // 3, two used
  };
  const std::size_t expected[] = {1, 2, 4, 4};
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    SCOPED_TRACE("scene " + std::to_string(i));
    ControlTreePlanner planner(defaults());
    planner.reset(1);
    const Plan& plan = planner.plan(observe(s, 0, s.robot.start, 1.5, scenes[i]));
    ASSERT_EQ(plan.branches.size(), expected[i]);
    EXPECT_NEAR(sum_of(plan.branches), 1.0, 1e-12);
    EXPECT_EQ(plan.consensus_steps, expected[i] > 1 ? 4 : 0);
    const std::size_t n_hyp = i < 2 ? i : 2;
    EXPECT_EQ(planner.active_hypotheses().size(), n_hyp);
    EXPECT_EQ(plan.occluded_regions.size(), n_hyp);
    if (n_hyp == 0) {
      EXPECT_EQ(plan.branches[0].label, "no hidden obstacle");
      EXPECT_DOUBLE_EQ(plan.branches[0].probability, 1.0);
      EXPECT_TRUE(plan.risk_regions.empty());
    } else if (n_hyp == 1) {
      EXPECT_EQ(plan.branches[0].label, "R0 absent");
      EXPECT_EQ(plan.branches[1].label, "R0 present");
      EXPECT_NEAR(plan.branches[0].probability, 0.75, 1e-12);
      ASSERT_EQ(plan.risk_regions.size(), 1u);
      EXPECT_EQ(plan.risk_regions[0].branch, 1);
    } else {
      EXPECT_EQ(plan.branches[3].label, "R0 present, R1 present");
      EXPECT_EQ(plan.branches[1].label, "R0 present, R1 absent");
      EXPECT_NEAR(plan.branches[0].probability, 0.5625, 1e-12);
      EXPECT_NEAR(plan.branches[3].probability, 0.0625, 1e-12);
      EXPECT_EQ(plan.risk_regions.size(), 4u);  // one each in branches 1 and 2, two in branch 3
    }
    // Each hypothesis sits hidden in its occluder's shadow, at the default obstacle size.
    const Observation obs = observe(s, 0, s.robot.start, 1.5, scenes[i]);
    for (int idx : planner.active_hypotheses()) {
      const auto& h = planner.hypotheses()[idx];
      EXPECT_NEAR(h.circle.r, 0.5 * std::hypot(1.5, 1.5), 1e-12);
      EXPECT_FALSE(is_point_visible(obs.pose, obs.sensor, obs.obstacles, h.circle.c));
      const auto& occ = obs.obstacles[h.occluder_id].box;
      EXPECT_TRUE(point_in_occluded_region(make_occluded_region(obs.pose, occ.bounding_circle()), h.circle.c));
      // On the side of the occluder facing the path: nearer the path than the occluder's centre.
      EXPECT_LT(std::abs(h.circle.c.y), std::abs(occ.c.y));
    }
  }
}

TEST(ControlTreePlanner, TrunkIsSharedByEveryBranch) {
  const Scenario s = road();
  ControlTreePlanner planner(defaults());
  planner.reset(1);
  const std::vector<VisibleObstacle> scene = {block(0, {8.0, 2.5}), block(1, {11.0, -2.8})};
  // A few steps so the warm start is exercised too.
  Pose pose = s.robot.start;
  double v = 1.5;
  for (int step = 0; step < 4; ++step) {
    SCOPED_TRACE("step " + std::to_string(step));
    const Plan& plan = planner.plan(observe(s, step, pose, v, scene));
    ASSERT_EQ(plan.branches.size(), 4u);
    const solver::SolveReport& rep = planner.solver().report();
    ASSERT_NE(plan.status, PlanStatus::kFallback);
    // Every branch is within the primal residual of the consensus trunk, so two branches are
    // within twice it; the residual itself passed the original's stopping test.
    const double tol = 2.0 * rep.primal_residual + 1e-9;
    for (int k = 1; k <= plan.consensus_steps; ++k)
      for (std::size_t a = 1; a < plan.branches.size(); ++a) {
        const Pose& sa = plan.branches[a].states[k];
        const Pose& s0 = plan.branches[0].states[k];
        const double d = std::hypot(norm(sa.p - s0.p), wrap_angle(sa.theta - s0.theta));
        EXPECT_LE(d, tol) << "k = " << k << ", branch " << a;
        EXPECT_LE(d, 0.1) << "k = " << k << ", branch " << a;
      }
    // After the trunk, the branches are free to differ: the present branches avoid their block.
    pose.p += unit(pose.theta) * (plan.v_cmd * 0.1);
    pose.theta += plan.omega_cmd * 0.1;
    v = plan.v_cmd;
  }
}

TEST(ControlTreePlanner, HypothesisResolvesAbsentWhenItsLocationIsSeen) {
  const Scenario s = road();
  ControlTreePlanner planner(defaults());
  planner.reset(1);
  const std::vector<VisibleObstacle> scene = {block(0, {6.0, 1.6})};
  planner.plan(observe(s, 0, s.robot.start, 1.5, scene));
  ASSERT_EQ(planner.hypotheses().size(), 1u);
  const HiddenObstacleHypothesis h0 = planner.hypotheses()[0];
  EXPECT_EQ(h0.state, HiddenObstacleHypothesis::State::kOpen);
  EXPECT_EQ(h0.occluder_id, 0);

  // Same pose: still hidden, still two branches.
  EXPECT_EQ(planner.plan(observe(s, 1, s.robot.start, 1.5, scene)).branches.size(), 2u);
  EXPECT_EQ(planner.hypotheses()[0].state, HiddenObstacleHypothesis::State::kOpen);

  // Robot moved below and past the occluder's edge: the hypothesis location is in plain view.
  const Pose moved{{4.0, -1.0}, 0.0};
  ASSERT_TRUE(is_point_visible(moved, s.sensor, scene, h0.circle.c));
  const Plan& plan = planner.plan(observe(s, 2, moved, 1.5, scene));
  ASSERT_EQ(planner.hypotheses().size(), 1u);  // resolved once, not re-placed (rehypothesise off)
  EXPECT_EQ(planner.hypotheses()[0].state, HiddenObstacleHypothesis::State::kAbsent);
  EXPECT_EQ(planner.hypotheses()[0].resolved_step, 2);
  EXPECT_EQ(plan.branches.size(), 1u);
  EXPECT_TRUE(plan.risk_regions.empty());
}

TEST(ControlTreePlanner, HypothesisIsConfirmedByAVisibleObstacleThere) {
  const Scenario s = road();
  ControlTreePlanner planner(defaults());
  planner.reset(1);
  std::vector<VisibleObstacle> scene = {block(0, {6.0, 1.6})};
  planner.plan(observe(s, 0, s.robot.start, 1.5, scene));
  ASSERT_EQ(planner.hypotheses().size(), 1u);
  const Vec2 where = planner.hypotheses()[0].circle.c;

  // The hidden block was really there, and is now seen: an ordinary visible obstacle.
  scene.push_back(block(7, where));
  const Plan& plan = planner.plan(observe(s, 1, {{4.0, -1.0}, 0.0}, 1.5, scene));
  EXPECT_EQ(planner.hypotheses()[0].state, HiddenObstacleHypothesis::State::kConfirmed);
  EXPECT_EQ(planner.hypotheses()[0].confirmed_by, 7);
  for (int idx : planner.active_hypotheses()) EXPECT_NE(idx, 0);
  // Its own circle is in every branch's constraints (visible obstacles are common to all).
  const auto& p = planner.solver().problem();
  for (int b = 0; b < p.n_branches; ++b) {
    bool found = false;
    for (int c = 0; c < p.branches[b].n_obstacles; ++c)
      found = found || (p.branches[b].circles[c].c0 - Eigen::Vector2d(where.x, where.y)).norm() < 1e-12;
    EXPECT_TRUE(found) << "branch " << b;
  }
  EXPECT_NE(plan.status, PlanStatus::kOpenLoop);
}

TEST(ControlTreePlanner, RehypothesiseReplacesAnAbsentHypothesis) {
  const Scenario s = road();
  ParamSet params = defaults();
  params.set("rehypothesise", ParamValue(1.0));
  ControlTreePlanner planner(std::move(params));
  planner.reset(1);
  const std::vector<VisibleObstacle> scene = {block(0, {6.0, 1.6})};
  planner.plan(observe(s, 0, s.robot.start, 1.5, scene));
  const Pose moved{{4.0, -1.0}, 0.0};
  planner.plan(observe(s, 1, moved, 1.5, scene));
  ASSERT_EQ(planner.hypotheses()[0].state, HiddenObstacleHypothesis::State::kAbsent);
  const Plan& plan = planner.plan(observe(s, 2, moved, 1.5, scene));
  ASSERT_EQ(planner.hypotheses().size(), 2u);
  EXPECT_EQ(planner.hypotheses()[1].state, HiddenObstacleHypothesis::State::kOpen);
  EXPECT_EQ(plan.branches.size(), 2u);
}

TEST(ControlTreePlanner, SolverFailureBrakesAtMaximumDeceleration) {
  const Scenario s = road();
  ControlTreePlanner planner(defaults());
  planner.reset(1);
  planner.fault_injection().kind = solver::FaultInjection::Kind::kNaN;
  planner.fault_injection().at_call = 0;
  Observation obs = observe(s, 0, s.robot.start, 1.5, {block(0, {8.0, 2.0})});
  const Plan& plan = planner.plan(obs);
  EXPECT_EQ(plan.status, PlanStatus::kFallback);
  EXPECT_TRUE(plan.telemetry.fallback);
  EXPECT_NEAR(plan.v_cmd, 1.5 - s.robot.max_decel * obs.control_period, 1e-12);
  EXPECT_EQ(planner.fallback_count(), 1);
  // The next call is not broken.
  obs.step = 1;
  EXPECT_NE(planner.plan(obs).status, PlanStatus::kFallback);
  EXPECT_EQ(planner.fallback_count(), 1);
}

TEST(ControlTreePlanner, NonFiniteObstacleIsAFallbackNotAnException) {
  // A NaN velocity makes the solver refuse the problem (SolveStatus::kBadInput): the car brakes,
  // the fallback is counted once, and the next good observation plans normally.
  const Scenario s = road();
  ControlTreePlanner planner(defaults());
  planner.reset(1);
  VisibleObstacle bad = block(0, {8.0, 2.0});
  bad.velocity = {0.0, std::numeric_limits<double>::quiet_NaN()};
  Observation obs = observe(s, 0, s.robot.start, 1.5, {bad});
  const Plan* plan = nullptr;
  ASSERT_NO_THROW(plan = &planner.plan(obs));
  EXPECT_EQ(plan->status, PlanStatus::kFallback);
  EXPECT_NEAR(plan->v_cmd, 1.5 - s.robot.max_decel * obs.control_period, 1e-12);
  EXPECT_EQ(planner.fallback_count(), 1);
  EXPECT_EQ(planner.solver().report().status, solver::SolveStatus::kBadInput);
  EXPECT_EQ(planner.solver().report().input.path(), "branches[0].circles[0].vel[1]");
  obs = observe(s, 1, s.robot.start, 1.5, {block(0, {8.0, 2.0})});
  EXPECT_NE(planner.plan(obs).status, PlanStatus::kFallback);
  EXPECT_EQ(planner.fallback_count(), 1);
}

TEST(ControlTreePlanner, DeclaresTheOriginalsDefaults) {
  const ParamSet p = defaults();
  EXPECT_EQ(p.integer("trunk_steps"), 4);
  EXPECT_EQ(p.integer("horizon_steps"), 24);
  EXPECT_DOUBLE_EQ(p.number("p_present"), 0.25);
  EXPECT_DOUBLE_EQ(p.number("p_drop"), 0.01);
  EXPECT_DOUBLE_EQ(p.number("p_clamp_min"), 0.1);
  EXPECT_DOUBLE_EQ(p.number("p_clamp_max"), 0.9);
  EXPECT_DOUBLE_EQ(p.number("mu_init"), 2.0);
  EXPECT_DOUBLE_EQ(p.number("mu_inc"), 2.0);
  EXPECT_DOUBLE_EQ(p.number("max_step"), 0.2);
  for (const ParamDecl& d : p.declarations()) EXPECT_FALSE(d.doc.empty()) << d.key;
}

}  // namespace
}  // namespace occnav
