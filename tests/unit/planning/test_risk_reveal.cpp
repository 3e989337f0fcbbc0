// Risk circles cut where the plan sees them (risk_reveal.hpp) and movers stopped at the obstacle
// in their way (prediction.hpp's stop_time): hand geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "occnav/planning/prediction.hpp"
#include "occnav/planning/risk_reveal.hpp"

namespace occnav {
namespace {

VisibleObstacle box(int id, Vec2 c, Vec2 size) {
  VisibleObstacle o;
  o.id = id;
  o.box = {c, size, 0.0};
  o.bound = o.box.bounding_circle();
  return o;
}

// A 2 m square occluder on [4, 6] × [1, 3] and a hidden point c = (7, 2.5) behind it. From
// (x, 0) the sight line to c is y(ξ) = 2.5·(ξ − x)/(7 − x): it clears the box's lower right
// corner (6, 1) when 2.5·(6 − x)/(7 − x) < 1, i.e. x > 16/3; for x ≤ 16/3 it enters the box.
// With heading 0 and a 120° view, c is within ±60° when 2.5/(7 − x) ≤ tan 60°, i.e.
// x ≤ 7 − 2.5/√3 ≈ 5.557. So along the path x = 0.5·k the first pose seeing c is x = 5.5, k = 11.
Observation occluded_scene(double fov) {
  Observation o;
  o.sensor.range = 12.0;
  o.sensor.fov = fov;
  o.obstacles = {box(0, {5.0, 2.0}, {2.0, 2.0})};
  return o;
}

TEST(RiskReveal, FirstStateSeeingABoxedPointMatchesTheHandBounds) {
  const Observation obs = occluded_scene(2.0 * kPi / 3.0);
  const Vec2 c{7.0, 2.5};
  std::vector<SightPose> path;
  for (int k = 1; k <= 20; ++k) path.push_back({{0.5 * k, 0.0}, 0.0});
  EXPECT_EQ(first_state_seeing(obs, c, 0, path.data(), 20), 11);
  // Either side of the two bounds.
  EXPECT_FALSE(point_in_view(obs, {{16.0 / 3.0 - 1e-3, 0.0}, 0.0}, c, 0));
  EXPECT_TRUE(point_in_view(obs, {{16.0 / 3.0 + 1e-3, 0.0}, 0.0}, c, 0));
  EXPECT_TRUE(point_in_view(obs, {{7.0 - 2.5 / std::sqrt(3.0) - 1e-3, 0.0}, 0.0}, c));
  EXPECT_FALSE(point_in_view(obs, {{7.0 - 2.5 / std::sqrt(3.0) + 1e-3, 0.0}, 0.0}, c));
  // Past the view cone from x = 5.6 on: none of those poses sees it (n + 1) ...
  std::vector<SightPose> late;
  for (int k = 0; k < 5; ++k) late.push_back({{5.6 + 0.5 * k, 0.0}, 0.0});
  EXPECT_EQ(first_state_seeing(obs, c, 0, late.data(), 5), 6);
  // ... unless the sensor sees all around.
  EXPECT_EQ(first_state_seeing(occluded_scene(2.0 * kPi), c, 0, late.data(), 5), 1);
  // Out of range.
  Observation short_range = obs;
  short_range.sensor.range = 1.0;
  EXPECT_FALSE(point_in_view(short_range, {{5.5, 0.0}, 0.0}, c, 0));
}

TEST(RiskReveal, AnyVisibleObstacleBlocksTheSightLine) {
  // From (5.5, 0) the occluder no longer hides c (above), but a second box across the line does;
  // `first` only orders the tests.
  Observation obs = occluded_scene(2.0 * kPi / 3.0);
  obs.obstacles.push_back(box(1, {6.25, 1.25}, {0.3, 0.3}));  // on the segment (5.5, 0) → (7, 2.5)
  EXPECT_FALSE(point_in_view(obs, {{5.5, 0.0}, 0.0}, {7.0, 2.5}, 0));
  EXPECT_FALSE(point_in_view(obs, {{5.5, 0.0}, 0.0}, {7.0, 2.5}, 1));
  EXPECT_FALSE(point_in_view(obs, {{5.5, 0.0}, 0.0}, {7.0, 2.5}));
}

TEST(MoverStop, StopsWhereItsBoxWouldTouchTheStandingBoxInItsWay) {
  // A 1.5 m mover at (0, 2) moving at −1 m/s in y towards a 1.5 m block at (0, −2): the facing
  // edges are 4 − 1.5 = 2.5 m apart, so contact after 2.5 s; the step search returns the last
  // clear step, within one step (0.05 m at 1 m/s) before it.
  std::vector<VisibleObstacle> obs = {box(0, {0.0, 2.0}, {1.5, 1.5}), box(1, {0.0, -2.0}, {1.5, 1.5})};
  obs[0].velocity = {0.0, -1.0};
  const double t = stop_time(obs, 0, 6.0);
  EXPECT_GE(t, 2.5 - kStopStep - 1e-9);
  EXPECT_LE(t, 2.5 + 1e-9);
  // At 0.5 m/s the same gap takes twice as long.
  obs[0].velocity = {0.0, -0.5};
  EXPECT_NEAR(stop_time(obs, 0, 6.0), 5.0, 2.0 * kStopStep + 1e-9);
  // Not within the horizon: never stops.
  EXPECT_EQ(stop_time(obs, 0, 4.0), std::numeric_limits<double>::infinity());
  // A block beside its path, or one it already touches, is not in its way.
  obs[1].box.c = {2.0, -2.0};
  obs[1].bound = obs[1].box.bounding_circle();
  EXPECT_EQ(stop_time(obs, 0, 6.0), std::numeric_limits<double>::infinity());
  obs[1].box.c = {1.5, 2.0};  // edge to edge with the mover at the start
  obs[1].bound = obs[1].box.bounding_circle();
  EXPECT_EQ(stop_time(obs, 0, 6.0), std::numeric_limits<double>::infinity());
  // Another mover is not a wall, and a standing obstacle never stops.
  obs[1].box.c = {0.0, -2.0};
  obs[1].bound = obs[1].box.bounding_circle();
  obs[1].velocity = {0.0, 0.3};
  EXPECT_EQ(stop_time(obs, 0, 6.0), std::numeric_limits<double>::infinity());
  obs[0].velocity = {0.0, 0.0};
  EXPECT_EQ(stop_time(obs, 0, 6.0), std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace occnav
