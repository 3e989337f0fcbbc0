// An interrupted sweep loses nothing (issue 8): `occnav sweep` on a small tracker suite is killed
// with SIGKILL part-way, run again with the same command, and its database then holds the same
// cases with the same metrics (timing columns excluded) as an uninterrupted run.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "occnav/sweep/results_db.hpp"
#include "sweep_test_util.hpp"

namespace occnav {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

TEST(SweepSigkill, KilledAndResumedEqualsUninterrupted) {
  test::TempDir dir;
  // Tracker on tiny generated corridors: 25 scenes x 2 grid points x 12 seeds = 600 episodes (~2-3 s).
  const std::string suite = dir.write("kill.yaml",
                                      "name: kill\n"
                                      "planners: [tracker]\n"
                                      "scenarios:\n"
                                      "  - generate: {count: 25, first_seed: 3, params: {length: 18, width: 6, "
                                      "density: 0.1, movers: 1, time_limit: 6}}\n"
                                      "seeds: {from: 1, to: 12}\n"
                                      "grid:\n"
                                      "  planner.lookahead: [1.0, 2.0]\n");
  const fs::path log = dir.path / "log.txt";

  // Uninterrupted reference run, timed.
  const auto t0 = Clock::now();
  const auto ref = test::start_occnav({"sweep", suite, "--out", dir.file("ref"), "--jobs", "2", "--quiet"}, log);
  ASSERT_TRUE(ref->started()) << ref->error();
  ASSERT_EQ(ref->wait().code(), 0);
  const double full_s = std::chrono::duration<double>(Clock::now() - t0).count();
  const std::string ref_db = dir.file("ref/kill.db");
  const auto want = test::comparable_rows(ref_db);
  ASSERT_EQ(want.size(), 600u);

  // Killed part-way: poll the database until some (not all) episodes are in, then SIGKILL.
  const std::string part_db = dir.file("part/kill.db");
  const auto victim = test::start_occnav({"sweep", suite, "--out", dir.file("part"), "--jobs", "2", "--quiet"}, log);
  ASSERT_TRUE(victim->started()) << victim->error();
  const auto deadline = Clock::now() + std::chrono::duration<double>(std::max(10.0, 5 * full_s));
  std::size_t seen = 0;
  while (Clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    if (!fs::exists(part_db)) continue;
    try {
      seen = ResultsDb::open_existing(part_db).episodes().size();
    } catch (const std::exception&) {
      continue;  // the database is being created
    }
    if (seen >= 150) break;
  }
  victim->signal(SIGKILL);
  const int code = victim->wait().code();
  if (code == 0) GTEST_SKIP() << "the sweep finished before it could be killed (" << full_s << " s)";
  EXPECT_EQ(code, 128 + SIGKILL);
  const std::size_t after_kill = test::comparable_rows(part_db).size();
  EXPECT_LT(after_kill, want.size());

  // Resume with the same command: it finishes the rest, and the database equals the reference.
  const auto again = test::start_occnav({"sweep", suite, "--out", dir.file("part"), "--jobs", "2", "--quiet"}, log);
  ASSERT_TRUE(again->started()) << again->error();
  ASSERT_EQ(again->wait().code(), 0);
  EXPECT_EQ(test::comparable_rows(part_db), want);
  std::printf("sigkill test: uninterrupted %.2f s, %zu of %zu episodes stored when killed\n", full_s, after_kill,
              want.size());
}

}  // namespace
}  // namespace occnav
