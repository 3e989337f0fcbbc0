// A child process fed through a pipe on its stdin (ffmpeg reading raw frames): started from an
// argument vector with posix_spawn (no shell), its stdout and stderr captured into a file.
// Writing to a child that has exited reports false instead of raising SIGPIPE.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <string>
#include <vector>

#include "process.hpp"

namespace occnav::render_detail {

class PipeProcess {
 public:
  // Starts argv[0] (looked up on PATH). Throws InputError when it cannot be started.
  explicit PipeProcess(const std::vector<std::string>& argv);
  ~PipeProcess();  // closes the pipe and waits, when finish() was not called
  PipeProcess(const PipeProcess&) = delete;
  PipeProcess& operator=(const PipeProcess&) = delete;

  // Writes all `size` bytes; false when the child no longer reads (it exited or closed stdin).
  bool write(const void* data, std::size_t size);
  // Closes the pipe, waits for the child and returns its exit code and output.
  ProcessResult finish();

 private:
  TempDir log_dir_;
  std::string log_;
  int fd_ = -1;
  pid_t pid_ = -1;
};

}  // namespace occnav::render_detail
