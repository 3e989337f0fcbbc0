// occnav::Process against programs whose behaviour is known exactly (coreutils, sh): exit codes,
// arguments reaching the program byte for byte, a missing program, stdin pipes, capture modes,
// signals, working folder and environment.
#include <gtest/gtest.h>

#include <signal.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "occnav/core/process.hpp"
#include "occnav/core/temp_dir.hpp"

namespace occnav {
namespace {

TEST(Process, ExitCodesAreReported) {
  EXPECT_EQ(run_process({"true"}).exit_code, 0);
  EXPECT_EQ(run_process({"false"}).exit_code, 1);
  const ProcessResult r = run_process({"sh", "-c", "exit 7"});
  EXPECT_TRUE(r.started);
  EXPECT_EQ(r.exit_code, 7);
  EXPECT_EQ(r.signal, 0);
  EXPECT_EQ(r.code(), 7);
}

TEST(Process, ArgumentsArePassedVerbatimWithoutAShell) {
  // printf '%s|' repeats its format for every argument: each argument appears once, unchanged,
  // between bars. A shell would split "a b", expand $HOME and '*', and run "; echo pwned".
  const std::vector<std::string> args = {"a b",          "it's", "\"quoted\"", "$HOME",       "*",
                                         "; echo pwned", "",     "tab\there",  "back\\slash", "new\nline"};
  std::vector<std::string> argv = {"printf", "%s|"};
  argv.insert(argv.end(), args.begin(), args.end());
  const ProcessResult r = run_process(argv);
  ASSERT_TRUE(r.started) << r.error;
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, "a b|it's|\"quoted\"|$HOME|*|; echo pwned||tab\there|back\\slash|new\nline|");
}

TEST(Process, AMissingProgramIsAClearErrorNotAnException) {
  const ProcessResult r = run_process({"occnav-no-such-program-4711", "x"});
  EXPECT_FALSE(r.started);
  EXPECT_EQ(r.exit_code, -1);
  EXPECT_EQ(r.code(), -1);
  EXPECT_EQ(r.error, "occnav-no-such-program-4711: not found on PATH");
  const ProcessResult p = run_process({"/nonexistent/dir/prog"});
  EXPECT_FALSE(p.started);
  EXPECT_EQ(p.error, "/nonexistent/dir/prog: not found or not executable");
  EXPECT_EQ(run_process({}).error, "no program to start");
  EXPECT_EQ(find_program("occnav-no-such-program-4711"), "");
  EXPECT_NE(find_program("sh"), "");
}

TEST(Process, StdinPipeCarriesBytesUnchanged) {
  // 1 MiB with every byte value, more than a pipe buffer holds: cat copies it to its stdout.
  std::string data(1 << 20, '\0');
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = static_cast<char>((i * 7 + i / 256) & 0xff);
  SpawnOptions o;
  o.stdin_pipe = true;
  Process cat({"cat"}, o);
  ASSERT_TRUE(cat.started()) << cat.error();
  EXPECT_TRUE(cat.write(data.data(), data.size()));
  const ProcessResult r = cat.wait();
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.size(), data.size());
  EXPECT_TRUE(r.out == data);
}

TEST(Process, WritingToAChildThatStoppedReadingFailsWithoutSigpipe) {
  // head reads one byte and exits; writing more then fails (EPIPE) and returns false.
  SpawnOptions o;
  o.stdin_pipe = true;
  Process head({"head", "-c", "1"}, o);
  ASSERT_TRUE(head.started());
  const std::string chunk(1 << 16, 'x');
  bool ok = true;
  for (int i = 0; i < 200 && ok; ++i) ok = head.write(chunk.data(), chunk.size());
  EXPECT_FALSE(ok);
  const ProcessResult r = head.wait();
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, "x");
  // Without a pipe there is nothing to write to.
  Process no_pipe({"true"});
  EXPECT_FALSE(no_pipe.write("a", 1));
}

TEST(Process, OutputIsCapturedMergedOrDiscarded) {
  const std::vector<std::string> both = {"sh", "-c", "printf out; printf err >&2"};
  SpawnOptions apart;
  apart.stderr_to = SpawnOptions::Output::capture;
  ProcessResult r = run_process(both, apart);
  EXPECT_EQ(r.out, "out");
  EXPECT_EQ(r.err, "err");
  r = run_process(both);  // default: stderr merged into stdout, in order
  EXPECT_EQ(r.out, "outerr");
  EXPECT_EQ(r.err, "");
  SpawnOptions quiet;
  quiet.stderr_to = SpawnOptions::Output::discard;
  r = run_process(both, quiet);
  EXPECT_EQ(r.out, "out");
  EXPECT_EQ(r.err, "");
  SpawnOptions none;
  none.stdout_to = SpawnOptions::Output::discard;
  none.stderr_to = SpawnOptions::Output::discard;
  r = run_process(both, none);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, "");
}

TEST(Process, AppendsToALogFile) {
  TempDir dir("proc-test");
  const std::string log = dir.path() + "/log.txt";
  std::ofstream(log) << "first\n";
  SpawnOptions o;
  o.append_to = log;
  EXPECT_EQ(run_process({"sh", "-c", "echo out; echo err >&2"}, o).exit_code, 0);
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), "first\nout\nerr\n");
}

TEST(Process, ASignalEndsTheChildAndIsReported) {
  Process p({"sleep", "30"});
  ASSERT_TRUE(p.started());
  EXPECT_FALSE(p.poll());
  EXPECT_TRUE(p.signal(SIGTERM));
  const ProcessResult r = p.wait();
  EXPECT_EQ(r.signal, SIGTERM);
  EXPECT_EQ(r.exit_code, -1);
  EXPECT_EQ(r.code(), 128 + SIGTERM);
  EXPECT_TRUE(p.poll());
  EXPECT_FALSE(p.signal(SIGTERM));  // it has ended
}

TEST(Process, WorkingFolderAndEnvironment) {
  TempDir dir("proc-test");
  SpawnOptions o;
  o.cwd = dir.path();
  EXPECT_EQ(run_process({"pwd", "-P"}, o).out, std::filesystem::canonical(dir.path()).string() + "\n");
  SpawnOptions env;
  env.extra_env = {"OCCNAV_PROCESS_TEST=a b 'c'"};
  EXPECT_EQ(run_process({"sh", "-c", "printf %s \"$OCCNAV_PROCESS_TEST\""}, env).out, "a b 'c'");
}

TEST(Process, OutputTailKeepsTheEnd) {
  EXPECT_EQ(output_tail("abcdef", 3), "def");
  EXPECT_EQ(output_tail("ab", 3), "ab");
  EXPECT_EQ(output_tail(std::string(10000, 'x') + "end").size(), 8192u);
}

}  // namespace
}  // namespace occnav
