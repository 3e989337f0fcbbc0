// The bending reference path's corridor (path_corridor.hpp) in closed loop: an L-turn around a
// building whose centre stays beyond the short sensor's range, so that under Assumption 1 the
// planners never see it. With the paper's cost alone (C_guide at s(N)) the plan towards a
// guidance point on the second leg cuts the corner through the building; the corridor keeps the
// states near the path.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "occnav/episode/episode.hpp"
#include "support/scene_builder.hpp"

namespace occnav {
namespace {

Scenario l_turn_around_an_unseen_building() {
  Scenario s = test::l_turn_road("l-turn-building", 20.0, 18.0);
  s.sensor.range = 6.6;
  s.sim.time_limit = 60.0;
  // 16 m x 15 m, 2.45 m beside the first leg and 2.4 m beside the second; its centre is at least
  // 9.6 m from every point of the path, beyond the 6.6 m range.
  s.obstacles.push_back(test::block_spec("building", {9.6, 9.95}, std::nullopt, {16.0, 15.0}));
  return s;
}

EpisodeResult run(const std::string& planner, std::vector<std::pair<std::string, std::string>> overrides) {
  EpisodeOptions o;
  o.planner = planner;
  o.overrides = std::move(overrides);
  return run_episode(l_turn_around_an_unseen_building(), o);
}

TEST(PathCorridor, KeepsTheTurnOffAnUnseenBuilding) {
  for (const char* planner : {"mpc-worst", "cmpc"}) {
    const EpisodeResult off = run(planner, {{"path_corridor", "0"}});
    const EpisodeResult on = run(planner, {});
    ASSERT_EQ(off.status, "ok");
    ASSERT_EQ(on.status, "ok");
    EXPECT_GT(off.metrics.collision_static, 0.0) << planner;  // the chord runs through the building
    EXPECT_EQ(on.metrics.collision_static, 0.0) << planner;
    EXPECT_EQ(on.metrics.collision_mover, 0.0) << planner;
    EXPECT_GT(on.metrics.goal_reached, 0.5) << planner;
  }
}

}  // namespace
}  // namespace occnav
