// `occnav render` accepts an episode whatever way it ended: goal reached, a collision (with
// stop_on_collision), stalled (the deadlock stop), the time limit, an error (wall-clock limit).
// Each is run with `occnav run`, its result.json checked for the ending, then rendered.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "occnav/episode/record.hpp"
#include "occnav_process.hpp"

namespace occnav {
namespace {

namespace fs = std::filesystem;
using testing::run_occnav;

class RenderEndings : public testing::TempDirTest {
 protected:
  RenderEndings() : TempDirTest("render-endings") {}

  // A straight 12 m road; `extra` is appended (obstacles, sim settings).
  fs::path scenario(const std::string& name, const std::string& extra) {
    const fs::path p = dir_ / (name + ".yaml");
    std::ofstream(p) << "name: " << name << "\n"
                     << "robot:\n  start: {x: 0, y: 0, theta_deg: 0}\n  goal: {x: 12, y: 0}\n"
                     << extra;
    return p;
  }

  // Runs the episode, returns its result.json, and renders it at `times` (skipping when OSMesa is
  // absent). `times` must lie within the recorded episode (render refuses others).
  nlohmann::json run_and_render(const fs::path& yaml, const std::vector<std::string>& extra_args,
                                const std::string& times = "0.5") {
    const fs::path out = dir_ / (yaml.stem().string() + "-out");
    std::vector<std::string> args = {"run", yaml.string(), "--planner", "tracker", "--out", out.string()};
    args.insert(args.end(), extra_args.begin(), extra_args.end());
    const auto run = run_occnav(args, dir_);
    EXPECT_EQ(run.code(), 0) << run.text;
    std::ifstream in(out / "result.json");
    const nlohmann::json result = nlohmann::json::parse(in);
    const auto render = run_occnav({"render", out.string(), "--times", times, "--size", "64x64"}, dir_);
    if (render.code() == 2 && render.text.find("unavailable") != std::string::npos) {
      rendered_ = false;
      return result;
    }
    EXPECT_EQ(render.code(), 0) << render.text;
    // The step at `times`, or the start when none was recorded.
    EXPECT_TRUE(fs::exists(out / "snapshots" / "snapshot_t000.50.png") ||
                fs::exists(out / "snapshots" / "snapshot_t000.00.png"))
        << render.text;
    rendered_ = true;
    return result;
  }

  static bool has_event(const nlohmann::json& result, const std::string& kind) {
    for (const auto& e : result.at("events"))
      if (e.at("kind") == kind) return true;
    return false;
  }

  bool rendered_ = false;
};

TEST(EventKinds, EveryKindReadsBack) {
  for (EventKind k : kEventKinds) {
    const auto back = event_kind_from(to_string(k));
    ASSERT_TRUE(back.has_value()) << to_string(k);
    EXPECT_EQ(*back, k);
  }
  EXPECT_FALSE(event_kind_from("teleported").has_value());
  EXPECT_EQ(to_string(*event_kind_from("stalled")), std::string("stalled"));
}

TEST_F(RenderEndings, GoalReached) {
  const auto r = run_and_render(scenario("goal", ""), {});
  EXPECT_TRUE(r["metrics"]["success"].get<bool>());
  EXPECT_TRUE(has_event(r, "goal_reached"));
}

TEST_F(RenderEndings, CollisionWithStopOnCollision) {
  const auto r = run_and_render(scenario("crash", "obstacles:\n  - {name: Wall, center: [6, 0]}\n"
                                                  "sim: {stop_on_collision: true}\n"),
                                {});
  EXPECT_TRUE(r["metrics"]["collision"].get<bool>());
  EXPECT_TRUE(has_event(r, "collision"));
  EXPECT_FALSE(r["metrics"]["success"].get<bool>());
}

TEST_F(RenderEndings, Stalled) {
  const auto r = run_and_render(scenario("stall", ""), {"--set", "planner.v_ref=0"});
  EXPECT_TRUE(has_event(r, "stalled"));
  EXPECT_FALSE(r["metrics"]["success"].get<bool>());
  // The default stall time: standing from t = 0, the episode ends at 10 s.
  EXPECT_NEAR(r["metrics"]["duration"].get<double>(), 10.0, 1e-9);
  if (!rendered_) GTEST_SKIP() << "rendering unavailable in this build";
}

TEST_F(RenderEndings, TimeLimit) {
  const auto r = run_and_render(scenario("slow", "sim: {time_limit: 3}\n"), {"--set", "planner.v_ref=0.5"});
  EXPECT_FALSE(r["metrics"]["success"].get<bool>());
  EXPECT_NEAR(r["metrics"]["duration"].get<double>(), 3.0, 1e-9);
  EXPECT_FALSE(has_event(r, "stalled"));
  EXPECT_FALSE(has_event(r, "goal_reached"));
}

TEST_F(RenderEndings, Error) {
  // A wall-clock limit far below one control step's cost ends the episode with an error status
  // before its first plan: no step is recorded, and render draws the start.
  const auto r = run_and_render(scenario("err", "obstacles:\n  - {name: Box, center: [6, 3]}\n"),
                                {"--wall-clock-limit", "1e-9"}, "0");
  EXPECT_EQ(r["status"].get<std::string>().rfind("error:", 0), 0u) << r["status"];
  if (rendered_ && r["metrics"]["steps"].get<long>() == 0) {
    EXPECT_TRUE(fs::exists(dir_ / "err-out" / "snapshots" / "snapshot_t000.00.png"));
  }
}

}  // namespace
}  // namespace occnav
