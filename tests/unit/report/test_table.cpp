// Table output against golden files in tests/data/golden/ (regenerate with
// OCCNAV_UPDATE_GOLDEN=1 after a deliberate change, and review the diff).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "occnav/report/reproduce.hpp"
#include "occnav/report/table.hpp"

namespace occnav {
namespace {

using ::testing::HasSubstr;

EpisodeRow row(const std::string& planner, const std::string& family, int k, bool collision, double lvr, double pla,
               double ms, const std::string& params = "{}", const std::string& grid = "{}") {
  EpisodeRow r;
  r.case_id = planner + family + std::to_string(k) + grid;
  r.case_index = k;
  r.planner = planner;
  r.scenario = family == "corridor" ? "corridor-" + std::to_string(k) : family;
  r.family = family;
  r.seed = 1;
  r.params_json = params;
  r.grid_json = grid;
  r.metrics = {{"collision", collision ? 1.0 : 0.0}, {"lat_vel_range", lvr}, {"peak_lat_acc", pla}, {"solve_ms_mean", ms}};
  return r;
}

std::vector<EpisodeRow> sample() {
  std::vector<EpisodeRow> v;
  // One episode each on the paper scene.
  v.push_back(row("tracker", "paper", 0, true, 2.27, 3.67, 0.02));
  v.push_back(row("zz-unregistered", "paper", 1, false, 1.88, 3.65, 40.78));
  // Five on generated scenes.
  const double lvr[5] = {1.0, 1.2, 0.9, 1.4, 1.1}, pla[5] = {3.0, 3.5, 2.8, 4.1, 3.3};
  for (int k = 0; k < 5; ++k) v.push_back(row("tracker", "corridor", 10 + k, k == 3, lvr[k], pla[k], 0.01 * (k + 1)));
  EpisodeRow failed = row("tracker", "corridor", 20, false, 0, 0, 0);
  failed.status = "failed";
  failed.error = "boom";
  v.push_back(failed);
  // An ablation over consensus_steps.
  const int steps[4] = {0, 4, 8, 20};
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 3; ++k)
      v.push_back(row("cmpc-test", "corridor", 100 + 10 * i + k, false, 2.0 - 0.1 * i + 0.05 * k, 5.0 - 0.3 * i + 0.1 * k,
                      30.0 + i, "{\"consensus_steps\": " + std::to_string(steps[i]) + ", \"dt\": 0.25}",
                      "{\"consensus_steps\":\"" + std::to_string(steps[i]) + "\"}"));
  return v;
}

void expect_golden(const std::string& name, const std::string& text) {
  const std::string path = std::string(OCCNAV_TEST_DATA) + "/golden/" + name;
  if (std::getenv("OCCNAV_UPDATE_GOLDEN")) {
    std::ofstream(path) << text;
    return;
  }
  std::ifstream in(path);
  ASSERT_TRUE(in) << "missing golden file " << path << " (run with OCCNAV_UPDATE_GOLDEN=1)";
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(text, ss.str()) << "golden file " << path << " differs";
}

TEST(Table, ComparisonMatchesGoldenFiles) {
  const auto rows = sample();
  const Table paper = build_table(rows, TableLayout::kComparison, {"paper", ""});
  ASSERT_EQ(paper.rows.size(), 2u);
  EXPECT_EQ(paper.rows[0].planner, "tracker");  // registry order first
  expect_golden("comparison-single.md", format_table(paper, TableFormat::kMarkdown));
  const Table gen = build_table(rows, TableLayout::kComparison, {"corridor", ""});
  for (TableFormat f : {TableFormat::kMarkdown, TableFormat::kCsv, TableFormat::kLatex, TableFormat::kJson})
    expect_golden(std::string("comparison-multi.") + extension(f), format_table(gen, f));
}

TEST(Table, AblationMatchesGoldenFiles) {
  const Table t = build_table(sample(), TableLayout::kAblation, {"corridor", ""});
  ASSERT_EQ(t.rows.size(), 4u);
  EXPECT_DOUBLE_EQ(t.rows[0].t_c, 0.0);
  EXPECT_DOUBLE_EQ(t.rows[2].t_c, 2.0);
  EXPECT_DOUBLE_EQ(t.rows[3].t_c, 5.0);
  for (TableFormat f : {TableFormat::kMarkdown, TableFormat::kLatex})
    expect_golden(std::string("ablation.") + extension(f), format_table(t, f));
}

TEST(Table, CellsCarryIntervalsOverSeveralEpisodesAndPlainValuesForOne) {
  const auto rows = sample();
  const Table gen = build_table(rows, TableLayout::kComparison, {"corridor", ""});
  const TableRow& r = gen.rows[0];
  EXPECT_EQ(r.episodes, 5u);
  EXPECT_EQ(r.failed, 1u);
  EXPECT_EQ(r.collisions, 1u);
  EXPECT_NEAR(r.collision.hi, wilson_interval(1, 5).hi, 1e-12);
  EXPECT_NEAR(r.lat_vel_range.estimate, 1.12, 1e-12);
  const std::string md = format_table(build_table(rows, TableLayout::kComparison, {"paper", ""}), TableFormat::kMarkdown);
  EXPECT_THAT(md, HasSubstr("| YES | 2.27 | 3.67 |"));
  EXPECT_THAT(md, HasSubstr("(`tracker`)"));
  EXPECT_THROW(build_table(rows, TableLayout::kComparison, {"nosuch", ""}), InputError);
  EXPECT_THROW(build_table({rows[0]}, TableLayout::kAblation, {}), InputError);
}

TEST(Table, ClaimsAreComputedFromTheTables) {
  // Table I rows named like the paper's planners, with the paper's own numbers: every claim holds.
  std::vector<EpisodeRow> v = {row("control-tree", "paper", 0, true, 3.34, 7.34, 45.03),
                               row("mpc-best", "paper", 1, true, 2.27, 3.67, 19.84),
                               row("mpc-worst", "paper", 2, false, 3.04, 7.56, 21.15),
                               row("cmpc0", "paper", 3, false, 2.55, 7.01, 38.01),
                               row("cmpc", "paper", 4, false, 1.88, 3.65, 40.78)};
  const Table t1 = build_table(v, TableLayout::kComparison, {});
  const double tc_lvr[4] = {2.55, 2.34, 1.88, 2.22}, tc_pla[4] = {7.01, 4.74, 3.65, 5.28};
  const int steps[4] = {0, 4, 8, 20};
  std::vector<EpisodeRow> w;
  for (int i = 0; i < 4; ++i)
    w.push_back(row("cmpc", "paper", i, false, tc_lvr[i], tc_pla[i], 40, "{\"consensus_steps\": " + std::to_string(steps[i]) + "}"));
  const Table t2 = build_table(w, TableLayout::kAblation, {});
  const auto claims = evaluate_claims(&t1, &t2, "the paper's numbers");
  ASSERT_EQ(claims.sentences.size(), 6u);
  EXPECT_THAT(claims.sentences[0], HasSubstr("**Supported.**"));
  EXPECT_THAT(claims.sentences[1], HasSubstr("38.2% reduction"));
  EXPECT_THAT(claims.sentences[2], HasSubstr("51.7% reduction"));
  EXPECT_THAT(claims.sentences[3], HasSubstr("26.3% reduction"));
  EXPECT_THAT(claims.sentences[4], HasSubstr("47.9% reduction"));
  EXPECT_THAT(claims.sentences[5], HasSubstr("**supported**"));
  // A planner that got worse: not supported.
  v[4] = row("cmpc", "paper", 4, true, 3.5, 8.0, 40.0);
  const Table bad = build_table(v, TableLayout::kComparison, {});
  const auto c2 = evaluate_claims(&bad, nullptr, "x");
  EXPECT_THAT(c2.sentences[0], HasSubstr("**Not supported**"));
  EXPECT_THAT(c2.sentences[1], HasSubstr("**Not supported**"));
}

// Paired claims: cmpc 0.1 below mpc-worst on every one of five scenes whose values spread widely,
// so the two rows' intervals overlap, yet the scene-by-scene difference is 0.1 with zero spread.
// Hand values: d = 0.1 on every scene, mean 0.1, interval [0.1, 0.1].
TEST(Table, ReductionClaimsUsePairedDifferencesWhenEpisodesAreGiven) {
  std::vector<EpisodeRow> v;
  const double base[5] = {1.0, 2.0, 3.0, 4.0, 5.0};
  for (int k = 0; k < 5; ++k) {
    for (const char* planner : {"mpc-worst", "cmpc"}) {
      const double d = std::string(planner) == "cmpc" ? 0.1 : 0.0;
      EpisodeRow r = row(planner, "crossing", k, false, base[k] - d, 2.0 * base[k] - d, 1.0);
      r.scenario_hash = "scene" + std::to_string(k);
      v.push_back(r);
    }
  }
  const Table t = build_table(v, TableLayout::kComparison, {});
  const auto unpaired = evaluate_claims(&t, nullptr, "five scenes");
  EXPECT_THAT(unpaired.sentences[1], HasSubstr("**Not clearly supported**: the direction agrees but the 95% intervals overlap."));
  const auto paired = evaluate_claims(&t, nullptr, "five scenes", &v);
  EXPECT_THAT(paired.sentences[1], HasSubstr("Paired over the 5 scenes both ran, mpc-worst − cmpc = 0.10 (95% CI 0.10 to 0.10)"));
  EXPECT_THAT(paired.sentences[1], HasSubstr("**Supported** in direction"));
  // cmpc0 is absent: that claim cannot be evaluated, paired or not.
  EXPECT_THAT(paired.sentences[3], HasSubstr("**Cannot be evaluated"));
  // A scene-by-scene increase that excludes 0 is said so.
  for (auto& r : v)
    if (r.planner == "cmpc")
      for (auto& [k, m] : r.metrics)
        if (k == "lat_vel_range") m += 0.2;  // now cmpc is 0.1 above mpc-worst on every scene
  const Table worse = build_table(v, TableLayout::kComparison, {});
  EXPECT_THAT(evaluate_claims(&worse, nullptr, "five scenes", &v).sentences[1],
              HasSubstr("**Not supported**: `cmpc` is higher, and the paired interval excludes 0."));
}

}  // namespace
}  // namespace occnav
