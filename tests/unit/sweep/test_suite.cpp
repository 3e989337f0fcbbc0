// Suite loading, expansion (cross product, order) and case ids (stable and distinct).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>

#include "sweep_test_util.hpp"

namespace occnav {
namespace {

using ::testing::HasSubstr;
using test::TempDir;

std::string error_of(const std::string& yaml) {
  try {
    expand_suite(load_suite_text(yaml, "bad.yaml"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Suite, ExpandsTheCrossProductInOrder) {
  const Suite suite = load_suite_text(test::tiny_suite_yaml(3), "tiny.yaml");
  EXPECT_EQ(suite.name, "tiny");
  ASSERT_EQ(suite.grid.size(), 1u);
  EXPECT_EQ(suite.grid[0].key, "lookahead");
  const auto cases = expand_suite(suite);
  ASSERT_EQ(cases.size(), 3u * 1u * 2u * 2u);  // scenes × planners × grid × seeds
  // Order: scenes slowest, then grid, then seeds.
  EXPECT_EQ(cases[0].scenario->name, "corridor-7");
  EXPECT_EQ(cases[0].grid_point[0].second, "1.0");
  EXPECT_EQ(cases[0].seed, 1u);
  EXPECT_EQ(cases[1].seed, 2u);
  EXPECT_EQ(cases[2].grid_point[0].second, "2.0");
  EXPECT_EQ(cases[4].scenario->name, "corridor-8");
  EXPECT_DOUBLE_EQ(cases[2].params.number("lookahead"), 2.0);
  EXPECT_DOUBLE_EQ(cases[2].wall_clock_limit_s, 60.0);
  for (std::size_t i = 0; i < cases.size(); ++i) EXPECT_EQ(cases[i].index, i);
}

TEST(Suite, CaseIdsAreStableAndDistinct) {
  const auto a = expand_suite(load_suite_text(test::tiny_suite_yaml(3), "tiny.yaml"));
  const auto b = expand_suite(load_suite_text(test::tiny_suite_yaml(3), "elsewhere/tiny.yaml"));
  std::set<std::string> ids;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].id, b[i].id);
    EXPECT_EQ(a[i].id.size(), 16u);
    ids.insert(a[i].id);
  }
  EXPECT_EQ(ids.size(), a.size());
  EXPECT_EQ(suite_hash(a), suite_hash(b));
  // The id hashes the resolved configuration: a default written explicitly changes nothing,
  // another value does.
  const std::string with_default = test::tiny_suite_yaml(1) + "planner_params:\n  tracker: {goal_slowdown: 2.0}\n";
  const std::string changed = test::tiny_suite_yaml(1) + "planner_params:\n  tracker: {goal_slowdown: 3.0}\n";
  const auto base = expand_suite(load_suite_text(test::tiny_suite_yaml(1), "t.yaml"));
  EXPECT_EQ(expand_suite(load_suite_text(with_default, "t.yaml"))[0].id, base[0].id);
  EXPECT_NE(expand_suite(load_suite_text(changed, "t.yaml"))[0].id, base[0].id);
  // A different scene count is a different suite.
  EXPECT_NE(suite_hash(expand_suite(load_suite_text(test::tiny_suite_yaml(2), "t.yaml"))), suite_hash(a));
}

TEST(Suite, ScenarioFilesAreResolvedRelativeToTheSuite) {
  TempDir dir;
  const Scenario s = generate_corridor(CorridorParams{}, 3);
  std::filesystem::create_directories(dir.path / "scenes");
  dir.write("scenes/one.yaml", scenario_to_yaml(s));
  const std::string suite = dir.write("suite.yaml",
                                      "name: files\nplanners: [tracker]\nscenarios:\n  - file: scenes/one.yaml\n"
                                      "  - scenes/one.yaml\nseeds: [5]\n");
  // The same file twice resolves to the same configuration: refused.
  try {
    expand_suite(load_suite_file(suite));
    FAIL() << "duplicate cases accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("same configuration"));
  }
  dir.write("suite2.yaml", "name: files\nplanners: [tracker]\nscenarios:\n  - file: scenes/one.yaml\nseeds: [5]\n");
  const auto cases = expand_suite(load_suite_file(dir.file("suite2.yaml")));
  ASSERT_EQ(cases.size(), 1u);
  EXPECT_EQ(cases[0].family, s.name);
  EXPECT_EQ(cases[0].scenario_hash, scenario_content_hash(s));
}

TEST(Suite, StrictErrorsNameFileLineKeyAndValue) {
  EXPECT_THAT(error_of("name: x\nplanners: [tracker]\nscenarios: [{generate: {count: 1}}]\nsedes: [1]\n"),
              HasSubstr("sedes"));
  EXPECT_THAT(error_of("name: x\nplanners: [nosuch]\nscenarios: [{generate: {count: 1}}]\n"),
              HasSubstr("unknown planner 'nosuch'"));
  const std::string grid = error_of("name: x\nplanners: [tracker]\nscenarios: [{generate: {count: 1}}]\n"
                                    "grid:\n  planner.nope: [1, 2]\n");
  EXPECT_THAT(grid, HasSubstr("nope"));
  EXPECT_THAT(error_of("name: x\nplanners: [tracker]\nscenarios: [{generate: {count: 1}}]\ngrid:\n  lookahead: [1]\n"),
              HasSubstr("planner.KEY"));
  const std::string range = error_of("name: x\nplanners: [tracker]\nscenarios: [{generate: {count: 1}}]\n"
                                     "seeds: {from: 5, to: 2}\n");
  EXPECT_THAT(range, HasSubstr("bad.yaml:4"));
  EXPECT_THAT(range, HasSubstr("before it starts"));
  EXPECT_THAT(error_of("name: x\nplanners: [tracker]\nscenarios: [{generate: {count: 1, params: {density: 2}}}]\n"),
              HasSubstr("density"));
  EXPECT_THAT(error_of("name: x\nplanners: [tracker]\nscenarios: [{generate: {count: 0}}]\n"), HasSubstr("count"));
  EXPECT_THAT(error_of("name: x\nplanners: [tracker, tracker]\nscenarios: [{generate: {count: 1}}]\n"),
              HasSubstr("listed twice"));
}

TEST(Suite, LimitsOnSizes) {
  // 100000 scenes × 1000 seeds × grid: refused before anything is generated.
  const std::string huge = "name: x\nplanners: [tracker]\nscenarios: [{generate: {count: 100000}}]\n"
                           "seeds: {from: 1, to: 1000}\ngrid:\n  planner.lookahead: [1, 2, 3]\n";
  EXPECT_THAT(error_of(huge), HasSubstr("limit"));
  EXPECT_THAT(error_of("name: x\nplanners: [tracker]\nscenarios: [{generate: {count: 1}}]\n"
                       "seeds: {from: 1, to: 1000000}\n"),
              HasSubstr("limit"));
  EXPECT_THAT(error_of("name: x\nplanners: [tracker]\nscenarios: [{generate: {count: 1000000}}]\n"), HasSubstr("count"));
}

TEST(Suite, DropsUnregisteredPlannersAndCapsGenerated) {
  Suite s = load_suite_text("name: x\nplanners: [tracker, not-yet]\nscenarios: [{generate: {count: 50}}]\n", "x.yaml");
  EXPECT_EQ(drop_unregistered_planners(s), std::vector<std::string>{"not-yet"});
  EXPECT_EQ(s.planners, std::vector<std::string>{"tracker"});
  limit_generated(s, 10);
  EXPECT_EQ(s.scenarios[0].count, 10u);
}

TEST(Suite, ShardParsing) {
  EXPECT_EQ(Shard::parse("2/5").index, 2u);
  EXPECT_EQ(Shard::parse("2/5").count, 5u);
  EXPECT_THROW(Shard::parse("5/5"), InputError);
  EXPECT_THROW(Shard::parse("1/0"), InputError);
  EXPECT_THROW(Shard::parse("a/2"), InputError);
  EXPECT_THROW(Shard::parse("-1/2"), InputError);
}

}  // namespace
}  // namespace occnav
