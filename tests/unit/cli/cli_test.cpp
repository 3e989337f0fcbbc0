// The occnav binary driven as a user would: each test runs it in a fresh temporary folder and
// checks the exit code, the printed text and the files written (or not written).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include "occnav_process.hpp"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kPaper = std::string(OCCNAV_SOURCE_DIR) + "/scenarios/paper.yaml";

struct Output {
  int code = -1;
  std::string text;  // stdout and stderr together
};

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class Cli : public occnav::testing::TempDirTest {
 protected:
  Cli() : TempDirTest("cli") {}

  // Runs occnav with `args` in dir_ (argument vector, no shell), capturing its output.
  Output run(const std::vector<std::string>& args) {
    const occnav::testing::ProcessResult r = occnav::testing::run_occnav(args, dir_, /*chdir_into=*/true);
    return {r.spawned ? r.code() : -1, r.text};
  }

};

TEST_F(Cli, HelpListsTheSubcommands) {
  const Output o = run({"--help"});
  EXPECT_EQ(o.code, 0) << o.text;
  for (const char* c : {"run", "validate", "planners", "compare"}) EXPECT_THAT(o.text, HasSubstr(c));
}

TEST_F(Cli, NoSubcommandIsAnError) { EXPECT_EQ(run({}).code, 2); }

TEST_F(Cli, ValidateAcceptsThePaperScenario) {
  const Output o = run({"validate", kPaper});
  EXPECT_EQ(o.code, 0) << o.text;
  EXPECT_THAT(o.text, HasSubstr("ok"));
}

TEST_F(Cli, ValidateRejectsAnUnknownKeyNamingFileAndLine) {
  // The paper scenario plus one unknown top-level key on a known line.
  std::string text = read_file(kPaper);
  if (!text.empty() && text.back() != '\n') text += '\n';
  const long line = std::count(text.begin(), text.end(), '\n') + 1;
  text += "bogus_key: 1\n";
  std::ofstream(dir_ / "bad.yaml") << text;
  const Output o = run({"validate", kPaper, "bad.yaml"});
  EXPECT_EQ(o.code, 2) << o.text;
  EXPECT_THAT(o.text, HasSubstr("bad.yaml:" + std::to_string(line)));
  EXPECT_THAT(o.text, HasSubstr("bogus_key"));
  EXPECT_THAT(o.text, HasSubstr("paper.yaml: ok"));
}

TEST_F(Cli, ValidateRejectsAMissingFile) {
  const Output o = run({"validate", "nowhere.yaml"});
  EXPECT_EQ(o.code, 2) << o.text;
  EXPECT_THAT(o.text, HasSubstr("nowhere.yaml"));
}

TEST_F(Cli, RunWritesResultTraceAndSteps) {
  const Output o = run({"run", kPaper, "--planner", "tracker", "--out", "res"});
  ASSERT_EQ(o.code, 0) << o.text;  // the tracker collides: a result, not an error
  EXPECT_THAT(o.text, HasSubstr("tracker"));
  EXPECT_THAT(o.text, HasSubstr("collision"));
  EXPECT_THAT(o.text, HasSubstr("lat_vel_range"));
  ASSERT_TRUE(fs::exists(dir_ / "res" / "result.json"));
  ASSERT_TRUE(fs::exists(dir_ / "res" / "trace.csv"));
  ASSERT_TRUE(fs::exists(dir_ / "res" / "steps.json"));
  const auto j = nlohmann::json::parse(read_file(dir_ / "res" / "result.json"));
  for (const char* key : {"collision", "lat_vel_range", "lat_vel_std", "peak_lat_acc", "solve_ms_mean",
                          "solve_ms_p50", "solve_ms_p99", "solve_ms_max", "success", "time_to_goal",
                          "min_clearance", "path_length", "mean_speed", "fallback_count"})
    EXPECT_TRUE(j.at("metrics").contains(key)) << key;
  EXPECT_EQ(j.at("planner").at("name"), "tracker");
  EXPECT_TRUE(j.at("build").contains("git_commit"));
  const auto steps = nlohmann::json::parse(read_file(dir_ / "res" / "steps.json"));
  EXPECT_FALSE(steps.at("steps").empty());
  EXPECT_THAT(read_file(dir_ / "res" / "trace.csv"), HasSubstr("t,x,y,theta,v,"));
}

TEST_F(Cli, RunRefusesANonEmptyOutputFolderWithoutForce) {
  ASSERT_EQ(run({"run", kPaper, "--planner", "tracker", "--out", "res"}).code, 0);
  const Output again = run({"run", kPaper, "--planner", "tracker", "--out", "res"});
  EXPECT_EQ(again.code, 2) << again.text;
  EXPECT_THAT(again.text, HasSubstr("--force"));
  EXPECT_EQ(run({"run", kPaper, "--planner", "tracker", "--out", "res", "--force"}).code, 0);
}

TEST_F(Cli, RunDefaultOutputFolderNamesScenarioPlannerSeed) {
  ASSERT_EQ(run({"run", kPaper, "--planner", "tracker", "--seed", "5"}).code, 0);
  bool found = false;
  for (const auto& e : fs::directory_iterator(dir_ / "out"))
    found = found || e.path().filename().string().find("-tracker-5") != std::string::npos;
  EXPECT_TRUE(found);
}

TEST_F(Cli, RunWithUnknownPlannerFailsAndWritesNothing) {
  const Output o = run({"run", kPaper, "--planner", "no-such-planner", "--out", "res"});
  EXPECT_EQ(o.code, 2) << o.text;
  EXPECT_THAT(o.text, HasSubstr("no-such-planner"));
  EXPECT_FALSE(fs::exists(dir_ / "res"));
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(Cli, RunWithBadSetFailsAndWritesNothing) {
  // Not under planner.
  Output o = run({"run", kPaper, "--planner", "tracker", "--set", "lookahead=2", "--out", "res"});
  EXPECT_EQ(o.code, 2) << o.text;
  EXPECT_THAT(o.text, HasSubstr("lookahead"));
  // Unknown key.
  o = run({"run", kPaper, "--planner", "tracker", "--set", "planner.no_such_key=2", "--out", "res"});
  EXPECT_EQ(o.code, 2) << o.text;
  EXPECT_THAT(o.text, HasSubstr("no_such_key"));
  // Out of range.
  o = run({"run", kPaper, "--planner", "tracker", "--set", "planner.lookahead=-1", "--out", "res"});
  EXPECT_EQ(o.code, 2) << o.text;
  EXPECT_FALSE(fs::exists(dir_ / "res"));
}

TEST_F(Cli, RunWithGoodSetRecordsTheOverride) {
  ASSERT_EQ(run({"run", kPaper, "--planner", "tracker", "--set", "planner.lookahead=2.5", "--out", "res"}).code, 0);
  const auto j = nlohmann::json::parse(read_file(dir_ / "res" / "result.json"));
  EXPECT_EQ(j.at("planner").at("params").at("lookahead"), 2.5);
}

TEST_F(Cli, PlannersListsTheTrackerWithItsParameters) {
  const Output o = run({"planners"});
  EXPECT_EQ(o.code, 0) << o.text;
  EXPECT_THAT(o.text, HasSubstr("tracker"));
  EXPECT_THAT(o.text, HasSubstr("lookahead"));
}

TEST_F(Cli, ComparePrintsAMarkdownTable) {
  const Output o = run({"compare", kPaper, "--planner", "tracker"});
  EXPECT_EQ(o.code, 0) << o.text;
  EXPECT_THAT(o.text, HasSubstr("| planner | collision |"));
  EXPECT_THAT(o.text, HasSubstr("| tracker |"));
}

}  // namespace
