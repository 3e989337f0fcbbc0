// A tiny headless-Chromium driver for the report tests: the browser started from an argument
// vector (occnav::Process, no shell) in its own process group, with a fresh profile, no network
// services, a time budget of virtual time for the page's scripts and a wall-clock timeout after
// which the whole group is killed. --dump-dom gives the DOM after the scripts ran, --screenshot
// a PNG; console messages (--enable-logging=stderr) land in `log`.
#pragma once

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "occnav/core/process.hpp"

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
  SpawnOptions o;
  o.stderr_to = SpawnOptions::Output::capture;
  o.new_process_group = true;
  Process browser(args, o);
  BrowserRun r;
  if (!browser.started()) return r;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(timeout_s);
  bool done = false;
  while (!(done = browser.poll()) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  if (!done) browser.signal(SIGKILL);    // the timeout: the whole group
  else ::kill(-browser.pid(), SIGKILL);  // helpers left behind by the browser, if any
  const occnav::ProcessResult p = browser.wait();
  r.ok = done && p.exit_code == 0;
  r.out = p.out;
  r.log = p.err;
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
