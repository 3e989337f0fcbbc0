// `occnav sweep` keeps its notable episodes with their steps (DIR/episodes/<case id>/, at most N
// of each kind per planner and 24 in all) and `occnav report DIR` links their replays; and a
// parameter error in a suite names the suite file's line, key and value (one resolver).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <regex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "occnav_process.hpp"

namespace occnav {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
void spit(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

const std::string kCorridor = std::string(OCCNAV_SOURCE_DIR) + "/scenarios/corridor.yaml";

class SweepNotable : public occnav::testing::TempDirTest {
 protected:
  SweepNotable() : TempDirTest("sweep-notable") {}
  occnav::testing::ProcessResult run(const std::vector<std::string>& args) {
    return occnav::testing::run_occnav(args, dir_, true);
  }
  // Two planners on the corridor: the tracker with v_ref = 0 never moves (the stall rule ends
  // it: "stalled"), cmpc drives; every planner also keeps its worst peak lateral acceleration.
  fs::path suite() {
    const fs::path p = dir_ / "two.yaml";
    spit(p, "name: two\nplanners: [tracker, cmpc]\nscenarios:\n  - file: " + kCorridor +
                "\nseeds: [1, 2]\nplanner_params:\n  tracker: {v_ref: 0}\n");
    return p;
  }
};

TEST_F(SweepNotable, KeepsNotableEpisodesAndTheReportLinksThem) {
  const auto s = run({"sweep", suite().string(), "--out", "out", "--quiet", "--jobs", "1"});
  ASSERT_EQ(s.code(), 0) << s.text;
  const fs::path episodes = dir_ / "out" / "episodes";
  ASSERT_TRUE(fs::is_directory(episodes));
  std::vector<nlohmann::json> notes;
  for (const auto& e : fs::directory_iterator(episodes)) {
    for (const char* f : {"result.json", "trace.csv", "steps.json", "scenario.yaml", "notable.json"})
      EXPECT_TRUE(fs::exists(e.path() / f)) << e.path() << " " << f;
    notes.push_back(nlohmann::json::parse(slurp(e.path() / "notable.json")));
    EXPECT_TRUE(notes.back()["metrics_match"].get<bool>()) << notes.back();
  }
  // With --notable 1: per planner one stalled episode (the tracker's seed 1) and one worst peak
  // lateral acceleration; the tracker's two stalled seeds give one, not two.
  std::size_t stalled = 0, worst = 0;
  for (const auto& n : notes)
    for (const auto& r : n["reasons"]) {
      stalled += r == "stalled";
      worst += r == "worst peak_lat_acc";
    }
  EXPECT_EQ(stalled, 1u);
  EXPECT_EQ(worst, 2u);
  EXPECT_LE(notes.size(), 10u);  // 2 planners × (4 kinds + the worst)

  const auto rep = run({"report", (dir_ / "out").string()});
  ASSERT_EQ(rep.code(), 0) << rep.text;
  const std::string html = slurp(dir_ / "out" / "report.html");
  const std::regex link_re("href=\"(episodes/[0-9a-f]+/replay\\.html)\"");
  std::size_t links = 0;
  for (std::sregex_iterator l(html.begin(), html.end(), link_re), end; l != end; ++l, ++links)
    EXPECT_TRUE(fs::exists(dir_ / "out" / (*l)[1].str())) << (*l)[1];
  EXPECT_EQ(links, notes.size());
  // The viewer once per folder, not in every page.
  EXPECT_TRUE(fs::exists(dir_ / "out" / "replay.js"));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "report.css"));
}

// A folder whose steps.json was dropped after its replay was written (as `occnav reproduce` does
// without --keep-steps) keeps its replay page and data, byte for byte, and stays linked; a folder
// with neither steps nor a replay is still refused.
TEST_F(SweepNotable, AReportKeepsTheReplayOfAFolderWithoutSteps) {
  ASSERT_EQ(run({"sweep", suite().string(), "--out", "out", "--quiet", "--jobs", "1"}).code(), 0);
  ASSERT_EQ(run({"report", (dir_ / "out").string()}).code(), 0);
  const fs::path episodes = dir_ / "out" / "episodes";
  std::vector<fs::path> folders;
  for (const auto& e : fs::directory_iterator(episodes)) folders.push_back(e.path());
  ASSERT_FALSE(folders.empty());
  std::vector<std::string> pages, data;
  for (const fs::path& f : folders) {
    ASSERT_TRUE(fs::remove(f / "steps.json"));
    pages.push_back(slurp(f / "replay.html"));
    data.push_back(slurp(f / "replay-data.js"));
    EXPECT_GT(data.back().size(), 1000u);
  }
  const auto again = run({"report", (dir_ / "out").string()});
  ASSERT_EQ(again.code(), 0) << again.text;
  const std::string html = slurp(dir_ / "out" / "report.html");
  for (std::size_t i = 0; i < folders.size(); ++i) {
    EXPECT_EQ(slurp(folders[i] / "replay.html"), pages[i]);
    EXPECT_EQ(slurp(folders[i] / "replay-data.js"), data[i]);
    EXPECT_NE(html.find("episodes/" + folders[i].filename().string() + "/replay.html"), std::string::npos);
  }
  fs::remove(folders[0] / "replay-data.js");
  const auto refused = run({"report", (dir_ / "out").string()});
  EXPECT_EQ(refused.code(), 2) << refused.text;
  EXPECT_NE(refused.text.find("steps.json"), std::string::npos) << refused.text;
}

TEST_F(SweepNotable, NotableZeroKeepsNone) {
  const auto s = run({"sweep", suite().string(), "--out", "out", "--quiet", "--jobs", "1", "--notable", "0"});
  ASSERT_EQ(s.code(), 0) << s.text;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "episodes"));
}

TEST_F(SweepNotable, ASuiteParameterErrorNamesTheSuiteLine) {
  // Line 6 holds the grid value 30 for consensus_steps, above cmpc's 24-step horizon: rejected at
  // resolution (never run as 24 and stored as 30), naming the suite file and line.
  const fs::path p = dir_ / "bad.yaml";
  spit(p, "name: bad\nplanners: [cmpc]\nscenarios:\n  - file: " + kCorridor +
              "\ngrid:\n  planner.consensus_steps: [8, 30]\n");
  const auto s = run({"sweep", p.string(), "--out", "out", "--quiet"});
  EXPECT_EQ(s.code(), 2) << s.text;
  EXPECT_NE(s.text.find(p.string() + ":6"), std::string::npos) << s.text;
  EXPECT_NE(s.text.find("consensus_steps' = 30 is above the horizon"), std::string::npos) << s.text;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "bad.db"));
  // A planner_params value out of range: the line of the value.
  spit(p, "name: bad\nplanners: [tracker]\nscenarios:\n  - file: " + kCorridor +
              "\nplanner_params:\n  tracker: {lookahead: -1}\n");
  const auto t = run({"sweep", p.string(), "--out", "out", "--quiet"});
  EXPECT_EQ(t.code(), 2) << t.text;
  EXPECT_NE(t.text.find(p.string() + ":6"), std::string::npos) << t.text;
  EXPECT_NE(t.text.find("out of range"), std::string::npos) << t.text;
}

}  // namespace
}  // namespace occnav
