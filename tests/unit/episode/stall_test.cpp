// The deadlock stop: a robot that stands still for stall_time seconds ends its episode early,
// with a "stalled" event and no success; one that keeps moving is not stopped.
#include <gtest/gtest.h>

#include "occnav/episode/episode.hpp"
#include "support/scene_builder.hpp"

namespace occnav {
namespace {

Scenario open_road() {
  Scenario s = test::straight_road("open-road", 30.0);
  s.sim.time_limit = 40.0;
  return s;
}

TEST(EpisodeStall, AStandingRobotEndsAfterTheStallTime) {
  EpisodeOptions o;
  o.planner = "tracker";
  o.overrides = {{"v_ref", "0"}};  // the tracker commands 0 m/s: it never leaves the start
  o.stall_time = 5.0;
  const EpisodeResult r = run_episode(open_road(), o);
  EXPECT_FALSE(r.metrics.success);
  // Standing since t = 0: the stop comes exactly at 5 s (physics steps of 10 ms).
  EXPECT_NEAR(r.metrics.duration, 5.0, 1e-9);
  ASSERT_FALSE(r.record.events.empty());
  EXPECT_EQ(r.record.events.back().kind, EventKind::kStalled);
}

TEST(EpisodeStall, DisabledOrMovingRunsToTheGoal) {
  EpisodeOptions o;
  o.planner = "tracker";
  o.stall_time = 5.0;
  const EpisodeResult moving = run_episode(open_road(), o);
  EXPECT_TRUE(moving.metrics.success);
  for (const auto& e : moving.record.events) EXPECT_NE(e.kind, EventKind::kStalled);

  o.overrides = {{"v_ref", "0"}};
  o.stall_time = 0.0;  // disabled: the standing robot runs to the time limit
  const EpisodeResult standing = run_episode(open_road(), o);
  EXPECT_NEAR(standing.metrics.duration, 40.0, 1e-9);
}

}  // namespace
}  // namespace occnav
