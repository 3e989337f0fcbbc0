// steps_json_text() against the JSON tree steps_to_json() builds, as a file holds it (dumped and
// parsed again: non-finite numbers become null): parsed, the two documents are equal value for value (every number bit for bit, since both print the shortest text that reads
// back to the same double), on recorded episodes of planners with branches, risk regions and
// guidance, and on a hand-made record with non-finite numbers and strings that need escaping.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

#include "occnav/episode/episode.hpp"
#include "occnav/episode/result_io.hpp"
#include "occnav/scenario/loader.hpp"

namespace occnav {
namespace {

nlohmann::json as_file(const nlohmann::json& tree) { return nlohmann::json::parse(tree.dump()); }

EpisodeRecord recorded(const std::string& planner) {
  const Scenario s = load_scenario_file(std::string(OCCNAV_SOURCE_DIR) + "/scenarios/paper.yaml");
  EpisodeOptions opt;
  opt.planner = planner;
  opt.record_steps = true;
  return run_episode(s, opt).record;
}

TEST(StepsWriter, EqualsTheJsonTreeOnRecordedEpisodes) {
  for (const char* planner : {"cmpc", "control-tree", "tracker"}) {
    const EpisodeRecord rec = recorded(planner);
    ASSERT_GT(rec.steps.size(), 100u) << planner;
    const std::string text = steps_json_text(rec);
    ASSERT_EQ(text.back(), '\n');
    const nlohmann::json parsed = nlohmann::json::parse(text);
    EXPECT_EQ(parsed, as_file(steps_to_json(rec))) << planner;
    // And it reads back into the same steps as the tree does.
    const auto a = steps_from_json(parsed);
    const auto b = steps_from_json(steps_to_json(rec));
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
      EXPECT_EQ(a[k].t, b[k].t);
      EXPECT_EQ(a[k].plan.branches.size(), b[k].plan.branches.size());
      EXPECT_EQ(a[k].plan.risk_regions.size(), b[k].plan.risk_regions.size());
    }
  }
}

TEST(StepsWriter, NonFiniteNumbersAndEscapedStrings) {
  EpisodeRecord rec;
  RecordedStep s;
  s.t = 0.1;
  s.v = std::numeric_limits<double>::infinity();
  s.steer = std::numeric_limits<double>::quiet_NaN();
  s.pose = {{1e-300, -2.5e300}, -0.0};
  s.plan.telemetry.primal_residual = std::numeric_limits<double>::infinity();
  PlannedTrajectory b;
  b.label = "quote \" backslash \\ newline \n tab \t bell \x07 ü";
  b.probability = 1.0 / 3.0;
  b.states = {{{0.1, 0.2}, 0.3}};
  b.inputs = {{1.8, -0.25}};
  s.plan.branches.push_back(b);
  s.obstacles.push_back({{{2.0, 3.0}, {1.5, 1.5}, 0.7}, true, false});
  rec.steps.push_back(s);
  rec.steps.push_back(s);
  const nlohmann::json parsed = nlohmann::json::parse(steps_json_text(rec));
  EXPECT_EQ(parsed, as_file(steps_to_json(rec)));
  EXPECT_TRUE(std::signbit(parsed["steps"][0]["pose"][2].get<double>()));  // -0.0 keeps its sign
  EXPECT_TRUE(parsed["steps"][0]["v"].is_null());
  EXPECT_TRUE(parsed["steps"][0]["steer"].is_null());
  EXPECT_EQ(parsed["steps"][0]["plan"]["branches"][0]["label"].get<std::string>(), b.label);
  EXPECT_EQ(parsed["steps"][1]["plan"]["branches"][0]["probability"].get<double>(), 1.0 / 3.0);
  EXPECT_EQ(parsed["steps"][0]["pose"][1].get<double>(), -2.5e300);
}

TEST(StepsWriter, AnEmptyRecordIsAValidDocument) {
  const nlohmann::json parsed = nlohmann::json::parse(steps_json_text(EpisodeRecord{}));
  EXPECT_EQ(parsed, as_file(steps_to_json(EpisodeRecord{})));
  EXPECT_EQ(parsed["format"], "occnav-steps-1");
  EXPECT_TRUE(parsed["steps"].empty());
}

}  // namespace
}  // namespace occnav
