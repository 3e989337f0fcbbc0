// A tiny headless-Chromium driver for the report tests: the browser started from an argument
// vector (posix_spawn, no shell) in its own process group, with a fresh profile, no network
// services, a time budget of virtual time for the page's scripts and a wall-clock timeout after
// which the whole group is killed. --dump-dom gives the DOM after the scripts ran, --screenshot
// a PNG; console messages (--enable-logging=stderr) land in `log`.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace occnav::testing {

inline std::string chromium_path() {
  for (const char* p : {"/usr/bin/chromium", "/usr/bin/chromium-browser", "/usr/bin/google-chrome"})
    if (::access(p, X_OK) == 0) return p;
  return "";
}

struct BrowserRun {
  bool ok = false;        // exited with code 0 within the timeout
  std::string out;        // stdout (the DOM with --dump-dom)
  std::string log;        // stderr (console messages as "INFO:CONSOLE" lines)
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Loads `url` headless. `mode_args` is {"--dump-dom"} or {"--screenshot=FILE", "--window-size=W,H"}.
inline BrowserRun run_chromium(const std::string& url, const std::vector<std::string>& mode_args,
                               const std::filesystem::path& work, int virtual_ms = 3000, int timeout_s = 90) {
  static int serial = 0;
  const std::filesystem::path profile = work / ("profile-" + std::to_string(++serial));
  std::filesystem::remove_all(profile);
  std::filesystem::create_directories(profile);
  std::vector<std::string> args = {chromium_path(), "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                                   "--no-first-run", "--disable-background-networking", "--disable-component-update",
                                   "--disable-sync", "--user-data-dir=" + profile.string(), "--hide-scrollbars",
                                   "--force-device-scale-factor=1", "--enable-logging=stderr", "--v=0",
                                   "--virtual-time-budget=" + std::to_string(virtual_ms)};
  args.insert(args.end(), mode_args.begin(), mode_args.end());
  args.push_back(url);
  const std::filesystem::path out = work / "chromium.out", err = work / "chromium.err";
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  BrowserRun r;
  const int rc = posix_spawn(&pid, args[0].c_str(), &fa, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) return r;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(timeout_s);
  int status = 0;
  bool done = false;
  while (!done && std::chrono::steady_clock::now() < deadline) {
    const pid_t w = waitpid(pid, &status, WNOHANG);
    if (w == pid) done = true;
    else std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (!done) {
    ::kill(-pid, SIGKILL);
    waitpid(pid, &status, 0);
  } else {
    ::kill(-pid, SIGKILL);  // helpers left behind by the browser, if any
  }
  r.ok = done && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  r.out = slurp(out);
  r.log = slurp(err);
  std::filesystem::remove_all(profile);
  return r;
}

// The console lines of a run (each a message the page wrote or an uncaught error).
inline std::vector<std::string> console_lines(const BrowserRun& r) {
  std::vector<std::string> lines;
  std::stringstream ss(r.log);
  for (std::string l; std::getline(ss, l);)
    if (l.find(":CONSOLE") != std::string::npos) lines.push_back(l);
  return lines;
}

}  // namespace occnav::testing
