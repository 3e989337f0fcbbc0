// Blind points (seen_space.hpp) in closed loop: a narrow view passing a mover that waits behind a
// block beside the route and crosses when the robot comes near. The block hides the mover while
// the robot approaches; when the robot is level with the block, the mover's hiding place is
// outside the 51° view and has never been seen, so the shadow-edge risk regions (which assume an
// emerging obstacle is seen) do not guard it, and the mover is not seen until it is in the path.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "occnav/episode/episode.hpp"
#include "support/scene_builder.hpp"

namespace occnav {
namespace {

Scenario narrow_view_crossing() {
  Scenario s = test::straight_road("narrow-view-crossing", 24.0);
  s.robot.v_ref = 2.2;
  s.sensor.range = 12.0;
  s.sensor.fov = 51.0 * kPi / 180.0;
  s.sim.time_limit = 40.0;
  // The block beside the route, and the mover right behind it (as seen from the start), which
  // starts when the robot is 2.5 m away and crosses the route at 0.8 m/s.
  s.obstacles.push_back(test::block_spec("block", {7.3, -1.85}, std::nullopt, {1.9, 1.9}));
  s.obstacles.push_back(test::block_spec("mover", {9.35, -1.5}, LateralMotion{2.5, 0.8, 3.0}, {1.15, 1.15}));
  // A block on the other side further on, so the route is not an empty road.
  s.obstacles.push_back(test::block_spec("far-block", {15.0, 2.0}));
  return s;
}

EpisodeResult run(const std::string& planner, std::vector<std::pair<std::string, std::string>> overrides) {
  EpisodeOptions o;
  o.planner = planner;
  o.overrides = std::move(overrides);
  return run_episode(narrow_view_crossing(), o);
}

TEST(BlindPoints, GuardAMoverThatLeavesUnseenSpaceOutsideANarrowView) {
  for (const char* planner : {"mpc-worst", "cmpc"}) {
    const EpisodeResult off = run(planner, {{"blind_points", "0"}, {"blind_remembered", "0"}});
    const EpisodeResult on = run(planner, {{"blind_points", "2"}, {"blind_remembered", "2"}});
    ASSERT_EQ(off.status, "ok");
    ASSERT_EQ(on.status, "ok");
    // The mover starts in both (the robot comes within its trigger distance) ...
    EXPECT_EQ(off.metrics.movers_started, 1.0) << planner;
    EXPECT_EQ(on.metrics.movers_started, 1.0) << planner;
    // ... and hits the robot that plans with the shadows of what it sees, but not the one that
    // also guards the space it has never seen.
    EXPECT_GT(off.metrics.collision_mover, 0.0) << planner;
    EXPECT_EQ(on.metrics.collision_mover, 0.0) << planner;
    EXPECT_EQ(on.metrics.collision_static, 0.0) << planner;
    EXPECT_GT(on.metrics.goal_reached, 0.5) << planner;
  }
}

}  // namespace
}  // namespace occnav
