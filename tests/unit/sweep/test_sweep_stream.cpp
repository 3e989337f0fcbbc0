// Sweeps that never hold their cases (issue 15): run_sweep walks the shard's case indices and
// decodes each case from its index when its turn comes. Counted, not timed: how many cases were
// decoded and resolved before and while the shard ran, and the bytes in use.
#include <gtest/gtest.h>
#include <malloc.h>

#include <atomic>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "sweep_test_util.hpp"

namespace occnav {
namespace {

const std::string kCorridor = std::string(OCCNAV_SOURCE_DIR) + "/scenarios/corridor.yaml";

// 1 scenario × 1 planner × 10 grid values × 100000 seeds = 10^6 cases, ten times the number a
// sweep used to hold in memory.
std::string million_cases_yaml() {
  return "name: million\nplanners: [tracker]\nscenarios:\n  - file: " + kCorridor +
         "\nseeds: {from: 1, to: 100000}\ngrid:\n  planner.lookahead: [1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0, "
         "5.5]\n";
}

SweepOptions fake_options(std::atomic<int>* calls) {
  SweepOptions o;
  o.jobs = 2;
  o.episode = [calls](const Scenario& s, const EpisodeOptions& eo) {
    ++*calls;
    return test::fake_episode(s, eo);
  };
  return o;
}

TEST(SweepStream, AMillionCaseGridsShardDecodesOnlyItsOwnCases) {
  test::TempDir dir;
  const Suite suite = load_suite_text(million_cases_yaml(), "million.yaml");
  const std::size_t before = mallinfo2().uordblks;
  const SuiteCases cases(suite);
  ASSERT_EQ(cases.size(), 1000000u);
  // Identity and checks without resolving every case: one case for the scene source and planner,
  // plus one for each further grid value.
  const SuiteIdentity id = identify_suite(cases);
  EXPECT_FALSE(id.every_case_resolved);
  EXPECT_EQ(id.resolved, 1u + 9u);
  std::atomic<int> calls{0};
  SweepOptions o = fake_options(&calls);
  o.shard = Shard::parse("0/100000");
  std::size_t peak = 0;
  o.on_progress = [&](const SweepProgress&) { peak = std::max(peak, static_cast<std::size_t>(mallinfo2().uordblks)); };
  const SweepSummary s = run_sweep(suite, cases, id, dir.file("m.db"), o);
  EXPECT_EQ(s.cases, 1000000u);
  EXPECT_EQ(s.in_shard, 10u);
  EXPECT_EQ(s.ran, 10u);
  EXPECT_EQ(s.decoded, 10u);  // the shard's ten cases, no other
  EXPECT_EQ(calls.load(), 10);
  // Memory: the scenario, the suite and the database's pages, not 10^6 cases (eager: ~2 GB).
  EXPECT_LT(peak - std::min(peak, before), 8u << 20) << "bytes in use grew by " << (peak - before);
  // Exactly cases 0, 100000, ..., 900000, each the case SuiteCases gives for that index.
  const auto rows = ResultsDb::open_existing(dir.file("m.db")).episodes();
  ASSERT_EQ(rows.size(), 10u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::uint64_t k = 100000u * i;
    EXPECT_EQ(rows[i].case_index, static_cast<std::int64_t>(k));
    const SweepCase c = cases.at(k);
    EXPECT_EQ(rows[i].case_id, c.id);
    EXPECT_EQ(rows[i].seed, 1 + k % 100000);  // seeds are the fastest digit
    EXPECT_EQ(rows[i].grid_json, "{\"lookahead\":\"" + suite.grid[0].values[k / 100000] + "\"}");
  }
}

TEST(SweepStream, ResumeOfAHugeShardIsExact) {
  test::TempDir dir;
  const Suite suite = load_suite_text(million_cases_yaml(), "million.yaml");
  const SuiteCases cases(suite);
  const SuiteIdentity id = identify_suite(cases);
  std::atomic<int> calls{0};
  SweepOptions o = fake_options(&calls);
  o.shard = Shard::parse("3/100000");
  run_sweep(suite, cases, id, dir.file("full.db"), o);
  SweepOptions cut = o;
  cut.max_episodes = 4;  // an interrupted run
  const SweepSummary a = run_sweep(suite, cases, id, dir.file("part.db"), cut);
  EXPECT_TRUE(a.interrupted);
  EXPECT_EQ(a.ran, 4u);
  const SweepSummary b = run_sweep(suite, cases, id, dir.file("part.db"), o);
  EXPECT_FALSE(b.interrupted);
  EXPECT_EQ(b.skipped, 4u);
  EXPECT_EQ(b.ran, 6u);
  EXPECT_EQ(b.decoded, 10u);
  EXPECT_EQ(test::comparable_rows(dir.file("part.db")), test::comparable_rows(dir.file("full.db")));
  // A different shard of the same suite: same identity, so one database is refused nothing.
  EXPECT_EQ(ResultsDb::open_existing(dir.file("part.db")).suite_hash(), id.hash);
}

TEST(SweepStream, SmallSuitesKeepTheirIdentityAndRunAsBefore) {
  // Up to kMaxResolvedSuiteCases the identity is suite_hash of every id (so databases and
  // baselines written before keep matching): the quick gate's suite against its baseline.
  const Suite quick = load_suite_file(std::string(OCCNAV_SOURCE_DIR) + "/scenarios/suites/quick.yaml");
  const SuiteCases qc(quick);
  const SuiteIdentity qid = identify_suite(qc);
  EXPECT_TRUE(qid.every_case_resolved);
  EXPECT_EQ(qid.resolved, qc.size());
  EXPECT_EQ(qid.hash, suite_hash(expand_suite(quick)));
  std::ifstream in(std::string(OCCNAV_SOURCE_DIR) + "/baselines/quick.json");
  const nlohmann::json baseline = nlohmann::json::parse(in);
  EXPECT_EQ(qid.hash, baseline.at("suite_hash").get<std::string>());

  // The streamed run gives the database the eager run gives, interrupted and resumed or not.
  test::TempDir dir;
  const Suite tiny = load_suite_text(test::tiny_suite_yaml(3), "tiny.yaml");
  const SuiteCases tc(tiny);
  const SuiteIdentity tid = identify_suite(tc);
  std::atomic<int> calls{0};
  run_sweep(tiny, expand_suite(tiny), dir.file("eager.db"), fake_options(&calls));
  SweepOptions cut = fake_options(&calls);
  cut.max_episodes = 5;
  EXPECT_TRUE(run_sweep(tiny, tc, tid, dir.file("lazy.db"), cut).interrupted);
  const SweepSummary rest = run_sweep(tiny, tc, tid, dir.file("lazy.db"), fake_options(&calls));
  EXPECT_EQ(rest.skipped, 5u);
  EXPECT_EQ(rest.ran, tc.size() - 5);
  EXPECT_EQ(test::comparable_rows(dir.file("lazy.db")), test::comparable_rows(dir.file("eager.db")));
}

TEST(SweepStream, StructuralChecksOfHugeSuites) {
  // Grid values a planner reads as one value: refused, naming the value's place.
  std::string dup = million_cases_yaml();
  dup.replace(dup.find("[1.0, 1.5"), 9, "[1.0, 1  ");
  try {
    identify_suite(SuiteCases(load_suite_text(dup, "dup.yaml")));
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("dup.yaml:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("same value as an earlier one"), std::string::npos) << e.what();
  }
  // A grid value out of the parameter's range, though only the 9th value's cases have it.
  std::string bad = million_cases_yaml();
  bad.replace(bad.find("5.5]"), 4, "-1.0]");
  EXPECT_THROW(identify_suite(SuiteCases(load_suite_text(bad, "bad.yaml"))), InputError);
  // The same scenario file twice.
  std::string twice = million_cases_yaml();
  twice.replace(twice.find("\nseeds:"), 0, "\n  - file: " + kCorridor);
  EXPECT_THROW(identify_suite(SuiteCases(load_suite_text(twice, "twice.yaml"))), InputError);
  // The description identifies the suite: the same from another path, another with a changed value.
  const auto h = [](const std::string& y, const std::string& f) {
    return identify_suite(SuiteCases(load_suite_text(y, f))).hash;
  };
  std::string other = million_cases_yaml();
  other.replace(other.find("5.5]"), 4, "5.75]");
  EXPECT_EQ(h(million_cases_yaml(), "a.yaml"), h(million_cases_yaml(), "elsewhere/b.yaml"));
  EXPECT_NE(h(million_cases_yaml(), "a.yaml"), h(other, "a.yaml"));
}

}  // namespace
}  // namespace occnav
