// Runs the built occnav binary from a test through occnav::Process (an argument vector, never a
// shell), stdin from /dev/null, stdout and stderr captured together, wall and CPU time measured.
// Shared by every CLI test; OCCNAV_BINARY is the path CMake gives the test executable.
#pragma once

#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "occnav/core/process.hpp"

namespace occnav::testing {

struct ProcessResult {
  bool spawned = false;      // the binary started
  int exit_code = -1;        // -1: did not exit normally
  int signal = 0;            // the signal that ended it, 0 if none
  double seconds = 0.0;      // wall time, steady_clock
  double cpu_seconds = 0.0;  // the child's user + system time
  std::string text;          // stdout and stderr together

  // Shell-style status: the exit code, or 128 + signal.
  int code() const { return signal != 0 ? 128 + signal : exit_code; }
};

// Runs occnav with `args`. With `chdir_into`, the child runs in `work_dir`. `extra_env`
// ("NAME=value" entries) is added
// to this process's environment for the child.
inline ProcessResult run_occnav(const std::vector<std::string>& args, const std::filesystem::path& work_dir,
                                bool chdir_into = false, const std::vector<std::string>& extra_env = {}) {
  std::vector<std::string> all = {OCCNAV_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  SpawnOptions o;
  o.stderr_to = SpawnOptions::Output::merge;
  if (chdir_into) o.cwd = work_dir.string();
  o.extra_env = extra_env;
  const auto t0 = std::chrono::steady_clock::now();
  const occnav::ProcessResult p = run_process(all, o);
  ProcessResult r;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.spawned = p.started;
  r.exit_code = p.exit_code;
  r.signal = p.signal;
  r.cpu_seconds = p.cpu_seconds;
  r.text = p.out;
  return r;
}

// The bytes of file `p` ("" when it cannot be read), and a file written with exactly `text`.
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
inline void spit(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

// A test with its own empty folder, dir_ = <tmp>/occnav-<prefix>-<pid>-<test name>, made before
// and removed after each test.
class TempDirTest : public ::testing::Test {
 protected:
  explicit TempDirTest(const char* prefix) : prefix_(prefix) {}
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("occnav-" + prefix_ + "-" + std::to_string(::getpid()) + "-" + info->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }

  std::filesystem::path dir_;

 private:
  std::string prefix_;
};

}  // namespace occnav::testing
