// `occnav reproduce` end to end on 2 generated scenes per family (`--quick --scenes 2`, 45 episodes, so the
// sanitizer build runs it too): every table in every format, both databases with every episode
// finished, REPORT.md with both tables and the claims judged (paired) on the generated scenes,
// and the terminal output ending with the tables.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "occnav_process.hpp"

namespace occnav {
namespace {

namespace fs = std::filesystem;

std::string read_all(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

class ReproduceCli : public testing::TempDirTest {
 protected:
  ReproduceCli() : TempDirTest("reproduce") {}
};

TEST_F(ReproduceCli, SmallRunWritesEveryTableAndTheReport) {
  const fs::path out = dir_ / "results";
  const auto r = testing::run_occnav({"reproduce", "--quick", "--scenes", "2", "--out", out.string(), "--quiet"}, dir_);
  ASSERT_EQ(r.code(), 0) << r.text;

  for (const char* table :
       {"table1-paper", "table1-dense", "table1-crossing", "table2-paper", "table2-dense", "table2-crossing"})
    for (const char* ext : {"md", "csv", "tex", "json"})
      EXPECT_TRUE(fs::is_regular_file(out / (std::string(table) + "." + ext))) << table << "." << ext;
  EXPECT_TRUE(fs::is_regular_file(out / "sweeps" / "table1-quick.db"));
  EXPECT_TRUE(fs::is_regular_file(out / "sweeps" / "table2-quick.db"));

  // Table I on the generated scenes: the five planners, 2 episodes each (2 scenes × 1 seed).
  const auto t1 = nlohmann::json::parse(read_all(out / "table1-crossing.json"));
  ASSERT_TRUE(t1.contains("rows")) << t1.dump();
  ASSERT_EQ(t1["rows"].size(), 5u);
  for (const auto& row : t1["rows"]) EXPECT_EQ(row["episodes"].get<int>(), 2) << row.dump();
  // Table II: the four consensus lengths.
  const auto t2 = nlohmann::json::parse(read_all(out / "table2-crossing.json"));
  ASSERT_EQ(t2["rows"].size(), 4u);
  // The dense family likewise.
  const auto d1 = nlohmann::json::parse(read_all(out / "table1-dense.json"));
  ASSERT_EQ(d1["rows"].size(), 5u);
  for (const auto& row : d1["rows"]) EXPECT_EQ(row["episodes"].get<int>(), 2) << row.dump();
  ASSERT_EQ(nlohmann::json::parse(read_all(out / "table2-dense.json"))["rows"].size(), 4u);

  // 5 planners × 5 scenes (paper, 2 dense, 2 crossing) + 4 lengths × 5 scenes = 45 episodes, none
  // failed (the paper-literal part is not run with --quick).
  EXPECT_NE(r.text.find("45 episodes (0 failed)"), std::string::npos) << r.text;
  const std::string report = read_all(out / "REPORT.md");
  for (const char* part : {"## Table I — comparison of approaches", "## Table II — consensus segment length",
                           "### On the scenario `paper`", "### On 2 generated `crossing` scenes",
                           "### On 2 generated `dense` scenes",
                           "Paired over the 2 scenes both ran", "reproduce --quick --scenes 2", "**T_c = 2 s is best**",
                           "`PLANNER@paper-literal`", "Not run with `--quick`"})
    EXPECT_NE(report.find(part), std::string::npos) << part;
  // The tables come last on the terminal, after the figure lines.
  const auto tables = r.text.rfind("Table II — 2 generated `crossing` scenes");
  ASSERT_NE(tables, std::string::npos) << r.text;
  const auto figures = r.text.find("fig4-velocity");
  if (figures != std::string::npos) {
    EXPECT_GT(tables, figures);
  }
}

}  // namespace
}  // namespace occnav
