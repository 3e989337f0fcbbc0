// The robustness table against counts worked out by hand for a small set of episodes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "occnav/core/error.hpp"
#include "occnav/report/robustness_table.hpp"

namespace occnav {
namespace {

using ::testing::HasSubstr;

struct Outcome {
  bool success = false, mover = false, statik = false, stalled = false;
  double stall_clearance = -1.0;
  double fallbacks = 0.0;
};

EpisodeRow row(const std::string& planner, int scene, const Outcome& o, const std::string& status = "ok") {
  EpisodeRow r;
  r.planner = planner;
  r.scenario = "robust-" + std::to_string(scene);
  r.family = "robust";
  r.seed = 1;
  r.case_index = scene;
  r.case_id = planner + r.scenario;
  r.grid_json = "{}";
  r.status = status;
  r.metrics = {{"success", o.success ? 1.0 : 0.0},
               {"collision", o.mover || o.statik ? 1.0 : 0.0},
               {"collision_mover", o.mover ? 1.0 : 0.0},
               {"collision_static", o.statik ? 1.0 : 0.0},
               {"stalled", o.stalled ? 1.0 : 0.0},
               {"stall_clearance", o.stall_clearance},
               {"fallback_count", o.fallbacks}};
  return r;
}

std::vector<EpisodeRow> sample() {
  const Outcome safe{true, false, false, false, -1.0, 0.0};
  std::vector<EpisodeRow> v;
  // Reference planners: scenes 1, 2, 3 got through safely by one of them, scene 4 by neither.
  v.push_back(row("tracker", 1, safe));
  v.push_back(row("tracker", 2, {true, true, false, false, -1.0, 0.0}));  // reached, but hit a mover
  v.push_back(row("tracker", 3, {false, false, true, false, -1.0, 0.0}));
  v.push_back(row("tracker", 4, {false, false, true, false, -1.0, 0.0}));
  v.push_back(row("mpc-best", 2, safe));
  v.push_back(row("mpc-best", 3, safe));
  v.push_back(row("mpc-best", 4, {false, false, false, true, 0.2, 12.0}));
  // cmpc: safe on 1 and 4; stalls with room on 2, a stall without room on 3; fallbacks in 2 episodes.
  v.push_back(row("cmpc", 1, safe));
  v.push_back(row("cmpc", 2, {false, false, false, true, 2.5, 100.0}));
  v.push_back(row("cmpc", 3, {false, false, false, true, 0.8, 30.0}));
  v.push_back(row("cmpc", 4, safe));
  v.push_back(row("cmpc", 5, safe, "failed"));
  // cmpc0: a time-out with both kinds of collision.
  v.push_back(row("cmpc0", 1, {false, true, true, false, -1.0, 3.0}));
  return v;
}

const RobustnessRow& find(const RobustnessTable& t, const std::string& planner) {
  for (const auto& r : t.rows)
    if (r.planner == planner) return r;
  throw std::runtime_error("no row " + planner);
}

TEST(RobustnessTable, CountsByHand) {
  const RobustnessTable t = build_robustness_table(sample());
  ASSERT_EQ(t.rows.size(), 4u);
  EXPECT_EQ(t.reference_planners, (std::vector<std::string>{"mpc-best", "tracker"}));
  // Paper order first (mpc-best, cmpc0, cmpc), then the registry's (tracker).
  EXPECT_EQ(t.rows[0].planner, "mpc-best");
  EXPECT_EQ(t.rows[1].planner, "cmpc0");
  EXPECT_EQ(t.rows[2].planner, "cmpc");
  EXPECT_EQ(t.rows[3].planner, "tracker");

  const RobustnessRow& cmpc = find(t, "cmpc");
  EXPECT_EQ(cmpc.episodes, 4u);
  EXPECT_EQ(cmpc.failed, 1u);
  EXPECT_EQ(cmpc.safe, 2u);
  EXPECT_EQ(cmpc.stalls, 2u);
  EXPECT_EQ(cmpc.stalls_with_room, 1u);  // 2.5 m > 1 m; 0.8 m is not
  EXPECT_EQ(cmpc.timeouts, 0u);
  EXPECT_EQ(cmpc.fallback_steps, 130);
  EXPECT_EQ(cmpc.fallback_episodes, 2u);
  // Reference-safe scenes: 1 (tracker), 2 and 3 (mpc-best); cmpc is safe on 1 of them.
  EXPECT_EQ(cmpc.reference_scenes, 3u);
  EXPECT_EQ(cmpc.reference_safe, 1u);

  const RobustnessRow& tracker = find(t, "tracker");
  EXPECT_EQ(tracker.safe, 1u);
  EXPECT_EQ(tracker.collision_mover, 1u);
  EXPECT_EQ(tracker.collision_static, 2u);
  EXPECT_EQ(tracker.timeouts, 2u);
  EXPECT_EQ(tracker.reference_safe, 1u);

  const RobustnessRow& cmpc0 = find(t, "cmpc0");
  EXPECT_EQ(cmpc0.collision_mover, 1u);
  EXPECT_EQ(cmpc0.collision_static, 1u);
  EXPECT_EQ(cmpc0.timeouts, 1u);
  EXPECT_EQ(cmpc0.reference_safe, 0u);

  const std::string md = format_robustness_table(t, TableFormat::kMarkdown);
  EXPECT_THAT(md, HasSubstr("| `cmpc` | 2/4 (50%) | 1/3 (33%) | 0 | 0 | 2 | 1 | 0 | 130 (2) | 4 (+1 failed) |"));
  const std::string csv = format_robustness_table(t, TableFormat::kCsv);
  EXPECT_THAT(csv, HasSubstr("\ncmpc,,4,1,2,3,1,0,0,2,1,0,130,2\n"));
  EXPECT_THAT(format_robustness_table(t, TableFormat::kJson), HasSubstr("\"stalls_with_room\": 1"));
  EXPECT_THAT(format_robustness_table(t, TableFormat::kLatex), HasSubstr("cmpc & 2/4 (50\\%)"));
}

TEST(RobustnessTable, NoReferenceRunsAndNoEpisodes) {
  std::vector<EpisodeRow> v{row("cmpc", 1, {true, false, false, false, -1.0, 0.0})};
  const RobustnessTable t = build_robustness_table(v);
  EXPECT_TRUE(t.reference_planners.empty());
  EXPECT_THAT(format_robustness_table(t, TableFormat::kMarkdown), HasSubstr("| `cmpc` | 1/1 (100%) | n/a |"));
  EXPECT_THROW(build_robustness_table(v, {"crossing", ""}), InputError);
  EXPECT_THROW(build_robustness_table({}), InputError);
}

}  // namespace
}  // namespace occnav
