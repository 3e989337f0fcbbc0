// Perception (Assumption 1) against hand geometry: occlusion by a nearer block, a hidden mover
// that becomes visible when it moves out, a centre hidden with an edge in view, range, field of view.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "occnav/sim/perception.hpp"

namespace occnav {
namespace {

constexpr double kDt = 0.01;  // physics step, s

Scenario scene(std::vector<ObstacleSpec> obstacles) {
  Scenario s;
  s.robot.start = {{0.0, 0.0}, 0.0};
  s.robot.goal = {30.0, 0.0};
  s.reference_path = {{0.0, 0.0}, {30.0, 0.0}};
  s.sensor.range = 12.0;
  s.sensor.fov = 2.0 * kPi / 3.0;  // ±60°
  s.obstacles = std::move(obstacles);
  return s;
}

ObstacleSpec block(Vec2 c, std::optional<LateralMotion> motion = std::nullopt) {
  ObstacleSpec o;
  o.box = {c, {1.5, 1.5}, 0.0};
  o.motion = motion;
  return o;
}

const Pose kOrigin{{0.0, 0.0}, 0.0};

TEST(Perception, BlockBehindAnotherIsHidden) {
  const Scenario s = scene({block({4.0, 0.0}), block({8.0, 0.0})});
  World world(s);
  Perception perception(s.sensor, world);
  std::vector<VisibleObstacle> seen;
  std::vector<char> visible;
  perception.observe(kOrigin, seen, visible);
  EXPECT_EQ(visible, (std::vector<char>{1, 0}));
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].id, 0);
  EXPECT_EQ(seen[0].box.c, (Vec2{4.0, 0.0}));
  EXPECT_EQ(seen[0].bound.c, (Vec2{4.0, 0.0}));
  EXPECT_DOUBLE_EQ(seen[0].bound.r, 0.75 * std::sqrt(2.0));
  EXPECT_EQ(seen[0].velocity, (Vec2{0.0, 0.0}));
}

TEST(Perception, CentreHiddenWhileAnEdgeShowsIsStillOccluded) {
  // The ray to (8, 1) is at y = 3.25/8 ≈ 0.41 < 0.75 where it reaches the near block: hidden,
  // though the far block's upper part (up to y = 1.75) sticks out above the occluder's shadow.
  const Scenario s = scene({block({4.0, 0.0}), block({8.0, 1.0})});
  World world(s);
  Perception perception(s.sensor, world);
  EXPECT_FALSE(perception.is_visible(kOrigin, 1));
}

TEST(Perception, HiddenMoverBecomesVisibleOnceItMovesOut) {
  // The far block moves +y at 1 m/s from the first step (t = 0.01). The ray to its centre (8, y)
  // clears the near block's corner (3.25, 0.75) once 3.25·y/8 > 0.75, i.e. y > 24/13.
  const Scenario s = scene({block({4.0, 0.0}), block({8.0, 0.0}, LateralMotion{100.0, 1.0, 3.0})});
  World world(s);
  Perception perception(s.sensor, world);
  const double t_visible_pred = 0.01 + 24.0 / 13.0;
  double t_visible = std::nan("");
  std::vector<VisibleObstacle> seen;
  std::vector<char> visible;
  for (int k = 0; k < 300 && std::isnan(t_visible); ++k) {
    world.step(kDt, kOrigin, {});
    perception.observe(kOrigin, seen, visible);
    if (visible[1]) t_visible = world.time();
  }
  EXPECT_GE(t_visible, t_visible_pred - 1e-6);
  EXPECT_LE(t_visible, t_visible_pred + kDt + 1e-6);
  // Reported with its current box and velocity.
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[1].id, 1);
  EXPECT_NEAR(seen[1].box.c.y, t_visible - 0.01, 1e-12);
  EXPECT_EQ(seen[1].velocity, (Vec2{0.0, 1.0}));
}

TEST(Perception, FieldOfViewIsHalfTheAngleEachSideOfTheHeading) {
  auto at = [](double bearing_deg) {
    const double a = bearing_deg * kPi / 180.0;
    return block(unit(a) * 5.0);
  };
  const Scenario s = scene({at(59.0), at(-59.0), at(61.0), at(-61.0), at(180.0)});
  World world(s);
  Perception perception(s.sensor, world);
  std::vector<VisibleObstacle> seen;
  std::vector<char> visible;
  perception.observe(kOrigin, seen, visible);
  EXPECT_EQ(visible, (std::vector<char>{1, 1, 0, 0, 0}));
  // Turned to face −x, only the block behind is in view.
  perception.observe({{0.0, 0.0}, kPi}, seen, visible);
  EXPECT_EQ(visible, (std::vector<char>{0, 0, 0, 0, 1}));
}

TEST(Perception, RangeIsMeasuredToTheCentre) {
  // The far block's near face is at 11.35 m, inside the range, but its centre is at 12.1 m.
  const Scenario s = scene({block({11.9, 3.0}), block({12.1, -3.0})});
  const Pose pose{{0.0, 3.0}, 0.0};
  World world(s);
  Perception perception(s.sensor, world);
  EXPECT_TRUE(perception.is_visible(pose, 0));
  EXPECT_FALSE(perception.is_visible({{0.0, -3.0}, 0.0}, 1));
}

}  // namespace
}  // namespace occnav
