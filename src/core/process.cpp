#include "occnav/core/process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

extern char** environ;

namespace occnav {

namespace {

std::string slurp(const std::string& path) {
  if (path.empty()) return "";
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

std::string find_program(const std::string& program) {
  if (program.empty()) return "";
  if (program.find('/') != std::string::npos) return access(program.c_str(), X_OK) == 0 ? program : "";
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    std::string candidate = dir.empty() ? std::string(".") : dir;
    candidate.append("/").append(program);
    struct stat st {};
    if (stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) && access(candidate.c_str(), X_OK) == 0)
      return candidate;
  }
  return "";
}

Process::Process(const std::vector<std::string>& argv, const SpawnOptions& o)
    : capture_dir_("proc"), new_group_(o.new_process_group) {
  done_ = true;  // until the child runs
  if (argv.empty()) {
    result_.error = "no program to start";
    return;
  }
  std::string exe = find_program(argv[0]);
  if (exe.empty()) {
    result_.error =
        argv[0] + (argv[0].find('/') != std::string::npos ? ": not found or not executable" : ": not found on PATH");
    return;
  }
  exe = std::filesystem::absolute(exe).string();  // still valid after the child's chdir

  int fds[2] = {-1, -1};
  if (o.stdin_pipe && ::pipe2(fds, O_CLOEXEC) != 0) {
    result_.error = "cannot create a pipe: " + std::string(std::strerror(errno));
    return;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (o.stdin_pipe) posix_spawn_file_actions_adddup2(&actions, fds[0], 0);  // dup2 clears close-on-exec
  else posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  using Output = SpawnOptions::Output;
  if (!o.append_to.empty()) {
    posix_spawn_file_actions_addopen(&actions, 1, o.append_to.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
  } else {
    if (o.stdout_to == Output::discard) {
      posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    } else {
      out_path_ = capture_dir_.path() + "/stdout";
      posix_spawn_file_actions_addopen(&actions, 1, out_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    }
    if (o.stderr_to == Output::discard) {
      posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    } else if (o.stderr_to == Output::merge) {
      posix_spawn_file_actions_adddup2(&actions, 1, 2);
    } else {
      err_path_ = capture_dir_.path() + "/stderr";
      posix_spawn_file_actions_addopen(&actions, 2, err_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    }
  }
  if (!o.cwd.empty()) posix_spawn_file_actions_addchdir_np(&actions, o.cwd.c_str());

  // The child starts with an empty signal mask and default SIGPIPE handling, whatever ours are.
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none, pipe_only;
  sigemptyset(&none);
  sigemptyset(&pipe_only);
  sigaddset(&pipe_only, SIGPIPE);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &pipe_only);
  short flags = POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF;
  if (o.new_process_group) {
    posix_spawnattr_setpgroup(&attr, 0);
    flags |= POSIX_SPAWN_SETPGROUP;
  }
  posix_spawnattr_setflags(&attr, flags);

  std::vector<std::string> argv_store(argv);
  std::vector<char*> args;
  for (std::string& a : argv_store) args.push_back(a.data());
  args.push_back(nullptr);
  std::vector<std::string> env_store(o.extra_env);
  for (char** e = environ; *e; ++e) env_store.emplace_back(*e);
  std::vector<char*> envp;
  for (std::string& e : env_store) envp.push_back(e.data());
  envp.push_back(nullptr);

  pid_t pid = -1;
  const int rc = posix_spawn(&pid, exe.c_str(), &actions, &attr, args.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (o.stdin_pipe) ::close(fds[0]);
  if (rc != 0) {
    if (o.stdin_pipe) ::close(fds[1]);
    result_.error = "cannot start " + exe + ": " + std::strerror(rc);
    return;
  }
  pid_ = pid;
  stdin_fd_ = o.stdin_pipe ? fds[1] : -1;
  result_.started = true;
  done_ = false;
}

Process::~Process() {
  if (!done_ || stdin_fd_ >= 0) wait();
}

bool Process::write(const void* data, std::size_t size) {
  if (stdin_fd_ < 0) return false;
  // SIGPIPE is blocked on this thread while writing; one raised by a closed pipe is consumed, so
  // the caller sees EPIPE as a false return instead of the process being killed.
  sigset_t pipe_only, old;
  sigemptyset(&pipe_only);
  sigaddset(&pipe_only, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_only, &old);
  const char* p = static_cast<const char*>(data);
  bool ok = true;
  while (size > 0) {
    const ssize_t n = ::write(stdin_fd_, p, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      ok = false;
      break;
    }
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  if (!ok && errno == EPIPE) {
    const timespec zero{0, 0};
    sigtimedwait(&pipe_only, nullptr, &zero);
  }
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  return ok;
}

void Process::close_stdin() {
  if (stdin_fd_ >= 0) ::close(stdin_fd_);
  stdin_fd_ = -1;
}

bool Process::signal(int sig) {
  if (done_ || pid_ <= 0) return false;
  return ::kill(new_group_ ? -pid_ : pid_, sig) == 0;
}

static double cpu_seconds_of(const struct rusage& usage) {
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

void Process::collect(int status, double cpu_seconds) {
  done_ = true;
  if (WIFEXITED(status)) result_.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result_.signal = WTERMSIG(status);
  result_.cpu_seconds = cpu_seconds;
  result_.out = slurp(out_path_);
  result_.err = slurp(err_path_);
}

void Process::lost() {
  done_ = true;
  result_.error = "lost the child process: " + std::string(std::strerror(errno));
  result_.out = slurp(out_path_);
  result_.err = slurp(err_path_);
}

bool Process::poll() {
  if (done_) return true;
  int status = 0;
  struct rusage usage {};
  pid_t w;
  while ((w = wait4(pid_, &status, WNOHANG, &usage)) < 0 && errno == EINTR) {
  }
  if (w == pid_) collect(status, cpu_seconds_of(usage));
  else if (w < 0) lost();
  return done_;
}

ProcessResult Process::wait() {
  close_stdin();
  if (!done_) {
    int status = 0;
    struct rusage usage {};
    pid_t w;
    while ((w = wait4(pid_, &status, 0, &usage)) < 0 && errno == EINTR) {
    }
    if (w == pid_) collect(status, cpu_seconds_of(usage));
    else lost();
  }
  return result_;
}

std::string output_tail(const std::string& output, std::size_t max_bytes) {
  return output.size() > max_bytes ? output.substr(output.size() - max_bytes) : output;
}

ProcessResult run_process(const std::vector<std::string>& argv, const SpawnOptions& options) {
  Process p(argv, options);
  return p.wait();
}

}  // namespace occnav
