// One CMPC-0: `cmpc` with no consensus segment (consensus_steps = 0, Table II's T_c = 0 row) and
// `cmpc0` (Table I's row) are one configuration, so their episodes are identical step for step.
#include <gtest/gtest.h>

#include <string>

#include "occnav/episode/episode.hpp"
#include "occnav/scenario/loader.hpp"

namespace occnav {
namespace {

TEST(Cmpc0, TableIRowAndTableIIZeroRowAreOneConfiguration) {
  const Scenario s = load_scenario_file(std::string(OCCNAV_SOURCE_DIR) + "/scenarios/paper.yaml");
  EpisodeOptions a;
  a.planner = "cmpc0";
  EpisodeOptions b;
  b.planner = "cmpc";
  b.overrides = {{"consensus_steps", "0"}};
  const EpisodeResult ra = run_episode(s, a), rb = run_episode(s, b);
  ASSERT_EQ(ra.status, "ok");
  ASSERT_EQ(rb.status, "ok");
  ASSERT_EQ(ra.record.trace.size(), rb.record.trace.size());
  for (std::size_t i = 0; i < ra.record.trace.size(); ++i) {
    const TraceRow &x = ra.record.trace[i], &y = rb.record.trace[i];
    ASSERT_EQ(x.pose.p.x, y.pose.p.x) << "row " << i;
    ASSERT_EQ(x.pose.p.y, y.pose.p.y) << "row " << i;
    ASSERT_EQ(x.v_cmd, y.v_cmd) << "row " << i;
    ASSERT_EQ(x.omega_cmd, y.omega_cmd) << "row " << i;
  }
  EXPECT_EQ(ra.metrics.lat_vel_range, rb.metrics.lat_vel_range);
  EXPECT_EQ(ra.metrics.peak_lat_acc, rb.metrics.peak_lat_acc);
  // The branches' mean stays available as its own rule, and differs on this scene.
  EpisodeOptions c = b;
  c.overrides.push_back({"executed_branch", "mean"});
  const EpisodeResult rc = run_episode(s, c);
  ASSERT_EQ(rc.status, "ok");
  EXPECT_NE(rc.metrics.lat_vel_range, ra.metrics.lat_vel_range);
}

}  // namespace
}  // namespace occnav
