// Interrupting a sweep (issue 15, items 6, 7, 12): the stop flag a signal sets ends in-flight
// episodes at their next control step, they are not stored, and the resumed sweep equals an
// uninterrupted one; through the binary, SIGINT stops a sweep of long episodes within moments and
// a second signal ends it at once. A database file that is another program's SQLite database is
// refused, untouched.
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "occnav/core/error.hpp"
#include "occnav/sweep/results_db.hpp"
#include "occnav/sweep/sweep.hpp"
#include "sweep_test_util.hpp"

namespace occnav {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

TEST(SweepSignals, AStopMidEpisodeStoresNothingOfItAndResumeIsExact) {
  test::TempDir dir;
  const std::string file = dir.write("tiny.yaml", test::tiny_suite_yaml(2, "[1]"));
  const Suite suite = load_suite_file(file);
  const auto cases = expand_suite(suite);
  ASSERT_EQ(cases.size(), 4u);

  SweepOptions ref_opt;
  ref_opt.jobs = 1;
  run_sweep(suite, cases, dir.file("ref.db"), ref_opt);
  const auto want = test::comparable_rows(dir.file("ref.db"));
  ASSERT_EQ(want.size(), 4u);

  // The second episode raises the flag at its 15th control step, as a signal handler would.
  std::atomic<bool> stop{false};
  std::atomic<int> episodes{0}, steps_after_stop{0};
  SweepOptions o;
  o.jobs = 1;
  o.stop = &stop;
  o.episode = [&](const Scenario& s, const EpisodeOptions& eo_in) {
    EpisodeOptions eo = eo_in;
    const int n = ++episodes;
    int step = 0;
    eo.on_step = [&, n](const RecordedStep&) {
      if (stop.load()) ++steps_after_stop;
      if (n == 2 && ++step == 15) stop = true;
    };
    return run_episode(s, eo);
  };
  const SweepSummary cut = run_sweep(suite, cases, dir.file("part.db"), o);
  EXPECT_TRUE(cut.interrupted);
  EXPECT_EQ(episodes.load(), 2);          // no episode started after the stop
  EXPECT_LE(steps_after_stop.load(), 1);  // the episode in flight stopped at its next control step
  const auto part = test::comparable_rows(dir.file("part.db"));
  ASSERT_EQ(part.size(), 1u);  // the cut episode is not stored, as ok nor as failed
  EXPECT_EQ(part.front(), want.front());
  // The database is left out of WAL mode even when interrupted.
  EXPECT_FALSE(fs::exists(dir.file("part.db") + "-wal"));

  SweepOptions resume;
  resume.jobs = 1;
  run_sweep(suite, cases, dir.file("part.db"), resume);
  EXPECT_EQ(test::comparable_rows(dir.file("part.db")), want);
}

TEST(SweepSignals, ASweepRefusesADatabaseOfAnotherProgram) {
  test::TempDir dir;
  const std::string db_path = dir.file("tiny.db");
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(db_path.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "CREATE TABLE contacts (name TEXT); INSERT INTO contacts VALUES ('ada');", nullptr,
                         nullptr, nullptr),
            SQLITE_OK);
  sqlite3_close(db);
  std::ifstream in(db_path, std::ios::binary);
  std::stringstream before;
  before << in.rdbuf();
  in.close();

  const Suite suite = load_suite_text(test::tiny_suite_yaml(1, "[1]"), dir.file("tiny.yaml"));
  const auto cases = expand_suite(suite);
  try {
    run_sweep(suite, cases, db_path, SweepOptions{});
    FAIL() << "a foreign database was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("contacts"), std::string::npos) << e.what();
  }
  std::ifstream again(db_path, std::ios::binary);
  std::stringstream after;
  after << again.rdbuf();
  EXPECT_EQ(after.str(), before.str());
  EXPECT_THROW(ResultsDb::open_existing(db_path), InputError);
}

// Long cmpc episodes whose length does not hang on the planner's speed: at v_ref 0.1 m/s the robot
// covers 300 of a 400 m route in its 3000 s time limit, 30000 control steps of a 48-step horizon
// and 3·10⁵ physics steps at 1000 Hz (about 6 s of wall time in Release, measured), far longer than
// the moments the test waits. (A 400 m corridor at the default v_ref once took 0.3 s, and an
// episode was stored before the signal came.)
std::string long_suite(const test::TempDir& dir) {
  const std::string scene =
      "robot: {v_ref: 0.1, start: {x: 0, y: 0}, goal: {x: 400, y: 0}}\n"
      "obstacles:\n  - {name: a, center: [40, 3]}\n  - {name: b, center: [80, -3]}\n"
      "sim: {time_limit: 3000, physics_rate: 1000}\n";
  dir.write("slow-1.yaml", "name: slow-1\n" + scene);
  dir.write("slow-2.yaml", "name: slow-2\n" + scene);
  return dir.write("long.yaml",
                   "name: long\nplanners: [cmpc]\nscenarios: [slow-1.yaml, slow-2.yaml]\nseeds: [1]\n"
                   "planner_params: {cmpc: {horizon_steps: 48}}\n");
}

TEST(SweepSignals, SigintStopsInFlightEpisodesAtOnceAndASecondSignalEndsTheProcess) {
  test::TempDir dir;
  const std::string suite = long_suite(dir);
  const fs::path log = dir.path / "log.txt";
  for (int second : {0, 1}) {
    const std::string out = dir.file(second ? "b" : "a");
    const auto sweep = test::start_occnav({"sweep", suite, "--out", out, "--jobs", "2", "--quiet"}, log);
    ASSERT_TRUE(sweep->started()) << sweep->error();
    // Wait until the episodes are under way (the database exists), then a little more.
    const auto deadline = Clock::now() + std::chrono::seconds(20);
    while (!fs::exists(out + "/long.db") && Clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    const auto t0 = Clock::now();
    sweep->signal(SIGINT);
    if (second) sweep->signal(SIGINT);
    const int code = sweep->wait().code();
    const double took = std::chrono::duration<double>(Clock::now() - t0).count();
    if (second) {
      // The first signal's handler reset itself: the second ends the process (or it had stopped).
      EXPECT_TRUE(code == 128 + SIGINT || code == 130) << code;
    } else {
      EXPECT_EQ(code, 130);
      EXPECT_LT(took, 3.0) << "a sweep took " << took << " s to stop after SIGINT";
      // Nothing of the cut episodes was stored.
      EXPECT_EQ(ResultsDb::open_existing(out + "/long.db").episodes().size(), 0u);
    }
  }
}

}  // namespace
}  // namespace occnav
