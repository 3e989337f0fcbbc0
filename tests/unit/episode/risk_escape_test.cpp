// The escape from a seen mover (risk_escape, cmpc.hpp): a solve with risk circles that fails
// while a moving obstacle is in view is solved again without them, and that plan is executed.
// On dense scene 2 (the generator's defaults) the first step where cmpc sees a moving obstacle
// and has risk circles is found from a clean run; its solve is then poisoned (NaN,
// FaultInjection) so that it fails.
#include <gtest/gtest.h>

#include <cmath>

#include "occnav/episode/episode.hpp"
#include "occnav/planners/cmpc.hpp"
#include "occnav/scenario/loader.hpp"
#include "occnav/scenegen/dense_generator.hpp"

namespace occnav {
namespace {

struct Poisoned {
  EpisodeResult result;
  int step = -1;  // the poisoned control step
};

// The first control step of a clean cmpc run with a visible moving obstacle and risk circles in
// its plan, before which no solve failed (so solve() call k is control step k); −1 when none.
int first_mover_step(const Scenario& s) {
  EpisodeOptions eo;
  eo.planner = "cmpc";
  eo.record_steps = true;
  const EpisodeResult clean = run_episode(s, eo);
  for (std::size_t k = 0; k < clean.record.steps.size(); ++k) {
    if (clean.record.steps[k].plan.telemetry.fallback) return -1;
    bool mover = false;
    for (const RecordedObstacle& o : clean.record.steps[k].obstacles) mover = mover || (o.visible && o.moving);
    if (mover && !clean.record.steps[k].plan.risk_regions.empty()) return static_cast<int>(k);
  }
  return -1;
}

Poisoned run_poisoned(const Scenario& s, int step, bool escape) {
  EpisodeOptions eo;
  eo.planner = "cmpc";
  eo.record_steps = true;
  eo.overrides = {{"risk_escape", escape ? "true" : "false"}};
  eo.configure_planner = [step](Planner& p) {
    dynamic_cast<CmpcPlanner&>(p).fault_injection().nan_hook = [step](int call, int iteration) {
      return call == step && iteration == 0;
    };
  };
  return {run_episode(s, eo), step};
}

TEST(RiskEscape, AFailedSolveBesideASeenMoverIsSolvedAgainWithoutRiskCircles) {
  Scenario s = generate_dense(DenseParams{}, 2);
  s.sim.time_limit = 12.0;  // past the first step with a seen mover (9.8 s)
  const int k = first_mover_step(s);
  ASSERT_GE(k, 0) << "no step with a seen mover and risk circles";
  const Poisoned on = run_poisoned(s, k, true);
  const Poisoned off = run_poisoned(s, k, false);
  ASSERT_EQ(on.result.status, "ok");
  ASSERT_EQ(off.result.status, "ok");
  ASSERT_LT(static_cast<std::size_t>(k), on.result.record.steps.size());
  ASSERT_LT(static_cast<std::size_t>(k), off.result.record.steps.size());
  const auto& plan_on = on.result.record.steps[static_cast<std::size_t>(k)].plan;
  const auto& plan_off = off.result.record.steps[static_cast<std::size_t>(k)].plan;
  // Both count the step as a fallback.
  EXPECT_TRUE(plan_on.telemetry.fallback);
  EXPECT_TRUE(plan_off.telemetry.fallback);
  // With the escape, the executed plan is a solution without risk circles: none recorded, every
  // branch finite, and the command is its first input (finite, within the speed limits).
  EXPECT_TRUE(plan_on.risk_regions.empty());
  ASSERT_FALSE(plan_on.branches.empty());
  for (const auto& b : plan_on.branches)
    for (const auto& st : b.states) EXPECT_TRUE(std::isfinite(st.p.x) && std::isfinite(st.p.y));
  EXPECT_TRUE(std::isfinite(plan_on.v_cmd) && std::isfinite(plan_on.omega_cmd));
  EXPECT_GE(plan_on.v_cmd, 0.0);
  EXPECT_LE(plan_on.v_cmd, s.robot.max_speed + 1e-9);
  // It is the first input of the executed branch's recorded plan.
  ASSERT_GE(plan_on.branches[static_cast<std::size_t>(plan_on.executed_branch)].inputs.size(), 1u);
  // Without it, the failed problem's risk circles stay in the record (roll-out or braking).
  EXPECT_FALSE(plan_off.risk_regions.empty());
}

TEST(RiskEscape, NoEscapeWithoutAMoverInView) {
  // The first control step (the movers are hidden from the start pose): a poisoned solve there
  // is not escaped, whatever risk_escape says.
  const Scenario s = load_scenario_file(std::string(OCCNAV_SOURCE_DIR) + "/scenarios/paper.yaml");
  const Poisoned on = run_poisoned(s, 0, true);
  ASSERT_EQ(on.result.status, "ok");
  ASSERT_FALSE(on.result.record.steps.empty());
  const Plan& p_on = on.result.record.steps[0].plan;
  EXPECT_TRUE(p_on.telemetry.fallback);
  bool mover = false;
  for (const RecordedObstacle& o : on.result.record.steps[0].obstacles) mover = mover || (o.visible && o.moving);
  ASSERT_FALSE(mover);
  const Poisoned off = run_poisoned(s, 0, false);
  ASSERT_FALSE(off.result.record.steps.empty());
  EXPECT_EQ(p_on.v_cmd, off.result.record.steps[0].plan.v_cmd);
  EXPECT_EQ(p_on.omega_cmd, off.result.record.steps[0].plan.omega_cmd);
}

}  // namespace
}  // namespace occnav
