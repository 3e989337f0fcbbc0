// The short-term obstacle memory: keeps static obstacles seen, forgets after its time and
// distance, never keeps an obstacle seen moving, and adds nothing that is in view.
#include <gtest/gtest.h>

#include "occnav/planning/obstacle_memory.hpp"
#include "support/scene_builder.hpp"

namespace occnav {
namespace {

// A 1.5 m block as the planner sees it (the tests' one builder).
VisibleObstacle seen(int id, Vec2 c, Vec2 v = {0.0, 0.0}) { return test::visible_block(id, c, v); }

Observation at(double t, Vec2 p, std::vector<VisibleObstacle> obstacles) {
  Observation obs;
  obs.t = t;
  obs.pose = Pose{p, 0.0};
  obs.obstacles = std::move(obstacles);
  return obs;
}

TEST(ObstacleMemory, KeepsStaticObstaclesOutOfViewAndAddsNoDuplicates) {
  ObstacleMemory m({true, 10.0, 30.0});
  Observation out;
  m.update(at(0.0, {0, 0}, {seen(3, {5, 1}), seen(4, {8, -2})}));
  // Block 3 leaves the view; block 4 is still visible, at a new box.
  const Observation now = at(1.0, {4, 0}, {seen(4, {8, -2})});
  m.update(now);
  const Observation& aug = m.augment(now, out);
  ASSERT_EQ(aug.obstacles.size(), 2u);
  EXPECT_EQ(aug.obstacles[0].id, 4);
  EXPECT_EQ(aug.obstacles[1].id, 3);
  EXPECT_EQ(aug.obstacles[1].box.c, (Vec2{5, 1}));
  EXPECT_EQ(aug.pose.p, now.pose.p);
}

TEST(ObstacleMemory, ForgetsAfterItsTimeAndDistance) {
  ObstacleMemory m({true, 10.0, 20.0});
  m.update(at(0.0, {0, 0}, {seen(1, {3, 0}), seen(2, {-3, 0})}));
  m.update(at(10.0, {0, 0}, {}));  // 10 s: not yet stale
  EXPECT_EQ(m.size(), 2u);
  m.update(at(10.5, {0, 0}, {seen(2, {-3, 0})}));  // block 1 stale, block 2 refreshed
  EXPECT_FALSE(m.remembers(1));
  EXPECT_TRUE(m.remembers(2));
  // 2 m from the robot's centre to block 2's bounding circle edge? Drive 25 m away: forgotten.
  m.update(at(11.0, {25.0, 0}, {}));
  EXPECT_EQ(m.size(), 0u);
}

TEST(ObstacleMemory, NeverRemembersAMoverAsStatic) {
  ObstacleMemory m;
  Observation out;
  m.update(at(0.0, {0, 0}, {seen(7, {6, 2})}));          // at rest before it starts
  EXPECT_TRUE(m.remembers(7));
  m.update(at(1.0, {2, 0}, {seen(7, {6, 1.5}, {0, -0.8})}));  // seen moving: dropped
  EXPECT_FALSE(m.remembers(7));
  m.update(at(2.0, {3, 0}, {seen(7, {6, -1.5})}));        // stopped again: still not remembered
  EXPECT_FALSE(m.remembers(7));
  const Observation empty = at(3.0, {4, 0}, {});
  EXPECT_TRUE(m.augment(empty, out).obstacles.empty());
}

TEST(ObstacleMemory, OffAddsNothing) {
  ObstacleMemory m({false, 10.0, 30.0});
  Observation out;
  m.update(at(0.0, {0, 0}, {seen(1, {3, 0})}));
  EXPECT_EQ(m.size(), 0u);
  EXPECT_TRUE(m.augment(at(1.0, {0, 0}, {}), out).obstacles.empty());
}

}  // namespace
}  // namespace occnav
