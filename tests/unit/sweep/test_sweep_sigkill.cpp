// An interrupted sweep loses nothing (issue 8): `occnav sweep` on a small tracker suite is killed
// with SIGKILL part-way, run again with the same command, and its database then holds the same
// cases with the same metrics (timing columns excluded) as an uninterrupted run.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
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

extern char** environ;

namespace occnav {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

pid_t spawn_occnav(const std::vector<std::string>& args, const fs::path& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<std::string> all = {OCCNAV_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, OCCNAV_BINARY, &actions, nullptr, argv.data(), environ) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

// Exit code, or 128 + signal.
int wait_for(pid_t pid) {
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}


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
  const pid_t ref = spawn_occnav({"sweep", suite, "--out", dir.file("ref"), "--jobs", "2", "--quiet"}, log);
  ASSERT_GT(ref, 0);
  ASSERT_EQ(wait_for(ref), 0);
  const double full_s = std::chrono::duration<double>(Clock::now() - t0).count();
  const std::string ref_db = dir.file("ref/kill.db");
  const auto want = test::comparable_rows(ref_db);
  ASSERT_EQ(want.size(), 600u);

  // Killed part-way: poll the database until some (not all) episodes are in, then SIGKILL.
  const std::string part_db = dir.file("part/kill.db");
  const pid_t victim = spawn_occnav({"sweep", suite, "--out", dir.file("part"), "--jobs", "2", "--quiet"}, log);
  ASSERT_GT(victim, 0);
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
  ::kill(victim, SIGKILL);
  const int code = wait_for(victim);
  if (code == 0) GTEST_SKIP() << "the sweep finished before it could be killed (" << full_s << " s)";
  EXPECT_EQ(code, 128 + SIGKILL);
  const std::size_t after_kill = test::comparable_rows(part_db).size();
  EXPECT_LT(after_kill, want.size());

  // Resume with the same command: it finishes the rest, and the database equals the reference.
  const pid_t again = spawn_occnav({"sweep", suite, "--out", dir.file("part"), "--jobs", "2", "--quiet"}, log);
  ASSERT_GT(again, 0);
  ASSERT_EQ(wait_for(again), 0);
  EXPECT_EQ(test::comparable_rows(part_db), want);
  std::printf("sigkill test: uninterrupted %.2f s, %zu of %zu episodes stored when killed\n", full_s, after_kill,
              want.size());
}

}  // namespace
}  // namespace occnav
