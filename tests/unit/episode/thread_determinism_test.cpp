// Determinism whatever the thread count (docs/DESIGN.md §1): the same cmpc episode — three branches
// solved in parallel by TBB — run with one, two and four worker threads gives identical traces;
// only the measured times may differ. (Four threads on a machine with fewer cores still run four
// TBB workers: global_control caps parallelism, it does not depend on the core count.)
#include <gtest/gtest.h>

#include <tbb/global_control.h>

#include <string>

#include "occnav/episode/episode.hpp"
#include "occnav/scenario/loader.hpp"

namespace occnav {
namespace {

EpisodeResult run_with_threads(const Scenario& s, const std::string& planner, int threads) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  EpisodeOptions o;
  o.planner = planner;
  return run_episode(s, o);
}

// Bit-identical states and commands (EXPECT_EQ on doubles, not NEAR) and metrics.
void expect_same_episode(const EpisodeResult& a, const EpisodeResult& b) {
  ASSERT_EQ(a.record.trace.size(), b.record.trace.size());
  for (std::size_t i = 0; i < a.record.trace.size(); ++i) {
    const TraceRow& x = a.record.trace[i];
    const TraceRow& y = b.record.trace[i];
    ASSERT_EQ(x.t, y.t) << "row " << i;
    ASSERT_EQ(x.pose.p.x, y.pose.p.x) << "row " << i;
    ASSERT_EQ(x.pose.p.y, y.pose.p.y) << "row " << i;
    ASSERT_EQ(x.pose.theta, y.pose.theta) << "row " << i;
    ASSERT_EQ(x.v, y.v) << "row " << i;
    ASSERT_EQ(x.v_cmd, y.v_cmd) << "row " << i;
    ASSERT_EQ(x.omega_cmd, y.omega_cmd) << "row " << i;
    ASSERT_EQ(x.iterations, y.iterations) << "row " << i;
    ASSERT_EQ(x.fallback, y.fallback) << "row " << i;
  }
  EXPECT_EQ(a.metrics.lat_vel_range, b.metrics.lat_vel_range);
  EXPECT_EQ(a.metrics.peak_lat_acc, b.metrics.peak_lat_acc);
  EXPECT_EQ(a.metrics.collision, b.metrics.collision);
}

TEST(ThreadDeterminism, CmpcTraceIsTheSameWithOneTwoAndFourThreads) {
  const Scenario s = load_scenario_file(std::string(OCCNAV_SOURCE_DIR) + "/scenarios/paper.yaml");
  for (const char* planner : {"cmpc", "control-tree"}) {
    SCOPED_TRACE(planner);
    const EpisodeResult one = run_with_threads(s, planner, 1);
    ASSERT_GT(one.record.trace.size(), 100u);
    for (int threads : {2, 4}) {
      SCOPED_TRACE(std::to_string(threads) + " threads");
      expect_same_episode(one, run_with_threads(s, planner, threads));
    }
  }
}

}  // namespace
}  // namespace occnav
