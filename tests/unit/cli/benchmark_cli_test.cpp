// `occnav benchmark`: the Markdown table, the JSON file, and bad input (exit 2). Timing values are
// not checked (they are measurements); only structure and the deterministic columns.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include "occnav_process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kPaper = std::string(OCCNAV_SOURCE_DIR) + "/scenarios/paper.yaml";

struct Output {
  int code = -1;
  std::string text;  // stdout and stderr together
};

class BenchmarkCli : public occnav::testing::TempDirTest {
 protected:
  BenchmarkCli() : TempDirTest("bench-cli") {}
  // Runs occnav with `args` (argument vector, no shell), capturing stdout and stderr.
  Output run(const std::vector<std::string>& args) {
    const occnav::testing::ProcessResult r = occnav::testing::run_occnav(args, dir_);
    return {r.spawned ? r.code() : -1, r.text};
  }
};

TEST_F(BenchmarkCli, PrintsATableAndWritesJson) {
  const fs::path json = dir_ / "bench.json";
  const Output o = run({"benchmark", kPaper, "--planner", "tracker,mpc-best", "--repeat", "1", "--json", json.string()});
  ASSERT_EQ(o.code, 0) << o.text;
  EXPECT_THAT(o.text, HasSubstr("| planner | calls | plan p50 ms | plan p90 ms | plan p99 ms | plan max ms |"));
  EXPECT_THAT(o.text, HasSubstr("| tracker |"));
  EXPECT_THAT(o.text, HasSubstr("| mpc-best |"));
  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j.at("planners").size(), 2u);
  for (const auto& p : j.at("planners")) {
    EXPECT_GT(p.at("observations").get<int>(), 0);
    EXPECT_EQ(p.at("calls").get<int>(), p.at("observations").get<int>());  // one timed pass
    EXPECT_LE(p.at("plan_ms_p50").get<double>(), p.at("plan_ms_p99").get<double>());
    EXPECT_LE(p.at("plan_ms_p99").get<double>(), p.at("plan_ms_max").get<double>());
    EXPECT_EQ(p.at("fallbacks").get<int>(), 0);
  }
  EXPECT_EQ(j.at("planners")[0].at("iterations_mean").get<double>(), 0.0);  // the tracker has no optimiser
  EXPECT_GT(j.at("planners")[1].at("iterations_mean").get<double>(), 0.0);
}

TEST_F(BenchmarkCli, RejectsAnUnknownPlannerAndAMissingJsonFolder) {
  Output o = run({"benchmark", kPaper, "--planner", "nope"});
  EXPECT_EQ(o.code, 2) << o.text;
  EXPECT_THAT(o.text, HasSubstr("nope"));
  o = run({"benchmark", kPaper, "--planner", "tracker", "--json", (dir_ / "missing" / "x.json").string()});
  EXPECT_EQ(o.code, 2) << o.text;
  EXPECT_FALSE(fs::exists(dir_ / "missing"));
  EXPECT_EQ(run({"benchmark", kPaper, "--repeat", "0"}).code, 2);
}

}  // namespace
