// No text from an input file or an argument reaches an interpreter as code (issue 15, item 1).
// Every string field of result.json and steps.json, and every path argument of `render`, is
// replaced in turn by payloads that would run a command if they reached gnuplot's or a shell's
// command line (a line break then `!cmd`, a closing quote, a backslash line continuation, gnuplot's
// system() and backquotes, shell substitutions); after each run no file named by a payload exists.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "occnav_process.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kCorridor = std::string(OCCNAV_SOURCE_DIR) + "/scenarios/corridor.yaml";

// Each payload creates the file "pwned" in the working folder if any part of it runs.
const std::vector<std::string>& payloads() {
  static const std::vector<std::string> p = {
      "x\n!touch pwned\n",
      "x'\n!touch pwned\n'",
      "x\"\n!touch pwned\n\"",
      "x\\\n!touch pwned\n",
      "x' . system('touch pwned') . '",
      "x\" . system(\"touch pwned\") . \"",
      "x`touch pwned`",
      "$(touch pwned)",
      "x\r!touch pwned\r",
  };
  return p;
}

json read_json(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

void write_json(const fs::path& p, const json& j) { std::ofstream(p) << j.dump(); }

// Every JSON pointer (array indices replaced by "#") under which a string value sits.
void string_paths(const json& j, const std::string& at, std::set<std::string>& out) {
  if (j.is_string()) out.insert(at);
  else if (j.is_object())
    for (const auto& [k, v] : j.items()) string_paths(v, at + "/" + k, out);
  else if (j.is_array())
    for (const auto& v : j) string_paths(v, at + "/#", out);
}

// Replaces every string at the abstract path `path` by `value`.
void replace_at(json& j, const std::string& at, const std::string& path, const std::string& value) {
  if (j.is_string() && at == path) j = value;
  else if (j.is_object())
    for (auto& [k, v] : j.items()) replace_at(v, at + "/" + k, path, value);
  else if (j.is_array())
    for (auto& v : j) replace_at(v, at + "/#", path, value);
}

class Injection : public occnav::testing::TempDirTest {
 protected:
  Injection() : TempDirTest("inject") {}

  void SetUp() override {
    TempDirTest::SetUp();
    const auto r = occnav::testing::run_occnav({"run", kCorridor, "--planner", "cmpc", "--out", "ep"}, dir_, true);
    ASSERT_EQ(r.code(), 0) << r.text;
    result_ = read_json(dir_ / "ep" / "result.json");
    steps_ = read_json(dir_ / "ep" / "steps.json");
  }

  // Runs occnav in dir_; fails the test when any payload file appeared.
  int run_checked(const std::vector<std::string>& args, const std::string& what) {
    const auto r = occnav::testing::run_occnav(args, dir_, true);
    EXPECT_NE(r.code(), 3) << what << ": " << r.text;
    EXPECT_LT(r.signal, 1) << what << ": killed by signal " << r.signal;
    for (const auto& e : fs::recursive_directory_iterator(dir_))
      if (e.path().filename().string().find("pwned") == 0 && e.path().filename().string().size() <= 6)
        ADD_FAILURE() << what << ": the payload ran and created " << e.path();
    if (fs::exists("/tmp/pwned")) ADD_FAILURE() << what << ": the payload ran and created /tmp/pwned";
    return r.code();
  }

  // A fresh copy of the episode folder as "case" with the given files.
  void stage(const json& result, const json& steps) {
    std::error_code ec;
    fs::remove_all(dir_ / "case", ec);
    fs::create_directories(dir_ / "case");
    fs::copy_file(dir_ / "ep" / "trace.csv", dir_ / "case" / "trace.csv");
    write_json(dir_ / "case" / "result.json", result);
    write_json(dir_ / "case" / "steps.json", steps);
    for (const char* f : {"fig.png", "fig.svg"}) fs::remove(dir_ / f, ec);
    fs::remove_all(dir_ / "snaps", ec);
  }

  json result_, steps_;
};

bool have(const char* program) {
  std::stringstream path(std::getenv("PATH") ? std::getenv("PATH") : "");
  for (std::string d; std::getline(path, d, ':');)
    if (!d.empty() && fs::exists(fs::path(d) / program)) return true;
  return false;
}

TEST_F(Injection, NoStringFieldOfResultJsonReachesAnInterpreter) {
  if (!have("gnuplot")) GTEST_SKIP() << "gnuplot is not installed";
  std::set<std::string> paths;
  string_paths(result_, "", paths);
  ASSERT_GE(paths.size(), 8u);  // status, names, file, params, build facts, event kinds, ...
  ASSERT_TRUE(paths.count("/planner/paper_name"));
  // Each field alone with the first payload; then every payload in all the fields that were
  // accepted at once (a field that makes render refuse the file cannot carry a payload further).
  std::vector<std::string> accepted;
  for (const std::string& path : paths) {
    json r = result_;
    replace_at(r, "", path, payloads().front());
    stage(r, steps_);
    if (run_checked({"render", "case", "--velocity-figure", "fig.png", "--velocity-vector", "fig.svg"},
                    "result.json " + path) == 0)
      accepted.push_back(path);
  }
  // The legend label and the descriptive fields are read and drawn; the figure is still made.
  EXPECT_NE(std::find(accepted.begin(), accepted.end(), "/planner/paper_name"), accepted.end());
  for (const std::string& payload : payloads()) {
    json r = result_;
    for (const std::string& path : accepted) replace_at(r, "", path, payload);
    stage(r, steps_);
    EXPECT_EQ(run_checked({"render", "case", "--velocity-figure", "fig.png", "--velocity-vector", "fig.svg"},
                          "result.json, every accepted field"),
              0);
    EXPECT_TRUE(fs::exists(dir_ / "fig.png") && fs::exists(dir_ / "fig.svg"));
  }
}

TEST_F(Injection, NoStringFieldOfStepsJsonReachesAnInterpreter) {
  if (!have("gnuplot")) GTEST_SKIP() << "gnuplot is not installed";
  std::set<std::string> paths;
  string_paths(steps_, "", paths);
  ASSERT_TRUE(paths.count("/format"));
  ASSERT_TRUE(paths.count("/steps/#/plan/branches/#/label"));
  std::vector<std::string> accepted;
  for (const std::string& path : paths) {
    json s = steps_;
    replace_at(s, "", path, payloads().front());
    stage(result_, s);
    if (run_checked({"render", "case", "--times", "2", "--out", "snaps", "--velocity-figure", "fig.png"},
                    "steps.json " + path) == 0)
      accepted.push_back(path);
  }
  EXPECT_NE(std::find(accepted.begin(), accepted.end(), "/steps/#/plan/branches/#/label"), accepted.end());
  for (const std::string& payload : payloads()) {
    json s = steps_;
    for (const std::string& path : accepted) replace_at(s, "", path, payload);
    stage(result_, s);
    EXPECT_EQ(run_checked({"render", "case", "--times", "2", "--out", "snaps", "--velocity-figure", "fig.png"},
                          "steps.json, every accepted field"),
              0);
  }
}

TEST_F(Injection, NoPathArgumentReachesAnInterpreter) {
  if (!have("gnuplot")) GTEST_SKIP() << "gnuplot is not installed";
  stage(result_, steps_);
  for (std::size_t k = 0; k < 5; ++k) {  // newline + !, quotes, backslash: the ways out of a string
    const std::string& payload = payloads()[k];
    std::error_code ec;
    // The payload as the figure paths, the snapshot folder and the scenario path.
    run_checked({"render", "case", "--velocity-figure", payload + ".png"}, "--velocity-figure");
    run_checked({"render", "case", "--velocity-figure", "fig.png", "--velocity-vector", payload + ".svg", "--force"},
                "--velocity-vector");
    run_checked({"render", "case", "--times", "2", "--out", payload}, "--out");
    run_checked({"render", "case", "--velocity-figure", "fig.png", "--scenario", payload, "--force"}, "--scenario");
    // The payload as the result folder's own name.
    fs::remove_all(dir_ / payload, ec);
    fs::copy(dir_ / "case", dir_ / payload, fs::copy_options::recursive, ec);
    ASSERT_FALSE(ec) << ec.message();
    run_checked({"render", payload, "--velocity-figure", "fig.png", "--force"}, "result folder");
    // Files whose names are the payload are expected: they are data. Remove them for the next round.
    for (const auto& e : fs::directory_iterator(dir_))
      if (e.path().filename().string().find("x") == 0 || e.path().filename().string().find("$") == 0)
        fs::remove_all(e.path(), ec);
  }
}

}  // namespace
