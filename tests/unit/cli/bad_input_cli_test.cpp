// The bad-input corpus through the real binary (issue 8): `occnav validate` and `occnav run` on
// every bad scenario in tests/data/bad/, `occnav validate` and `occnav sweep --out DIR` on every
// bad suite in tests/data/bad/suites/, plus a folder, a missing file and a 17 MiB file written at
// run time. Each must exit with code 2 (not a signal), name the file (and the line the file's
// "# expect-line:" header gives), write nothing into the output folder, and finish within a
// second (more under sanitizers).
#include <fcntl.h>
#include <gtest/gtest.h>
#include "occnav_process.hpp"
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define OCCNAV_TEST_UNDER_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define OCCNAV_TEST_UNDER_ASAN 1
#endif
#ifdef OCCNAV_TEST_UNDER_ASAN
constexpr double kTimeLimitS = 8.0;  // sanitizers slow the binary several times
#else
constexpr double kTimeLimitS = 1.0;
#endif
// On a contended machine (parallel CTest, other builds) wall time is not the program's: a run
// over kTimeLimitS of wall time still passes when its own CPU time (user + system) is under
// kTimeLimitS and the wall time under kContendedWallS.
constexpr double kContendedWallS = 6.0 * kTimeLimitS;

const fs::path kBad = fs::path(OCCNAV_TEST_DATA) / "bad";

struct Outcome {
  int exit_code = -1;  // -1: did not exit normally
  int signal = 0;      // the signal that ended it, 0 if none
  double seconds = 0.0;      // wall time, steady_clock
  double cpu_seconds = 0.0;  // the child's user + system time
  std::string text;          // stdout and stderr
};

class BadInputCli : public occnav::testing::TempDirTest {
 protected:
  BadInputCli() : TempDirTest("badcli") {}

  // Runs the binary with an argument vector (posix_spawn, no shell), timed with steady_clock.
  Outcome run(const std::vector<std::string>& args) {
    const occnav::testing::ProcessResult r = occnav::testing::run_occnav(args, dir_);
    if (!r.spawned) ADD_FAILURE() << "posix_spawn failed for " << OCCNAV_BINARY;
    return {r.exit_code, r.signal, r.seconds, r.cpu_seconds, r.text};
  }

  // The "# expect-line: N" header of a corpus file, 0 when absent (or binary).
  static int expected_line(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::string line;
    for (int i = 0; i < 8 && std::getline(in, line); ++i)
      if (line.rfind("# expect-line: ", 0) == 0) return std::stoi(line.substr(15));
    return 0;
  }

  // One rejection: exit 2, no signal, quick, names the file (and line), output folder untouched.
  void expect_rejected(const std::vector<std::string>& args, const std::string& file, int line,
                       const fs::path& out_dir) {
    const Outcome o = run(args);
    std::string cmd;
    for (const auto& a : args) cmd += " " + a;
    SCOPED_TRACE("occnav" + cmd);
    EXPECT_EQ(o.signal, 0) << "killed by signal " << o.signal << "\n" << o.text;
    EXPECT_EQ(o.exit_code, 2) << o.text;
    EXPECT_NE(o.text.find(file), std::string::npos) << "message does not name " << file << ":\n" << o.text;
    if (line > 0) {
      const std::string at = file + ":" + std::to_string(line) + ":";
      EXPECT_NE(o.text.find(at), std::string::npos) << "message does not name " << at << ":\n" << o.text;
    }
    const bool quick = o.seconds < kTimeLimitS || (o.cpu_seconds < kTimeLimitS && o.seconds < kContendedWallS);
    EXPECT_TRUE(quick) << "took " << o.seconds << " s wall, " << o.cpu_seconds << " s CPU";
    EXPECT_TRUE(o.text.find("internal error") == std::string::npos) << o.text;
    EXPECT_FALSE(fs::exists(out_dir)) << "wrote " << out_dir;
  }

  void scenario_rejected(const std::string& file, int line = 0) {
    const fs::path out = dir_ / "out";
    expect_rejected({"validate", file}, file, line, out);
    expect_rejected({"run", file, "--planner", "tracker", "--out", out.string()}, file, line, out);
  }

  void suite_rejected(const std::string& file, int line = 0) {
    const fs::path out = dir_ / "out";
    expect_rejected({"validate", file}, file, line, out);
    expect_rejected({"sweep", file, "--out", out.string(), "--quiet"}, file, line, out);
  }

  static std::vector<fs::path> yaml_files(const fs::path& folder) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(folder))
      if (e.path().extension() == ".yaml") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
  }

};

TEST_F(BadInputCli, EveryBadScenarioIsRejectedByValidateAndRun) {
  const auto files = yaml_files(kBad);
  ASSERT_GE(files.size(), 40u);
  for (const auto& f : files) {
    SCOPED_TRACE(f.filename().string());
    scenario_rejected(f.string(), expected_line(f));
  }
}

TEST_F(BadInputCli, EveryBadSuiteIsRejectedByValidateAndSweep) {
  const auto files = yaml_files(kBad / "suites");
  ASSERT_GE(files.size(), 15u);
  for (const auto& f : files) {
    SCOPED_TRACE(f.filename().string());
    suite_rejected(f.string(), expected_line(f));
  }
}

TEST_F(BadInputCli, AFolderIsRejected) {
  scenario_rejected(kBad.string());
  suite_rejected((kBad / "suites").string());
}

TEST_F(BadInputCli, AMissingFileIsRejected) {
  const std::string missing = (dir_ / "no-such-file.yaml").string();
  scenario_rejected(missing);
  suite_rejected(missing);
}

TEST_F(BadInputCli, AVeryLargeFileIsRejectedQuickly) {
  // 17 MiB: a valid-looking start, then a long comment (over the 16 MiB input limit).
  const fs::path big = dir_ / "big.yaml";
  {
    std::ofstream out(big, std::ios::binary);
    out << "name: big\nplanners: [tracker]\nscenarios: [a.yaml]\n";
    const std::string line = "# " + std::string(1022, 'x') + "\n";
    for (int i = 0; i < 17 * 1024; ++i) out << line;
  }
  ASSERT_GT(fs::file_size(big), 16u * 1024u * 1024u);
  scenario_rejected(big.string());
  suite_rejected(big.string());
}

TEST_F(BadInputCli, ManyObstaclesUnderTheByteLimitAreRejectedQuickly) {
  // 10001 obstacles (limit 10000), about 400 KiB of text.
  const fs::path many = dir_ / "many.yaml";
  {
    std::ofstream out(many);
    out << "name: many\nrobot:\n  start: {x: 0, y: 0, theta_deg: 0}\n  goal: {x: 20, y: 0}\nobstacles:\n";
    for (int i = 0; i < 10001; ++i) out << "  - {name: b" << i << ", center: [" << 30 + i << ", 5]}\n";
  }
  scenario_rejected(many.string(), 0);
}

}  // namespace
