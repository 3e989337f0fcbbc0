// Circle covers of elongated boxes, the shadow edges of an elongated occluder and the
// time-indexed (reachable) risk circles, against hand geometry.
#include <gtest/gtest.h>

#include <cmath>

#include "occnav/planning/occlusion.hpp"
#include "occnav/planning/risk_regions.hpp"

namespace occnav {
namespace {

VisibleObstacle box_obstacle(int id, Vec2 c, Vec2 size, double yaw) {
  VisibleObstacle o;
  o.id = id;
  o.box = {c, size, yaw};
  o.bound = o.box.bounding_circle();
  return o;
}

TEST(BoxCover, SquareIsItsBoundingCircle) {
  const OrientedBox sq{{1.0, 2.0}, {1.5, 1.5}, 0.3};
  std::vector<Circle> cover;
  box_cover(sq, sq.bounding_circle().r, cover);
  ASSERT_EQ(cover.size(), 1u);
  EXPECT_EQ(cover[0].c, sq.c);
  EXPECT_EQ(cover[0].r, sq.bounding_circle().r);
}

TEST(BoxCover, WallBecomesSmallCirclesAlongItsAxis) {
  // 30 m × 0.5 m along y (yaw 90°): half extents 15 and 0.25, n = 60 pieces of 0.5 m, each in a
  // circle of radius hypot(0.25, 0.25) = 0.35355 centred at y = −15 + 0.25 + 0.5·i.
  const double yaw = 0.5 * kPi;
  const OrientedBox wall{{4.0, 0.0}, {30.0, 0.5}, yaw};
  std::vector<Circle> cover;
  box_cover(wall, wall.bounding_circle().r, cover);
  ASSERT_EQ(cover.size(), 60u);
  for (int i = 0; i < 60; ++i) {
    EXPECT_NEAR(cover[i].r, std::hypot(0.25, 0.25), 1e-12);
    EXPECT_NEAR(cover[i].c.x, 4.0, 1e-9);
    EXPECT_NEAR(cover[i].c.y, -15.0 + 0.25 + 0.5 * i, 1e-9);
  }
  // Every point of the box is in some circle: sample the box on a grid.
  for (double u = -15.0; u <= 15.0; u += 0.1)
    for (double w = -0.25; w <= 0.25; w += 0.05) {
      const Vec2 p{4.0 - w, u};  // local (u along the axis, w across) in the world
      bool in = false;
      for (const Circle& c : cover) in = in || distance(p, c.c) <= c.r + 1e-9;
      EXPECT_TRUE(in) << p.x << ", " << p.y;
    }
}

TEST(ElongatedOccluder, OnlyTheTrueShadowEdgesCarryRiskCircles) {
  // Robot at the origin heading +x; a wall 10 m × 0.5 m across the view at x = 6, y ∈ [−5, 5].
  // Its shadow is bounded by the lines through its outer end corners; the end pieces' inner
  // tangent lines run behind the wall and must carry no risk circle.
  RobotSpec robot;
  Observation obs;
  obs.robot = &robot;
  obs.v = 1.8;
  obs.sensor.fov = 2.0 * kPi;
  obs.obstacles.push_back(box_obstacle(0, {6.0, 0.0}, {0.5, 10.0}, 0.0));
  std::vector<OccludedRegion> regions;
  select_occluded_regions(obs, 2, regions);
  ASSERT_EQ(regions.size(), 2u);
  for (const OccludedRegion& r : regions) {
    // Exactly one line per end piece; it has the whole wall on its cone side.
    EXPECT_NE(r.line_used[0], r.line_used[1]);
    const int j = r.line_used[0] ? 0 : 1;
    const double a = r.world_angle(j);
    // Outer edge: steeper than the bearing of the wall's far corner at the same end (|y| = 5).
    EXPECT_GT(std::abs(std::sin(a)) / std::abs(std::cos(a)), 5.0 / 6.25 - 1e-6);
  }
  RiskRegionParams p;
  std::vector<RiskCircle> circles;
  compute_risk_regions(obs, regions, 1.0, p, circles);
  ASSERT_EQ(circles.size(), 4u);  // 2 regions × 1 line × 2 circles
  for (const RiskCircle& rc : circles) EXPECT_GT(std::abs(rc.circle.c.y), 5.0 - 1e-6);  // beyond the ends
}

TEST(ReachableRisk, CirclesGrowFromTheOccluderRadiusAtVObs) {
  // Robot at rest at the origin, occluder circle (5, 0), r = 1 (a square of half diagonal 1).
  RobotSpec robot;
  Observation obs;
  obs.robot = &robot;
  obs.v = 0.0;
  const double side = std::sqrt(2.0);
  obs.obstacles.push_back(box_obstacle(0, {5.0, 0.0}, {side, side}, 0.0));
  RiskRegionParams p;  // reachable by default
  p.v_floor = 1.0;
  p.r_max = 3.0;
  const auto circles = compute_risk_regions(obs, 0.5, p);
  ASSERT_EQ(circles.size(), 4u);
  for (const RiskCircle& rc : circles) {
    EXPECT_NEAR(rc.r_start, std::min(1.0, rc.circle.r), 1e-9);
    EXPECT_EQ(rc.growth, 0.5);
  }
  p.reachable = false;  // the paper's fixed circle
  for (const RiskCircle& rc : compute_risk_regions(obs, 0.5, p)) {
    EXPECT_EQ(rc.growth, 0.0);
    EXPECT_EQ(rc.r_start, rc.circle.r);
  }
}

TEST(ReachableRisk, ReactionBoundStopsTheGrowthAtROccPlusVObsTimesTr) {
  // As above: robot at rest at the origin, occluder circle (5, 0), r = 1. Tangent length
  // √(25 − 1) = 4.899; eq. (risk_radius) with the 1 m/s floor at v_obs 1 m/s: 4.899 + 1 = 5.9 for
  // i = 0, capped at 3. With T_r = 0.55 s the radius stops at 1 + 1·0.55 = 1.55 m.
  RobotSpec robot;
  Observation obs;
  obs.robot = &robot;
  obs.v = 0.0;
  const double side = std::sqrt(2.0);
  obs.obstacles.push_back(box_obstacle(0, {5.0, 0.0}, {side, side}, 0.0));
  RiskRegionParams p;
  p.v_floor = 1.0;
  p.r_max = 3.0;
  p.reaction_time = 0.55;
  const auto circles = compute_risk_regions(obs, 1.0, p);
  ASSERT_EQ(circles.size(), 4u);
  for (const RiskCircle& rc : circles) {
    EXPECT_NEAR(rc.circle.r, 1.55, 1e-12);
    EXPECT_TRUE(rc.reaction_bounded);
    EXPECT_NEAR(rc.r_start, 1.0, 1e-12);  // still grows from r_obs at v_obs,max
    EXPECT_EQ(rc.growth, 1.0);
  }
  // A bound above the capped radius changes nothing; without reachable sets it is not applied.
  p.reaction_time = 10.0;
  for (const RiskCircle& rc : compute_risk_regions(obs, 1.0, p)) {
    EXPECT_NEAR(rc.circle.r, 3.0, 1e-12);
    EXPECT_FALSE(rc.reaction_bounded);
  }
  p.reaction_time = 0.55;
  p.reachable = false;
  for (const RiskCircle& rc : compute_risk_regions(obs, 1.0, p)) EXPECT_NEAR(rc.circle.r, 3.0, 1e-12);
}

}  // namespace
}  // namespace occnav
