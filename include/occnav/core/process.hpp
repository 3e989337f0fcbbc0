// Running another program: an argument vector started with posix_spawn, never a shell, so every
// argument reaches the program verbatim (spaces, quotes, '$', ';' included). The one place in
// occnav that starts processes (gnuplot, ffmpeg, git; the tests' runs of the occnav binary).
//
// stdin is /dev/null, or a pipe the caller writes (Process::write, e.g. ffmpeg's raw frames).
// stdout and stderr are captured through temporary files (no pipe to drain while waiting), either
// together or apart, discarded, or appended to a log file the caller names.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <string>
#include <vector>

#include "occnav/core/temp_dir.hpp"

namespace occnav {

// Full path of `program` found on PATH (an executable regular file), "" when absent. A name with
// a '/' is taken as a path and returned when it is executable.
std::string find_program(const std::string& program);

struct SpawnOptions {
  enum class Output {
    capture,  // into ProcessResult::out (stdout) and ::err (stderr)
    merge,    // stderr into the same capture as stdout: ProcessResult::out, interleaved
    discard,  // /dev/null
  };
  std::string cwd;                     // the child starts in this folder; "" = ours
  bool stdin_pipe = false;             // stdin is a pipe fed by Process::write; else /dev/null
  Output stdout_to = Output::capture;  // merge is not meaningful here and means capture
  Output stderr_to = Output::merge;
  std::string append_to;               // when set, stdout and stderr are appended to this file
                                       // instead (stdout_to / stderr_to are then ignored)
  std::vector<std::string> extra_env;  // "NAME=value" entries added before our environment
  bool new_process_group = false;      // the child leads its own group; signal() reaches it all
};

struct ProcessResult {
  bool started = false;      // the program was found and started
  int exit_code = -1;        // its exit status; -1 when it did not start or a signal ended it
  int signal = 0;            // the signal that ended it, 0 if none
  double cpu_seconds = 0.0;  // the child's user + system time
  std::string out;           // captured stdout (and stderr with Output::merge)
  std::string err;           // captured stderr (Output::capture)
  std::string error;         // why it did not start, e.g. "gnuplot: not found on PATH"

  // Shell-style status: the exit code, 128 + signal, or -1 when it never started.
  int code() const { return signal != 0 ? 128 + signal : exit_code; }
};

// A started child process. argv[0] is looked up on PATH (find_program). A program that cannot be
// started is not an exception: started() is false and error() says why; wait() then returns
// that result at once. The destructor closes stdin and waits, when wait() was not called.
class Process {
 public:
  explicit Process(const std::vector<std::string>& argv, const SpawnOptions& options = {});
  ~Process();
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  bool started() const { return result_.started; }
  const std::string& error() const { return result_.error; }
  pid_t pid() const { return pid_; }

  // Writes all `size` bytes to the child's stdin (SpawnOptions::stdin_pipe); false when the child
  // no longer reads (it exited or closed stdin) - never SIGPIPE - or there is no pipe.
  bool write(const void* data, std::size_t size);
  // Closes the child's stdin (end of input); harmless when already closed.
  void close_stdin();
  // Sends `sig` to the child (to its whole group with new_process_group); false once it ended.
  bool signal(int sig);
  // True once the child has ended (collects it without blocking); the result is then in wait().
  bool poll();
  // Closes stdin, waits for the child, and returns its status and captured output.
  ProcessResult wait();

 private:
  void collect(int status, double cpu_seconds);
  void lost();  // waiting failed (the child was reaped elsewhere): no status

  TempDir capture_dir_;
  std::string out_path_, err_path_;
  bool new_group_ = false;
  int stdin_fd_ = -1;
  pid_t pid_ = -1;
  bool done_ = false;
  ProcessResult result_;
};

// The last `max_bytes` of a program's output, for an error message that quotes it.
std::string output_tail(const std::string& output, std::size_t max_bytes = 8192);

// Runs `argv` to completion (Process, then wait()).
ProcessResult run_process(const std::vector<std::string>& argv, const SpawnOptions& options = {});

}  // namespace occnav
