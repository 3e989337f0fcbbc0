// Sweeps into the results database: resume after an interruption gives the same database as an
// uninterrupted run; merged shards equal an unsharded run case for case; failures are stored
// with their reason; databases of other suites are refused; a real episode with the tracker.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

#include "occnav/report/check.hpp"
#include "sweep_test_util.hpp"

namespace occnav {
namespace {

using ::testing::HasSubstr;
using test::TempDir;


struct Fixture : ::testing::Test {
  TempDir dir;
  Suite suite = load_suite_text(test::tiny_suite_yaml(4), "tiny.yaml");
  std::vector<SweepCase> cases = expand_suite(suite);
  SweepOptions fake(int jobs = 2) {
    SweepOptions o;
    o.jobs = jobs;
    o.episode = test::fake_episode;
    return o;
  }
};

TEST_F(Fixture, ResumeAfterInterruptionGivesTheSameDatabase) {
  const std::string full = dir.file("full.db"), part = dir.file("part.db");
  const SweepSummary a = run_sweep(suite, cases, full, fake());
  EXPECT_EQ(a.ran, cases.size());
  EXPECT_FALSE(a.interrupted);
  // Interrupted after 5 episodes, then re-run: the second run does only the rest.
  SweepOptions o = fake();
  o.max_episodes = 5;
  const SweepSummary b1 = run_sweep(suite, cases, part, o);
  EXPECT_TRUE(b1.interrupted);
  EXPECT_EQ(b1.ran, 5u);
  const SweepSummary b2 = run_sweep(suite, cases, part, fake());
  EXPECT_EQ(b2.skipped, 5u);
  EXPECT_EQ(b2.ran, cases.size() - 5);
  EXPECT_EQ(test::comparable_rows(full), test::comparable_rows(part));
  // A third run has nothing to do.
  EXPECT_EQ(run_sweep(suite, cases, part, fake()).ran, 0u);
  EXPECT_EQ(ResultsDb::open_existing(part).experiments().size(), 3u);
}

TEST_F(Fixture, MergedShardsEqualAnUnshardedRun) {
  const std::string full = dir.file("full.db");
  run_sweep(suite, cases, full, fake(1));
  std::vector<std::string> shards;
  std::size_t total = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    SweepOptions o = fake(2);
    o.shard = Shard{i, 3};
    shards.push_back(dir.file("shard" + std::to_string(i) + ".db"));
    const SweepSummary s = run_sweep(suite, cases, shards.back(), o);
    EXPECT_EQ(s.in_shard, s.ran);
    total += s.ran;
  }
  EXPECT_EQ(total, cases.size());
  const std::string merged = dir.file("merged.db");
  EXPECT_EQ(merge_databases(merged, shards, false), cases.size());
  EXPECT_EQ(test::comparable_rows(full), test::comparable_rows(merged));
  EXPECT_EQ(ResultsDb::open_existing(merged).suite_hash(), suite_hash(cases));
  // An existing output is not replaced without force.
  EXPECT_THROW(merge_databases(merged, shards, false), InputError);
  EXPECT_NO_THROW(merge_databases(merged, shards, true));
}

TEST_F(Fixture, MergeRefusesDifferentSuites) {
  run_sweep(suite, cases, dir.file("a.db"), fake());
  const Suite other = load_suite_text(test::tiny_suite_yaml(2), "other.yaml");
  run_sweep(other, expand_suite(other), dir.file("b.db"), fake());
  try {
    merge_databases(dir.file("m.db"), {dir.file("a.db"), dir.file("b.db")}, false);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("different suites"));
  }
  EXPECT_FALSE(std::filesystem::exists(dir.file("m.db")));
  // And a sweep refuses a database of another suite.
  EXPECT_THROW(run_sweep(other, expand_suite(other), dir.file("a.db"), fake()), InputError);
}

TEST_F(Fixture, FailuresAreStoredWithTheirReasonAndTheSweepGoesOn) {
  SweepOptions o = fake();
  o.episode = [](const Scenario& s, const EpisodeOptions& eo) {
    if (s.name == "corridor-8") throw std::runtime_error("solver exploded");
    EpisodeResult r = test::fake_episode(s, eo);
    if (s.name == "corridor-9") r.status = "error: wall-clock limit of 60 s exceeded";
    return r;
  };
  const SweepSummary s = run_sweep(suite, cases, dir.file("f.db"), o);
  EXPECT_EQ(s.ran, cases.size());
  EXPECT_EQ(s.failed, 8u);  // two scenes × 2 grid × 2 seeds
  std::size_t thrown = 0, limit = 0;
  for (const auto& r : ResultsDb::open_existing(dir.file("f.db")).episodes()) {
    if (r.scenario == "corridor-8") {
      EXPECT_EQ(r.status, "failed");
      EXPECT_THAT(r.error, HasSubstr("solver exploded"));
      ++thrown;
    } else if (r.scenario == "corridor-9") {
      EXPECT_EQ(r.status, "failed");
      EXPECT_THAT(r.error, HasSubstr("wall-clock"));
      ++limit;
    } else {
      EXPECT_EQ(r.status, "ok");
    }
  }
  EXPECT_EQ(thrown, 4u);
  EXPECT_EQ(limit, 4u);
  // Failed cases count as finished; --retry-failed runs them again.
  EXPECT_EQ(run_sweep(suite, cases, dir.file("f.db"), fake()).ran, 0u);
  SweepOptions retry = fake();
  retry.retry_failed = true;
  EXPECT_EQ(run_sweep(suite, cases, dir.file("f.db"), retry).ran, 8u);
}

TEST_F(Fixture, RealEpisodesWithTheTracker) {
  const Suite one = load_suite_text(test::tiny_suite_yaml(1, "[1]"), "real.yaml");
  const auto c = expand_suite(one);
  SweepOptions o;
  o.jobs = 2;
  const std::string db = dir.file("real.db");
  const SweepSummary s = run_sweep(one, c, db, o);
  EXPECT_EQ(s.ran, 2u);
  const auto rows = ResultsDb::open_existing(db).episodes();
  ASSERT_EQ(rows.size(), 2u);
  for (const auto& r : rows) {
    EXPECT_EQ(r.status, "ok") << r.error;
    EXPECT_GT(r.metric("steps"), 0.0);
    EXPECT_GT(r.metric("path_length"), 1.0);
    EXPECT_THAT(r.params_json, HasSubstr("\"lookahead\""));
  }
  // Deterministic: the same again, with one thread.
  o.jobs = 1;
  run_sweep(one, c, dir.file("real1.db"), o);
  EXPECT_EQ(test::comparable_rows(db), test::comparable_rows(dir.file("real1.db")));
}

TEST_F(Fixture, CheckPassesOnEqualAndFailsOnWorse) {
  const std::string db = dir.file("base.db");
  run_sweep(suite, cases, db, fake());
  const nlohmann::json baseline = make_baseline(ResultsDb::open_existing(db), default_rules());
  const CheckReport same = check_results(ResultsDb::open_existing(db), baseline, "b.json");
  EXPECT_EQ(same.regressions, 0) << format_check(same, true);
  // Worse: 20% larger lateral velocity range everywhere, and a new collision.
  const std::string worse_db = dir.file("worse.db");
  SweepOptions o = fake();
  o.episode = [](const Scenario& s, const EpisodeOptions& eo) {
    EpisodeResult r = test::fake_episode(s, eo);
    r.metrics.lat_vel_range *= 1.2;
    if (s.name == "corridor-7") r.metrics.collision = true;
    return r;
  };
  run_sweep(suite, cases, worse_db, o);
  const CheckReport worse = check_results(ResultsDb::open_existing(worse_db), baseline, "b.json");
  EXPECT_GT(worse.regressions, 0);
  const std::string text = format_check(worse, false);
  EXPECT_THAT(text, HasSubstr("lat_vel_range"));
  EXPECT_THAT(text, HasSubstr("regression"));
  const std::string junit = check_junit(worse, "tiny");
  EXPECT_THAT(junit, HasSubstr("<failure"));
  EXPECT_THAT(junit, HasSubstr("<testsuites"));
  // Better is not a regression; solve times are reported, not gated.
  o.episode = [](const Scenario& s, const EpisodeOptions& eo) {
    EpisodeResult r = test::fake_episode(s, eo);
    r.metrics.lat_vel_range *= 0.5;
    r.metrics.solve_ms_mean *= 10.0;
    return r;
  };
  run_sweep(suite, cases, dir.file("better.db"), o);
  EXPECT_EQ(check_results(ResultsDb::open_existing(dir.file("better.db")), baseline, "b.json").regressions, 0);
}

TEST(Baseline, MalformedRulesAreInputErrors) {
  nlohmann::json b = {{"format", "occnav-baseline/1"}, {"rules", {{"collision", {{"direction", "down"}}}}}};
  EXPECT_THROW(baseline_rules(b, "b.json"), InputError);
  b["rules"] = {{"collision", {{"rel_tol", -1}}}};
  EXPECT_THROW(baseline_rules(b, "b.json"), InputError);
  b["format"] = "x";
  EXPECT_THROW(baseline_rules(b, "b.json"), InputError);
}

}  // namespace
}  // namespace occnav
