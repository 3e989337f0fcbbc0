// Running external tools (gnuplot, ffmpeg) without a shell: an argument vector through
// posix_spawnp, output captured into a file, never interpreted by /bin/sh.
#pragma once

#include <string>
#include <vector>

namespace occnav::render_detail {

// Full path of `program` found on PATH, "" when absent.
std::string find_on_path(const std::string& program);

struct ProcessResult {
  int exit_code = -1;        // -1 when it could not start or was killed by a signal
  std::string output;        // its stdout and stderr, interleaved (the last 8 KiB)
};
// Runs argv[0] (looked up on PATH) with argv, stdin from /dev/null, and waits for it; with a
// non-empty `cwd` the program starts in that folder (so its arguments can be fixed relative names).
ProcessResult run_program(const std::vector<std::string>& argv, const std::string& cwd = "");

// A fresh temporary folder, removed with its content when the object goes out of scope.
class TempDir {
 public:
  explicit TempDir(const std::string& tag);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace occnav::render_detail
