// Output safety through the real binary (issue 8): results and tables are written atomically
// (a temporary file, then a rename: a hard link to the old file keeps the old bytes, no
// temporary is left behind), and an existing output is not overwritten without --force, for
// `run`, `sweep --out`, `table --out` and `reproduce --out`.
#include <fcntl.h>
#include <gtest/gtest.h>
#include "occnav_process.hpp"
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const std::string kCorridor = std::string(OCCNAV_SOURCE_DIR) + "/scenarios/corridor.yaml";

using occnav::testing::slurp;
using occnav::testing::spit;

ino_t inode_of(const fs::path& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 ? st.st_ino : 0;
}

struct Outcome {
  int code = -1;
  std::string text;
};

class OutputSafety : public occnav::testing::TempDirTest {
 protected:
  OutputSafety() : TempDirTest("outsafe") {}
  Outcome run(const std::vector<std::string>& args) {
    const occnav::testing::ProcessResult r = occnav::testing::run_occnav(args, dir_);
    return {r.spawned ? r.code() : -1, r.text};
  }
  // No "*.tmp.*" file anywhere under `d`.
  static bool no_temporaries(const fs::path& d) {
    for (const auto& e : fs::recursive_directory_iterator(d))
      if (e.path().filename().string().find(".tmp.") != std::string::npos) return false;
    return true;
  }
  // A tiny suite of two tracker episodes.
  fs::path tiny_suite(const std::string& seeds = "[1, 2]") {
    const fs::path p = dir_ / "tiny.yaml";
    spit(p, "name: tiny\nplanners: [tracker]\nscenarios:\n  - file: " + kCorridor + "\nseeds: " + seeds + "\n");
    return p;
  }
};

TEST_F(OutputSafety, RunRefusesANonEmptyFolderAndReplacesFilesAtomicallyWithForce) {
  const fs::path out = dir_ / "run";
  fs::create_directories(out);
  spit(out / "result.json", "old result\n");
  fs::create_hard_link(out / "result.json", dir_ / "old-result.json");
  Outcome o = run({"run", kCorridor, "--planner", "tracker", "--out", out.string()});
  EXPECT_EQ(o.code, 2) << o.text;
  EXPECT_NE(o.text.find("--force"), std::string::npos) << o.text;
  EXPECT_EQ(slurp(out / "result.json"), "old result\n");
  EXPECT_FALSE(fs::exists(out / "trace.csv"));
  // With --force: new files, by rename (the hard link still holds the old bytes).
  o = run({"run", kCorridor, "--planner", "tracker", "--out", out.string(), "--force"});
  ASSERT_EQ(o.code, 0) << o.text;
  EXPECT_EQ(slurp(dir_ / "old-result.json"), "old result\n");
  EXPECT_NE(slurp(out / "result.json"), "old result\n");
  EXPECT_NE(inode_of(out / "result.json"), inode_of(dir_ / "old-result.json"));
  EXPECT_TRUE(fs::exists(out / "trace.csv"));
  EXPECT_TRUE(no_temporaries(out));
}

TEST_F(OutputSafety, RunRefusesAFileAsOutputFolder) {
  spit(dir_ / "afile", "x");
  const Outcome o = run({"run", kCorridor, "--planner", "tracker", "--out", (dir_ / "afile").string(), "--force"});
  EXPECT_EQ(o.code, 2) << o.text;
  EXPECT_EQ(slurp(dir_ / "afile"), "x");
}

TEST_F(OutputSafety, SweepNeverOverwritesADatabaseOfAnotherSuite) {
  const fs::path out = dir_ / "sweep";
  Outcome o = run({"sweep", tiny_suite().string(), "--out", out.string(), "--quiet", "--jobs", "1"});
  ASSERT_EQ(o.code, 0) << o.text;
  const fs::path db = out / "tiny.db";
  ASSERT_TRUE(fs::exists(db));
  // The same suite name with other cases: refused, the database is untouched.
  const std::string before = slurp(db);
  o = run({"sweep", tiny_suite("[1, 2, 3]").string(), "--out", out.string(), "--quiet"});
  EXPECT_EQ(o.code, 2) << o.text;
  EXPECT_NE(o.text.find("tiny.db"), std::string::npos) << o.text;
  EXPECT_EQ(slurp(db), before);
  // A file where the database belongs is refused too.
  fs::remove_all(out);
  fs::create_directories(out / "tiny.db");
  o = run({"sweep", tiny_suite().string(), "--out", out.string(), "--quiet"});
  EXPECT_EQ(o.code, 2) << o.text;
  // --out naming a file: refused, the file untouched.
  spit(dir_ / "plain", "keep");
  o = run({"sweep", tiny_suite().string(), "--out", (dir_ / "plain").string(), "--quiet"});
  EXPECT_EQ(o.code, 2) << o.text;
  EXPECT_EQ(slurp(dir_ / "plain"), "keep");
}

TEST_F(OutputSafety, TableOutIsReplacedOnlyWithForceAndAtomically) {
  const fs::path out = dir_ / "sweep";
  ASSERT_EQ(run({"sweep", tiny_suite().string(), "--out", out.string(), "--quiet", "--jobs", "1"}).code, 0);
  const std::string db = (out / "tiny.db").string();
  const fs::path table = dir_ / "table.md";
  Outcome o = run({"table", db, "--out", table.string()});
  ASSERT_EQ(o.code, 0) << o.text;
  const std::string first = slurp(table);
  EXPECT_NE(first.find("|"), std::string::npos) << first;
  // Existing file: refused without --force.
  spit(table, "hand-edited\n");
  fs::create_hard_link(table, dir_ / "old-table.md");
  o = run({"table", db, "--out", table.string()});
  EXPECT_EQ(o.code, 2) << o.text;
  EXPECT_NE(o.text.find("--force"), std::string::npos) << o.text;
  EXPECT_EQ(slurp(table), "hand-edited\n");
  // --force: replaced by rename.
  o = run({"table", db, "--out", table.string(), "--force"});
  ASSERT_EQ(o.code, 0) << o.text;
  EXPECT_EQ(slurp(table), first);
  EXPECT_EQ(slurp(dir_ / "old-table.md"), "hand-edited\n");
  EXPECT_TRUE(no_temporaries(dir_));
  // A folder as --out: refused.
  o = run({"table", db, "--out", dir_.string(), "--force"});
  EXPECT_EQ(o.code, 2) << o.text;
}

TEST_F(OutputSafety, ReproduceRefusesAForeignNonEmptyFolder) {
  const fs::path out = dir_ / "results";
  fs::create_directories(out);
  spit(out / "notes.txt", "mine\n");
  const Outcome o = run({"reproduce", "--quick", "--out", out.string(), "--quiet"});
  EXPECT_EQ(o.code, 2) << o.text;
  EXPECT_NE(o.text.find("--force"), std::string::npos) << o.text;
  EXPECT_EQ(slurp(out / "notes.txt"), "mine\n");
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(out)) n += e.is_regular_file() || e.is_directory() ? 1 : 0;
  EXPECT_EQ(n, 1u);
}

}  // namespace
