// One contract for every registered planner (STYLE.md point 12): it plans from a fresh start,
// survives reset(), never returns a non-finite control, and respects the car's input limits —
// on an empty road, beside an occluder, and with a mover in view.
#include <gtest/gtest.h>

#include <cmath>

#include "occnav/planners/registry.hpp"

namespace occnav {
namespace {

Scenario contract_scenario() {
  Scenario s;
  s.name = "contract";
  s.robot.start = {{0.0, 0.0}, 0.0};
  s.robot.goal = {30.0, 0.0};
  s.reference_path = {{0.0, 0.0}, {30.0, 0.0}};
  return s;
}

VisibleObstacle block(int id, Vec2 c, Vec2 vel = {}) {
  VisibleObstacle o;
  o.id = id;
  o.box = {c, {1.5, 1.5}, 0.0};
  o.bound = o.box.bounding_circle();
  o.velocity = vel;
  return o;
}

struct Situation {
  const char* what;
  std::vector<VisibleObstacle> obstacles;
  double v;
};

class PlannerContract : public ::testing::TestWithParam<std::string> {};

TEST_P(PlannerContract, FiniteControlsWithinLimitsAcrossResets) {
  const Scenario scenario = contract_scenario();
  auto planner = make_planner(GetParam(), scenario);
  ASSERT_EQ(planner->name(), GetParam());
  const std::vector<Situation> situations = {
      {"empty road, at rest", {}, 0.0},
      {"occluder ahead-left", {block(0, {6.0, 1.6})}, 1.5},
      {"occluder and a mover in view", {block(0, {6.0, 1.6}), block(1, {9.0, -2.5}, {0.0, 0.8})}, 1.8},
  };
  for (int round = 0; round < 2; ++round) {
    planner->reset(7 + round);
    Pose pose = scenario.robot.start;
    double v = 0.0, omega = 0.0;
    for (const auto& sit : situations) {
      v = sit.v;
      for (int step = 0; step < 5; ++step) {
        Observation obs;
        obs.t = 0.1 * step;
        obs.step = step;
        obs.seed = 7;
        obs.pose = pose;
        obs.v = v;
        obs.omega = omega;
        obs.goal = scenario.robot.goal;
        obs.v_ref = scenario.robot.v_ref;
        obs.reference_path = &scenario.reference_path;
        obs.robot = &scenario.robot;
        obs.sensor = scenario.sensor;
        obs.obstacles = sit.obstacles;
        const Plan& plan = planner->plan(obs);
        SCOPED_TRACE(std::string(sit.what) + ", round " + std::to_string(round) + ", step " + std::to_string(step));
        ASSERT_TRUE(std::isfinite(plan.v_cmd));
        ASSERT_TRUE(std::isfinite(plan.omega_cmd));
        EXPECT_GE(plan.v_cmd, scenario.robot.min_speed);
        EXPECT_LE(plan.v_cmd, scenario.robot.max_speed);
        // |ω| ≤ v·tan(δ_max)/L: the yaw rate the steering limit allows at the commanded speed.
        EXPECT_LE(std::abs(plan.omega_cmd), scenario.robot.max_yaw_rate(plan.v_cmd) + 1e-9);
        EXPECT_GE(plan.telemetry.plan_ms, 0.0);
        for (const auto& b : plan.branches)
          for (const auto& s : b.states) ASSERT_TRUE(is_finite(s.p) && std::isfinite(s.theta));
        // Advance a unicycle by one control period so the next observation is consistent.
        pose.p += unit(pose.theta) * (plan.v_cmd * 0.1);
        pose.theta += plan.omega_cmd * 0.1;
        v = plan.v_cmd;
        omega = plan.omega_cmd;
      }
    }
  }
}

std::vector<std::string> registered_names() {
  std::vector<std::string> names;
  for (const auto& p : planner_registry()) names.push_back(p.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(AllRegistered, PlannerContract, ::testing::ValuesIn(registered_names()),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

TEST(PlannerRegistry, UnknownNameIsAnInputErrorListingTheKnownOnes) {
  try {
    find_planner("no-such-planner");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tracker"), std::string::npos) << e.what();
  }
}

TEST(PlannerParams, OverridesAreRangeCheckedAndNamed) {
  const Scenario s = contract_scenario();
  EXPECT_THROW(resolve_params("tracker", s, {{"lookahead", "-3"}}), InputError);
  EXPECT_THROW(resolve_params("tracker", s, {{"no_such_key", "1"}}), InputError);
  try {
    resolve_params("tracker", s, {{"lookahead", "abc"}});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("planner.lookahead"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("abc"), std::string::npos) << e.what();
  }
  const ParamSet p = resolve_params("tracker", s, {{"lookahead", "2.5"}});
  EXPECT_EQ(p.number("lookahead"), 2.5);
}

}  // namespace
}  // namespace occnav
