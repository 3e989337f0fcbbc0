// Safety of the results tool through the real binary (issue 15): replacing an output never loses
// the old one (a failing input, a full disk simulated by a file-size limit), the regression gate
// cannot pass vacuously, outputs are never overwritten without --force nor equal to an input,
// one sweep per database, databases readable on read-only media and refused when not occnav's,
// suite names never escape --out, numbers and planner parameters checked strictly, signals stop
// in-flight episodes, and input faults exit 2 naming the file.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "occnav_process.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kCorridor = std::string(OCCNAV_SOURCE_DIR) + "/scenarios/corridor.yaml";

using occnav::testing::slurp;
using occnav::testing::spit;

struct Outcome {
  int code = -1;
  std::string text;
};

// occnav with a file-size limit (RLIMIT_FSIZE, SIGXFSZ ignored): every write past `bytes` fails
// with EFBIG, as on a full disk. util-linux's prlimit sets the limit and runs occnav; SIGXFSZ is
// ignored here, and an ignored signal stays ignored in the children.
Outcome run_with_file_limit(const std::vector<std::string>& args, const fs::path& /*dir*/, rlim_t bytes) {
  std::vector<std::string> all = {"prlimit", "--fsize=" + std::to_string(bytes), "--", OCCNAV_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  ::signal(SIGXFSZ, SIG_IGN);
  const occnav::ProcessResult p = occnav::run_process(all);
  Outcome o;
  o.code = p.started ? p.code() : -1;
  o.text = p.started ? p.out : p.error;
  return o;
}

class Safety : public occnav::testing::TempDirTest {
 protected:
  Safety() : TempDirTest("safety") {}
  Outcome run(const std::vector<std::string>& args) {
    const occnav::testing::ProcessResult r = occnav::testing::run_occnav(args, dir_, true);
    return {r.spawned ? r.code() : -1, r.text};
  }
  // No temporary (".tmp.") entry anywhere under dir_.
  void expect_no_temporaries() {
    for (const auto& e : fs::recursive_directory_iterator(dir_))
      EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << "left behind: " << e.path();
  }
  fs::path suite(const std::string& name, const std::string& seeds, const std::string& extra = "") {
    const fs::path p = dir_ / (name + "-" + std::to_string(std::hash<std::string>{}(seeds + extra)) + ".yaml");
    spit(p, "name: " + name + "\nplanners: [tracker]\nscenarios:\n  - file: " + kCorridor + "\nseeds: " + seeds +
                "\n" + extra);
    return p;
  }
  // A finished sweep database of the tiny suite (seeds as given) at dir_/<folder>/tiny.db.
  fs::path sweep(const std::string& folder, const std::string& seeds = "[1, 2]", const std::string& shard = "0/1") {
    const Outcome o = run({"sweep", suite("tiny", seeds).string(), "--out", folder, "--quiet", "--jobs", "1",
                           "--shard", shard});
    EXPECT_EQ(o.code, 0) << o.text;
    if (shard != "0/1") {
      const auto slash = shard.find('/');
      return dir_ / folder / ("tiny.shard-" + shard.substr(0, slash) + "-of-" + shard.substr(slash + 1) + ".db");
    }
    return dir_ / folder / "tiny.db";
  }
};

// ---- item 2: replacements are built aside and swapped in last ----

TEST_F(Safety, MergeForceWithABrokenInputKeepsTheOldOutput) {
  const fs::path good = sweep("a");
  const std::string precious = (dir_ / "precious.db").string();
  ASSERT_EQ(run({"merge", precious, good.string()}).code, 0);
  const std::string before = slurp(precious);
  for (const std::string& broken_text : {std::string("not a database\n"), slurp(good).substr(0, 4096)}) {
    spit(dir_ / "broken.db", broken_text);  // a text file; a truncated database
    const Outcome o = run({"merge", precious, good.string(), "broken.db", "--force"});
    EXPECT_EQ(o.code, 2) << o.text;
    EXPECT_NE(o.text.find("broken.db"), std::string::npos) << o.text;
    EXPECT_EQ(slurp(precious), before);
  }
  expect_no_temporaries();
}

TEST_F(Safety, MergeForceOnAFullDiskKeepsTheOldOutput) {
  const fs::path good = sweep("a");
  const std::string precious = (dir_ / "precious.db").string();
  ASSERT_EQ(run({"merge", precious, good.string()}).code, 0);
  const std::string before = slurp(precious);
  const Outcome o = run_with_file_limit({"merge", precious, good.string(), "--force"}, dir_, 8192);
  EXPECT_EQ(o.code, 2) << o.text;
  EXPECT_EQ(slurp(precious), before);
  expect_no_temporaries();
}

TEST_F(Safety, RunForceOnAFullDiskKeepsTheOlderRunWhole) {
  ASSERT_EQ(run({"run", kCorridor, "--planner", "tracker", "--out", "ep", "--seed", "1"}).code, 0);
  spit(dir_ / "ep" / "snapshots-marker", "");
  const std::string result = slurp(dir_ / "ep" / "result.json"), steps = slurp(dir_ / "ep" / "steps.json");
  // steps.json is larger than the limit: the new output cannot be completed.
  const Outcome o =
      run_with_file_limit({"run", kCorridor, "--planner", "cmpc", "--out", "ep", "--force"}, dir_, 64 * 1024);
  EXPECT_EQ(o.code, 2) << o.text;
  EXPECT_EQ(slurp(dir_ / "ep" / "result.json"), result);
  EXPECT_EQ(slurp(dir_ / "ep" / "steps.json"), steps);
  expect_no_temporaries();
  // Without the limit the new run replaces all three files, and stale snapshots go.
  fs::create_directories(dir_ / "ep" / "snapshots");
  spit(dir_ / "ep" / "snapshots" / "old.png", "x");
  ASSERT_EQ(run({"run", kCorridor, "--planner", "cmpc", "--out", "ep", "--force"}).code, 0);
  EXPECT_NE(slurp(dir_ / "ep" / "result.json").find("\"cmpc\""), std::string::npos);
  EXPECT_NE(slurp(dir_ / "ep" / "steps.json"), steps);
  EXPECT_FALSE(fs::exists(dir_ / "ep" / "snapshots"));
  EXPECT_TRUE(fs::exists(dir_ / "ep" / "snapshots-marker"));  // not occnav's: kept
  expect_no_temporaries();
}

TEST_F(Safety, TableAndRenderFailuresReplaceNothing) {
  const fs::path db = sweep("a");
  ASSERT_EQ(run({"table", db.string(), "--out", "t.md"}).code, 0);
  const std::string table = slurp(dir_ / "t.md");
  EXPECT_EQ(run_with_file_limit({"table", db.string(), "--out", "t.md", "--force", "--format", "json"}, dir_, 16).code,
            2);
  EXPECT_EQ(slurp(dir_ / "t.md"), table);
  ASSERT_EQ(run({"run", kCorridor, "--planner", "tracker", "--out", "ep"}).code, 0);
  ASSERT_EQ(run({"render", "ep", "--times", "1", "--out", "snaps"}).code, 0);
  const std::string png = slurp(dir_ / "snaps" / "snapshot_t001.00.png");
  // A failing input (--times past the end) and a full disk: the old snapshots stay.
  EXPECT_EQ(run({"render", "ep", "--times", "1,9999", "--out", "snaps", "--force"}).code, 2);
  EXPECT_EQ(run_with_file_limit({"render", "ep", "--times", "2", "--out", "snaps", "--force"}, dir_, 1024).code, 2);
  EXPECT_EQ(slurp(dir_ / "snaps" / "snapshot_t001.00.png"), png);
  EXPECT_FALSE(fs::exists(dir_ / "snaps" / "snapshot_t002.00.png"));
  expect_no_temporaries();
}

// ---- item 3: the gate cannot pass vacuously ----

TEST_F(Safety, CheckUpdateRefusesAnEmptyOrUnfinishedDatabase) {
  // An empty database: the sweep of 0 of its cases (interrupted at once is hard to time; an
  // empty merge of a shard that ran nothing gives one with no episodes).
  const fs::path shard = sweep("s", "[1]", "1/2");  // one case, index 0: shard 1 runs nothing
  Outcome o = run({"check", shard.string(), "--baseline", "b.json", "--update"});
  EXPECT_EQ(o.code, 2) << o.text;
  EXPECT_FALSE(fs::exists(dir_ / "b.json"));
  const fs::path half = sweep("h", "[1, 2]", "0/2");  // 1 of 2 cases
  o = run({"check", half.string(), "--baseline", "b.json", "--update"});
  EXPECT_EQ(o.code, 2) << o.text;
  EXPECT_NE(o.text.find("1 of the suite's 2"), std::string::npos) << o.text;
  EXPECT_FALSE(fs::exists(dir_ / "b.json"));
}

TEST_F(Safety, CheckFailsOnMissingCasesAndOtherSuites) {
  const fs::path db = sweep("a", "[1, 2]");
  ASSERT_EQ(run({"check", db.string(), "--baseline", "b.json", "--update"}).code, 0);
  EXPECT_EQ(run({"check", db.string(), "--baseline", "b.json"}).code, 0);
  // The same suite with a case deleted: exit 1, the case named.
  ASSERT_EQ(run({"merge", "part.db", sweep("p", "[1, 2]", "0/2").string()}).code, 0);
  Outcome o = run({"check", "part.db", "--baseline", "b.json"});
  EXPECT_EQ(o.code, 1) << o.text;
  EXPECT_NE(o.text.find("missing from the results"), std::string::npos) << o.text;
  // Another suite (other seeds): exit 1.
  o = run({"check", sweep("other", "[3, 4]").string(), "--baseline", "b.json"});
  EXPECT_EQ(o.code, 1) << o.text;
}

TEST_F(Safety, CheckRefusesMalformedBaselines) {
  const fs::path db = sweep("a", "[1]");
  ASSERT_EQ(run({"check", db.string(), "--baseline", "b.json", "--update"}).code, 0);
  const json good = json::parse(slurp(dir_ / "b.json"));
  const std::string case_id = good.at("cases").begin().key();
  std::vector<std::pair<std::string, json>> bad;
  auto with = [&](const std::string& what, auto edit) {
    json b = good;
    edit(b);
    bad.emplace_back(what, b);
  };
  with("groups: []", [](json& b) { b["groups"] = json::array(); });
  with("groups: {}", [](json& b) { b["groups"] = json::object(); });
  with("cases: {}", [](json& b) { b["cases"] = json::object(); });
  with("no cases", [](json& b) { b.erase("cases"); });
  with("string metric in a group", [](json& b) { b["groups"]["tracker"]["lat_vel_range"] = "1.0"; });
  with("string metric in a case", [&](json& b) { b["cases"][case_id]["collision"] = "0"; });
  with("string episodes", [](json& b) { b["groups"]["tracker"]["episodes"] = "2"; });
  with("negative episodes", [](json& b) { b["groups"]["tracker"]["episodes"] = -1; });
  with("seed as text", [&](json& b) { b["cases"][case_id]["seed"] = "1"; });
  with("bad status", [&](json& b) { b["cases"][case_id]["status"] = 3; });
  with("empty rule", [](json& b) { b["rules"]["collision"] = json::object(); });
  with("no rules", [](json& b) { b["rules"] = json::object(); });
  with("no gating rule", [](json& b) {
    for (auto& [k, r] : b["rules"].items()) r["gate"] = false;
  });
  with("unknown metric rule", [](json& b) {
    b["rules"]["colision"] = {{"direction", "lower"}, {"rel_tol", 0}, {"abs_tol", 0}, {"gate", true}};
  });
  with("group not an object", [](json& b) { b["groups"]["tracker"] = 1; });
  with("no suite hash", [](json& b) { b.erase("suite_hash"); });
  for (const auto& [what, b] : bad) {
    spit(dir_ / "bad.json", b.dump(2));
    const Outcome o = run({"check", db.string(), "--baseline", "bad.json"});
    EXPECT_EQ(o.code, 2) << what << ": " << o.text;
    EXPECT_NE(o.text.find("bad.json"), std::string::npos) << what << ": " << o.text;
  }
}

// ---- item 5: no output overwritten without --force, none equal to an input ----

TEST_F(Safety, OutputsAreNotOverwrittenWithoutForceNorEqualToInputs) {
  const fs::path db = sweep("a", "[1]");
  ASSERT_EQ(run({"check", db.string(), "--baseline", "b.json", "--update"}).code, 0);
  const std::string baseline = slurp(dir_ / "b.json");
  // --junit naming the baseline or the results: refused even with --force.
  for (const std::string& target : {std::string("b.json"), db.string()}) {
    const Outcome o = run({"check", db.string(), "--baseline", "b.json", "--junit", target, "--force"});
    EXPECT_EQ(o.code, 2) << o.text;
  }
  EXPECT_EQ(slurp(dir_ / "b.json"), baseline);
  spit(dir_ / "j.xml", "keep");
  EXPECT_EQ(run({"check", db.string(), "--baseline", "b.json", "--junit", "j.xml"}).code, 2);
  EXPECT_EQ(slurp(dir_ / "j.xml"), "keep");
  EXPECT_EQ(run({"check", db.string(), "--baseline", "b.json", "--junit", "j.xml", "--force"}).code, 0);
  EXPECT_NE(slurp(dir_ / "j.xml").find("<testsuites"), std::string::npos);
  // table --out the database itself.
  EXPECT_EQ(run({"table", db.string(), "--out", db.string(), "--force"}).code, 2);
  // render: figure, snapshot folder.
  ASSERT_EQ(run({"run", kCorridor, "--planner", "tracker", "--out", "ep"}).code, 0);
  spit(dir_ / "f.png", "keep");
  EXPECT_EQ(run({"render", "ep", "--velocity-figure", "f.png"}).code, 2);
  EXPECT_EQ(slurp(dir_ / "f.png"), "keep");
  EXPECT_EQ(run({"render", "ep", "--velocity-figure", "ep/result.json", "--force"}).code, 2);
  fs::create_directories(dir_ / "snaps");
  spit(dir_ / "snaps" / "mine.txt", "keep");
  EXPECT_EQ(run({"render", "ep", "--times", "1", "--out", "snaps"}).code, 2);
  EXPECT_EQ(slurp(dir_ / "snaps" / "mine.txt"), "keep");
  // benchmark --json.
  spit(dir_ / "bench.json", "keep");
  EXPECT_EQ(run({"benchmark", kCorridor, "--planner", "tracker", "--repeat", "1", "--json", "bench.json"}).code, 2);
  EXPECT_EQ(slurp(dir_ / "bench.json"), "keep");
  EXPECT_EQ(run({"benchmark", kCorridor, "--planner", "tracker", "--repeat", "1", "--json", kCorridor, "--force"}).code,
            2);
}

// ---- item 7: one sweep per database ----

TEST_F(Safety, ASecondSweepOnTheSameDatabaseIsRefusedNamingTheHolder) {
  fs::create_directories(dir_ / "a");
  // Hold the lock as a sweep does (an flock on tiny.db.lock) from this process.
  const fs::path lock = dir_ / "a" / "tiny.db.lock";
  const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const std::string who = "pid 4242 on testhost since 2026-01-01T00:00:00Z\n";
  ASSERT_EQ(::write(fd, who.data(), who.size()), static_cast<ssize_t>(who.size()));
  const Outcome o = run({"sweep", suite("tiny", "[1]").string(), "--out", "a", "--quiet"});
  EXPECT_EQ(o.code, 2) << o.text;
  EXPECT_NE(o.text.find("pid 4242 on testhost"), std::string::npos) << o.text;
  EXPECT_FALSE(fs::exists(dir_ / "a" / "tiny.db"));
  ::close(fd);
  // Released: the sweep runs, and leaves no lock file behind.
  EXPECT_EQ(run({"sweep", suite("tiny", "[1]").string(), "--out", "a", "--quiet"}).code, 0);
  EXPECT_FALSE(fs::exists(lock));
}

// ---- item 8: complete databases are single files, readable read-only ----

TEST_F(Safety, AFinishedDatabaseIsReadOnReadOnlyMedia) {
  const fs::path db = sweep("a", "[1]");
  EXPECT_FALSE(fs::exists(db.string() + "-wal"));
  EXPECT_FALSE(fs::exists(db.string() + "-shm"));
  ASSERT_EQ(run({"check", db.string(), "--baseline", "b.json", "--update"}).code, 0);
  // Read-only folder and file (root ignores permission bits, so a read-only file of a folder
  // whose write bit is cleared is the closest test; SQLite must not need to create anything).
  fs::permissions(db, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  fs::permissions(dir_ / "a", fs::perms::owner_read | fs::perms::owner_exec);
  Outcome o = run({"table", db.string()});
  EXPECT_EQ(o.code, 0) << o.text;
  o = run({"check", db.string(), "--baseline", "b.json"});
  EXPECT_EQ(o.code, 0) << o.text;
  fs::permissions(dir_ / "a", fs::perms::owner_all);
  EXPECT_FALSE(fs::exists(db.string() + "-wal"));
}

// ---- items 12, 13: foreign, corrupt, truncated databases ----

TEST_F(Safety, DatabasesThatAreNotOccnavsAreInputErrors) {
  const fs::path good = sweep("a", "[1]");
  fs::create_directories(dir_ / "f");
  // A text file, SQLite's header followed by garbage, and a truncated copy of a good database.
  const std::vector<std::pair<std::string, std::string>> files = {
      {"text.db", "just some text\n"},
      {"empty-ish.db", std::string("SQLite format 3") + std::string(1, '\0') + "garbage"},
      {"truncated.db", slurp(good).substr(0, slurp(good).size() / 2)},
  };
  for (const auto& [name, content] : files) {
    spit(dir_ / name, content);
    for (const std::vector<std::string>& cmd :
         {std::vector<std::string>{"table", name}, std::vector<std::string>{"check", name, "--baseline", "b.json"},
          std::vector<std::string>{"merge", "m.db", name}}) {
      const Outcome o = run(cmd);
      EXPECT_EQ(o.code, 2) << cmd[0] << " " << name << ": " << o.text;
      EXPECT_NE(o.text.find(name), std::string::npos) << o.text;
    }
  }
  // A text file where the sweep's database goes: refused, untouched.
  spit(dir_ / "f" / "tiny.db", "notes\n");
  const Outcome o = run({"sweep", suite("tiny", "[1]").string(), "--out", "f", "--quiet"});
  EXPECT_EQ(o.code, 2) << o.text;
  EXPECT_EQ(slurp(dir_ / "f" / "tiny.db"), "notes\n");
}

TEST_F(Safety, MergeOfSomeShardsWarns) {
  const fs::path s0 = sweep("s", "[1, 2, 3]", "0/3"), s1 = sweep("s", "[1, 2, 3]", "1/3");
  const Outcome o = run({"merge", "m.db", s0.string(), s1.string()});
  EXPECT_EQ(o.code, 0) << o.text;
  EXPECT_NE(o.text.find("2 of the suite's 3 cases"), std::string::npos) << o.text;
}

// ---- item 9: the suite name never escapes --out ----

TEST_F(Safety, SuiteNamesThatArePathsAreRefused) {
  fs::create_directories(dir_ / "deep" / "er");
  for (const std::string name : {"../../escape", "a/b", ".hidden", "\"..\"", "x\\\\y"}) {
    const fs::path p = dir_ / "deep" / "er" / "s.yaml";
    spit(p, "name: " + name + "\nplanners: [tracker]\nscenarios:\n  - file: " + kCorridor + "\n");
    const Outcome o = run({"sweep", p.string(), "--out", (dir_ / "deep" / "er" / "out").string(), "--quiet"});
    EXPECT_EQ(o.code, 2) << name << ": " << o.text;
    EXPECT_NE(o.text.find("s.yaml"), std::string::npos) << o.text;
  }
  EXPECT_FALSE(fs::exists(dir_ / "escape"));
  EXPECT_FALSE(fs::exists(dir_ / "deep" / "er" / "out"));
}

// ---- item 10: numbers and planner parameters checked strictly ----

TEST_F(Safety, SeedsAndNumbersAreParsedStrictly) {
  for (const std::string seed : {"-1", "18446744073709551616", "1e23", "0x10", "2^64", "true", "1.5", ""}) {
    const Outcome o = run({"run", kCorridor, "--planner", "tracker", "--seed", seed, "--out", "o"});
    EXPECT_EQ(o.code, 2) << "--seed " << seed << ": " << o.text;
    EXPECT_NE(o.text.find("--seed"), std::string::npos) << o.text;
  }
  EXPECT_FALSE(fs::exists(dir_ / "o"));
  EXPECT_EQ(run({"run", kCorridor, "--planner", "tracker", "--seed", "18446744073709551615", "--out", "o"}).code, 0);
  for (const std::string set : {"planner.lookahead=0x10", "planner.lookahead=true", "planner.lookahead=inf",
                                 "planner.lookahead=nan"}) {
    const Outcome o = run({"run", kCorridor, "--planner", "tracker", "--set", set, "--out", "p"});
    EXPECT_EQ(o.code, 2) << set << ": " << o.text;
    EXPECT_NE(o.text.find("lookahead"), std::string::npos) << o.text;
  }
}

TEST_F(Safety, StepCountsAboveTheHorizonAreRefused) {
  for (const std::string set : {"planner.consensus_steps=30", "planner.warm_start_shift=25"}) {
    const Outcome o = run({"run", kCorridor, "--planner", "cmpc", "--set", set, "--out", "o"});
    EXPECT_EQ(o.code, 2) << set << ": " << o.text;
    EXPECT_NE(o.text.find(set.substr(8, set.find('=') - 8)), std::string::npos) << o.text;
    EXPECT_NE(o.text.find("horizon"), std::string::npos) << o.text;
  }
  const Outcome o = run({"run", kCorridor, "--planner", "control-tree", "--set", "planner.horizon_steps=10", "--set",
                         "planner.trunk_steps=11", "--out", "o"});
  EXPECT_EQ(o.code, 2) << o.text;
  EXPECT_NE(o.text.find("trunk_steps"), std::string::npos) << o.text;
  EXPECT_FALSE(fs::exists(dir_ / "o"));
  // At the horizon: accepted.
  EXPECT_EQ(run({"run", kCorridor, "--planner", "cmpc", "--set", "planner.consensus_steps=24", "--out", "o"}).code, 0);
}

TEST_F(Safety, MisspeltPlannerNamesAndKeysInSuitesAreRefused) {
  for (const std::string pp : {"planner_params:\n  trakcer: {lookahead: 2}\n",
                                "planner_params:\n  tracker: {lookahed: 2}\n",
                                "planner_params:\n  \"*\": {lookahed: 2}\n",
                                "planner_params:\n  tracker: {lookahead: 0x10}\n",
                                "planner_params:\n  tracker: {lookahead: true}\n"}) {
    const Outcome o = run({"validate", suite("tiny", "[1]", pp).string()});
    const Outcome s = run({"sweep", suite("tiny", "[1]", pp).string(), "--out", "o", "--quiet"});
    EXPECT_EQ(s.code, 2) << pp << s.text;
    EXPECT_TRUE(o.text.find("lookahe") != std::string::npos || o.text.find("trakcer") != std::string::npos ||
                s.text.find("lookahead") != std::string::npos)
        << pp << o.text << s.text;
  }
  EXPECT_FALSE(fs::exists(dir_ / "o" / "tiny.db"));
}

// ---- item 13: bad render inputs ----

TEST_F(Safety, RenderRefusesForeignOrMalformedEpisodes) {
  ASSERT_EQ(run({"run", kCorridor, "--planner", "tracker", "--out", "ep"}).code, 0);
  const json steps = json::parse(slurp(dir_ / "ep" / "steps.json"));
  const json result = json::parse(slurp(dir_ / "ep" / "result.json"));
  auto stage = [&](const json& r, const json& s) {
    fs::remove_all(dir_ / "c");
    fs::create_directories(dir_ / "c");
    fs::copy_file(dir_ / "ep" / "trace.csv", dir_ / "c" / "trace.csv");
    spit(dir_ / "c" / "result.json", r.dump());
    spit(dir_ / "c" / "steps.json", s.dump());
  };
  std::vector<std::tuple<std::string, json, json>> bad;
  {
    json s = steps;
    s["format"] = "occnav-steps-2";
    bad.emplace_back("unknown format", result, s);
  }
  {
    json s = steps;
    s.erase("format");
    bad.emplace_back("no format", result, s);
  }
  bad.emplace_back("a list", result, steps.at("steps"));
  {
    json s = steps;
    s["steps"][0]["pose"][0] = 1e300;
    bad.emplace_back("pose 1e300", result, s);
  }
  {
    json s = steps;
    s["steps"][1]["t"] = "soon";
    bad.emplace_back("time as text", result, s);
  }
  {
    json s = steps;
    s["steps"][2]["obstacles"] = json::array();
    bad.emplace_back("obstacles missing", result, s);
  }
  {
    json r = result;
    r["scenario"]["name"] = "paper";
    bad.emplace_back("another scenario", r, steps);
  }
  {
    json r = result;
    r["events"] = json::array({{{"t", "x"}, {"kind", "collision"}}});
    bad.emplace_back("event time as text", r, steps);
  }
  for (const auto& [what, r, s] : bad) {
    stage(r, s);
    const Outcome o = run({"render", "c", "--times", "1", "--out", "snaps", "--force"});
    EXPECT_EQ(o.code, 2) << what << ": " << o.text;
    EXPECT_NE(o.text.find("c/"), std::string::npos) << what << ": " << o.text;
    EXPECT_FALSE(fs::exists(dir_ / "snaps")) << what;
  }
  // --times past the episode; --view and --extent outside their ranges.
  stage(result, steps);
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{"--times", "99999"}, std::vector<std::string>{"--times", "-1"},
        std::vector<std::string>{"--extent", "1e-5"}, std::vector<std::string>{"--view", "10,0,1e-300"},
        std::vector<std::string>{"--view", "1e300,0,10"}}) {
    std::vector<std::string> args = {"render", "c", "--out", "snaps", "--force"};
    args.insert(args.end(), extra.begin(), extra.end());
    const Outcome o = run(args);
    EXPECT_EQ(o.code, 2) << extra[0] << " " << extra[1] << ": " << o.text;
  }
}

}  // namespace
