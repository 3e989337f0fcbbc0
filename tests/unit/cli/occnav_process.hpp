// Runs the built occnav binary from a test: an argument vector through posix_spawn (never a
// shell), stdin from /dev/null, stdout and stderr captured together, wall and CPU time measured.
// Shared by every CLI test; OCCNAV_BINARY is the path CMake gives the test executable.
#pragma once

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace occnav::testing {

struct ProcessResult {
  bool spawned = false;      // posix_spawn succeeded
  int exit_code = -1;        // -1: did not exit normally
  int signal = 0;            // the signal that ended it, 0 if none
  double seconds = 0.0;      // wall time, steady_clock
  double cpu_seconds = 0.0;  // the child's user + system time
  std::string text;          // stdout and stderr together

  // Shell-style status: the exit code, or 128 + signal.
  int code() const { return signal != 0 ? 128 + signal : exit_code; }
};

// Runs occnav with `args`; its output goes through `work_dir`/.output (removed afterwards).
// With `chdir_into`, the child runs in `work_dir`. `extra_env` ("NAME=value" entries) is added
// to this process's environment for the child.
inline ProcessResult run_occnav(const std::vector<std::string>& args, const std::filesystem::path& work_dir,
                                bool chdir_into = false, const std::vector<std::string>& extra_env = {}) {
  const std::filesystem::path out_file = work_dir / ".output";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 29))
  if (chdir_into) posix_spawn_file_actions_addchdir_np(&actions, work_dir.c_str());
#endif
  std::vector<std::string> all = {OCCNAV_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);

  std::vector<std::string> env_store(extra_env);
  for (char** e = environ; *e; ++e) env_store.emplace_back(*e);
  std::vector<char*> envp;
  for (auto& e : env_store) envp.push_back(e.data());
  envp.push_back(nullptr);

  ProcessResult r;
  pid_t pid = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = posix_spawn(&pid, OCCNAV_BINARY, &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return r;
  r.spawned = true;
  int status = 0;
  struct rusage usage {};
  wait4(pid, &status, 0, &usage);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.cpu_seconds = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                  1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  std::ifstream in(out_file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  r.text = ss.str();
  in.close();
  std::error_code ec;
  std::filesystem::remove(out_file, ec);
  return r;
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
