// The short-term obstacle memory: keeps static obstacles seen, forgets after its time and
// distance, never keeps an obstacle seen moving as static (it tracks it for a while at its last
// velocity instead), and adds nothing that is in view.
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
  // Only its track: standing where last seen, for track_time (2 s), then gone.
  const Observation soon = at(3.0, {4, 0}, {});
  m.update(soon);
  ASSERT_EQ(m.augment(soon, out).obstacles.size(), 1u);
  EXPECT_EQ(out.obstacles[0].box.c, (Vec2{6, -1.5}));
  const Observation later = at(4.5, {4, 0}, {});
  m.update(later);
  EXPECT_TRUE(m.augment(later, out).obstacles.empty());
}

TEST(ObstacleMemory, TracksAMoverThatLeavesTheViewAtItsLastVelocity) {
  ObstacleMemory m;  // track_time 2 s
  Observation out;
  m.update(at(1.0, {2, 0}, {seen(7, {6, 1.5}, {0, -0.8})}));  // seen moving
  const Observation gone = at(2.5, {3, 0}, {});              // out of view 1.5 s later
  m.update(gone);
  const Observation& aug = m.augment(gone, out);
  ASSERT_EQ(aug.obstacles.size(), 1u);
  // 1.5 s at (0, −0.8) m/s from (6, 1.5): (6, 0.3), velocity kept for the planners' prediction.
  EXPECT_NEAR(aug.obstacles[0].box.c.x, 6.0, 1e-12);
  EXPECT_NEAR(aug.obstacles[0].box.c.y, 0.3, 1e-12);
  EXPECT_NEAR(aug.obstacles[0].bound.c.y, 0.3, 1e-12);
  EXPECT_EQ(aug.obstacles[0].velocity, (Vec2{0, -0.8}));
  // Back in view: the observation wins, no duplicate.
  const Observation back = at(2.6, {3, 0}, {seen(7, {6, 0.2}, {0, -0.8})});
  m.update(back);
  EXPECT_EQ(m.augment(back, out).obstacles.size(), 1u);
  // 2 s after it was last seen: dropped.
  const Observation late = at(4.7, {3, 0}, {});
  m.update(late);
  EXPECT_TRUE(m.augment(late, out).obstacles.empty());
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
