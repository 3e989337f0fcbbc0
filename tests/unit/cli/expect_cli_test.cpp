// `expect:` of format 2 as a gate (issue 17): `occnav run` exits 1 when a declared outcome did not
// happen and 0 when every one did, writes its output either way, and says which outcome failed
// on stderr and in result.json's "expect". The blind tracker gives known outcomes: on a straight
// 10 m route with a block on it, it drives through the block (collision, goal reached, so no
// success); without the block it reaches the goal cleanly.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "occnav_process.hpp"

namespace occnav {
namespace {

using testing::run_occnav;
using testing::slurp;
using testing::spit;

class ExpectCli : public testing::TempDirTest {
 protected:
  ExpectCli() : TempDirTest("expect") {}

  // A format 2 scene; `block` puts a 1 m box on the route at x = 5; `expect` is the block's text.
  std::string scene(bool block, const std::string& expect) {
    std::string y = "format: 2\nname: gate\nrobot:\n  start: {x: 0, y: 0, theta_deg: 0}\n  goal: {x: 10, y: 0}\n"
                    "sim: {time_limit: 20}\n";
    y += block ? "obstacles:\n  - {name: B, center: [5, 0], size: [1, 1]}\n" : "";
    if (!expect.empty()) y += "expect: " + expect + "\n";
    const std::string path = (dir_ / ("scene-" + std::to_string(++n_) + ".yaml")).string();
    spit(path, y);
    return path;
  }
  testing::ProcessResult run(const std::string& scene_file, const std::string& out) {
    return run_occnav({"run", scene_file, "--planner", "tracker", "--out", (dir_ / out).string()}, dir_);
  }
  nlohmann::json result(const std::string& out) { return nlohmann::json::parse(slurp(dir_ / out / "result.json")); }

  int n_ = 0;
};

TEST_F(ExpectCli, ACollisionWhereNoneIsDeclaredIsExitOne) {
  const auto r = run(scene(true, "{collision: false}"), "a");
  EXPECT_EQ(r.code(), 1) << r.text;
  EXPECT_NE(r.text.find("expectation not met: collision: expected false, got true"), std::string::npos) << r.text;
  EXPECT_NE(r.text.find(", B)"), std::string::npos) << r.text;  // the obstacle it hit
  const auto j = result("a");  // the output is written all the same
  EXPECT_TRUE(j["metrics"]["collision"].get<bool>());
  EXPECT_EQ(j["expect"]["collision"], false);
  EXPECT_EQ(j["expect"]["met"], false);
  ASSERT_EQ(j["expect"]["failures"].size(), 1u);
}

TEST_F(ExpectCli, DeclaredOutcomesThatHappenAreExitZero) {
  const auto r = run(scene(true, "{collision: true, success: false}"), "b");
  EXPECT_EQ(r.code(), 0) << r.text;
  EXPECT_EQ(r.text.find("expectation not met"), std::string::npos) << r.text;
  const auto j = result("b");
  EXPECT_EQ(j["expect"]["met"], true);
  EXPECT_TRUE(j["expect"]["failures"].empty());

  const auto clear = run(scene(false, "{collision: false, success: true}"), "c");
  EXPECT_EQ(clear.code(), 0) << clear.text;
  EXPECT_TRUE(result("c")["metrics"]["success"].get<bool>());
}

TEST_F(ExpectCli, EachFailedOutcomeIsNamed) {
  // Through the block: the goal is reached but it is no success.
  const auto r = run(scene(true, "{success: true}"), "d");
  EXPECT_EQ(r.code(), 1) << r.text;
  EXPECT_NE(r.text.find("success: expected true, got false (goal reached after a collision)"), std::string::npos)
      << r.text;
  // Both wrong at once: two lines.
  const auto both = run(scene(false, "{collision: true, success: false}"), "e");
  EXPECT_EQ(both.code(), 1) << both.text;
  EXPECT_NE(both.text.find("collision: expected true, got false"), std::string::npos) << both.text;
  EXPECT_NE(both.text.find("success: expected false, got true"), std::string::npos) << both.text;
  EXPECT_EQ(result("e")["expect"]["failures"].size(), 2u);
}

TEST_F(ExpectCli, NoExpectNoGateNoKey) {
  const auto r = run(scene(true, ""), "f");  // a collision without expect: a result, exit 0
  EXPECT_EQ(r.code(), 0) << r.text;
  EXPECT_FALSE(result("f").contains("expect"));
  const auto f1 = run_occnav({"run", std::string(OCCNAV_SOURCE_DIR) + "/scenarios/corridor.yaml", "--planner", "tracker",
                              "--out", (dir_ / "g").string()},
                             dir_);
  EXPECT_EQ(f1.code(), 0) << f1.text;
  EXPECT_FALSE(result("g").contains("expect"));
}

}  // namespace
}  // namespace occnav
