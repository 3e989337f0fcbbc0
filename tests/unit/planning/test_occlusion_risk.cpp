// Occluded regions (eqs. m1/m2, occluded region) and risk regions (eqs. centers, risk_radius)
// against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>

#include "occnav/core/rng.hpp"
#include "occnav/planning/occlusion.hpp"
#include "occnav/planning/prediction.hpp"
#include "occnav/planning/risk_regions.hpp"

namespace occnav {
namespace {

constexpr double kTol = 1e-9;

// An obstacle whose bounding circle is exactly (c, r): a square box of half diagonal r.
VisibleObstacle circle_obstacle(int id, Vec2 c, double r) {
  VisibleObstacle o;
  o.id = id;
  const double side = r * std::sqrt(2.0);
  o.box = {c, {side, side}, 0.0};
  o.bound = o.box.bounding_circle();
  return o;
}

Observation make_obs(Pose pose, double v, const RobotSpec* robot) {
  Observation obs;
  obs.pose = pose;
  obs.v = v;
  obs.robot = robot;
  return obs;
}

// Hand values for the robot at the origin, obstacle circle (5, 0), r = 1:
// α = asin(0.2) = 0.2013579207903308, tangent length √24 = 4.898979485566356,
// unit tangent 1 = (√24/5, 1/5), centre 0 = (4.8, √24/5), centre 1 (d_risk = 1) = ((24+√24)/5, (√24+1)/5).
constexpr double kAlpha = 0.2013579207903308;
constexpr double kLen = 4.898979485566356;

TEST(Tangents, HandComputedAtOrigin) {
  const TangentLines t = tangent_lines({5.0, 0.0}, 1.0);
  EXPECT_FALSE(t.robot_inside);
  EXPECT_NEAR(t.bearing, 0.0, kTol);
  EXPECT_NEAR(t.half_angle, kAlpha, kTol);
  EXPECT_NEAR(t.angle[0], kAlpha, kTol);
  EXPECT_NEAR(t.angle[1], -kAlpha, kTol);
  EXPECT_NEAR(t.length, kLen, kTol);
  EXPECT_NEAR(t.distance, 5.0, kTol);
}

TEST(Tangents, SlopesMatchPaperEquation) {
  // eq. (m1/m2) at (x, y) = (5, 2), r = 1: m = (10 ± √28) / 24.
  const Vec2 rel{5.0, 2.0};
  const auto m = paper_slopes(rel, 1.0);
  ASSERT_TRUE(m.has_value());
  EXPECT_NEAR(m->m1, (10.0 + std::sqrt(28.0)) / 24.0, kTol);
  EXPECT_NEAR(m->m2, (10.0 - std::sqrt(28.0)) / 24.0, kTol);
  // The angles describe the same lines: m1 = tan(β + α), m2 = tan(β − α).
  const TangentLines t = tangent_lines(rel, 1.0);
  EXPECT_NEAR(std::tan(t.angle[0]), m->m1, 1e-9);
  EXPECT_NEAR(std::tan(t.angle[1]), m->m2, 1e-9);
  // Both lines are tangent: distance from the centre to the line y = m·x is r.
  for (const double s : {m->m1, m->m2}) EXPECT_NEAR(std::abs(s * rel.x - rel.y) / std::hypot(s, 1.0), 1.0, 1e-9);
}

TEST(Tangents, VerticalTangentIsRegular) {
  // x_rel = r: x² − r² = 0, eq. (m1/m2) divides by zero; the angles do not.
  const Vec2 rel{1.0, 3.0};
  EXPECT_FALSE(paper_slopes(rel, 1.0).has_value());
  const TangentLines t = tangent_lines(rel, 1.0);
  EXPECT_NEAR(t.angle[0], kPi / 2.0, 1e-12);        // tan(β+α) = (3 + 1/3)/(1 − 1): vertical
  EXPECT_NEAR(std::tan(t.angle[1]), 4.0 / 3.0, 1e-12);
  EXPECT_NEAR(t.length, 3.0, 1e-12);
  const OccludedRegion reg = make_occluded_region(Pose{}, Circle{rel, 1.0});
  EXPECT_NEAR(reg.tangent_point[0].x, 0.0, 1e-12);
  EXPECT_NEAR(reg.tangent_point[0].y, 3.0, 1e-12);

  // Risk centres on the vertical line stay finite: (0, 3) and (0, 4) with d_risk = r = 1.
  RobotSpec robot;
  Observation obs = make_obs(Pose{}, 1.8, &robot);
  RiskRegionParams p;
  p.r_max = 100.0;
  std::vector<RiskCircle> out;
  compute_risk_regions(obs, {reg}, 1.0, p, out);
  ASSERT_EQ(out.size(), 4u);
  EXPECT_NEAR(out[0].circle.c.x, 0.0, 1e-12);
  EXPECT_NEAR(out[0].circle.c.y, 3.0, 1e-12);
  EXPECT_NEAR(out[1].circle.c.y, 4.0, 1e-12);
  for (const auto& rc : out) EXPECT_TRUE(is_finite(rc.circle.c) && std::isfinite(rc.circle.r));
}

TEST(Tangents, BackwardTangentPointsAreTangent) {
  // A tangent with negative body-frame x, where (1, m)/√(1+m²) would point the wrong way.
  const Circle c{{0.5, 3.0}, 1.0};
  const OccludedRegion reg = make_occluded_region(Pose{}, c);
  EXPECT_LT(reg.tangent_point[0].x, 0.0);
  for (int j = 0; j < 2; ++j) {
    const Vec2 tp = reg.tangent_point[j];
    EXPECT_NEAR(distance(tp, c.c), c.r, 1e-12);  // on the circle
    EXPECT_NEAR(dot(tp - c.c, tp), 0.0, 1e-12);  // radius ⟂ sight line
  }
}

TEST(Tangents, RobotInsideCircleIsHandled) {
  const TangentLines t = tangent_lines({0.3, 0.0}, 1.0);
  EXPECT_TRUE(t.robot_inside);
  EXPECT_EQ(t.length, 0.0);
  EXPECT_TRUE(std::isfinite(t.angle[0]) && std::isfinite(t.angle[1]));
  const OccludedRegion reg = make_occluded_region(Pose{}, Circle{{0.3, 0.0}, 1.0});
  EXPECT_FALSE(point_in_occluded_region(reg, {5.0, 0.0}));
  // Exactly on the circle counts as inside.
  EXPECT_TRUE(tangent_lines({1.0, 0.0}, 1.0).robot_inside);

  RobotSpec robot;
  Observation obs = make_obs(Pose{}, 1.0, &robot);
  obs.obstacles.push_back(circle_obstacle(0, {0.3, 0.0}, 1.0));
  EXPECT_TRUE(select_occluded_regions(obs, 2).empty());
  EXPECT_TRUE(compute_risk_regions(obs, 1.0).empty());
}

TEST(OccludedRegion, MembershipBehindTheObstacle) {
  const OccludedRegion reg = make_occluded_region(Pose{}, Circle{{5.0, 0.0}, 1.0});
  EXPECT_TRUE(point_in_occluded_region(reg, {8.0, 0.0}));
  EXPECT_TRUE(point_in_occluded_region(reg, {5.0, 0.5}));    // inside the occluder, behind its near arc
  EXPECT_FALSE(point_in_occluded_region(reg, {3.0, 0.0}));   // in the cone but in front
  EXPECT_FALSE(point_in_occluded_region(reg, {8.0, 3.0}));   // outside the cone
  EXPECT_TRUE(point_in_occluded_region(reg, {10.0, 10.0 * std::tan(kAlpha) - 1e-6}));
  EXPECT_FALSE(point_in_occluded_region(reg, {10.0, 10.0 * std::tan(kAlpha) + 1e-6}));
}

TEST(OccludedRegion, AgreesWithPaperSetBeyondTheObstacle) {
  // Far beyond the obstacle (‖p‖ > d + r), eq. (occluded region) and the exact test agree.
  const Vec2 rel{6.0, 1.5};
  const double r = 1.2;
  const auto m = paper_slopes(rel, r);
  ASSERT_TRUE(m.has_value());
  const OccludedRegion reg = make_occluded_region(Pose{}, Circle{rel, r});
  Rng rng(7);
  int inside = 0;
  for (int k = 0; k < 2000; ++k) {
    const Vec2 p{rng.uniform(-20.0, 20.0), rng.uniform(-20.0, 20.0)};
    if (norm(p) <= norm(rel) + r) continue;
    const bool ours = point_in_occluded_region(reg, p);
    EXPECT_EQ(ours, paper_region_contains(*m, p)) << p.x << ", " << p.y;
    inside += ours ? 1 : 0;
  }
  EXPECT_GT(inside, 10);
}

TEST(OccludedRegion, WorldFrameRotation) {
  // Robot at (1, 2) heading +y; obstacle 5 m ahead, i.e. at (1, 7).
  const Pose robot{{1.0, 2.0}, kPi / 2.0};
  const OccludedRegion reg = make_occluded_region(robot, Circle{{1.0, 7.0}, 1.0});
  EXPECT_NEAR(reg.lines.bearing, 0.0, kTol);
  EXPECT_NEAR(reg.world_angle(0), kPi / 2.0 + kAlpha, kTol);
  // Tangent point 1 (left of the heading, so −x): (1 − √24/5, 2 + 4.8).
  EXPECT_NEAR(reg.tangent_point[0].x, 1.0 - kLen / 5.0, kTol);
  EXPECT_NEAR(reg.tangent_point[0].y, 6.8, kTol);
  EXPECT_NEAR(reg.tangent_point[1].x, 1.0 + kLen / 5.0, kTol);
}

TEST(OccludedRegion, SelectionRule) {
  RobotSpec robot;
  Observation obs = make_obs(Pose{}, 1.0, &robot);
  obs.sensor.range = 12.0;
  obs.obstacles.push_back(circle_obstacle(10, {9.0, 1.0}, 1.0));   // third nearest
  obs.obstacles.push_back(circle_obstacle(11, {4.0, -1.0}, 1.0));  // nearest
  obs.obstacles.push_back(circle_obstacle(12, {0.5, 0.0}, 1.0));   // robot inside: no cone
  obs.obstacles.push_back(circle_obstacle(13, {-5.0, 0.0}, 1.0));  // behind: outside the FoV
  obs.obstacles.push_back(circle_obstacle(14, {12.5, 0.0}, 1.0));  // shadow starts beyond range
  obs.obstacles.push_back(circle_obstacle(15, {6.0, 2.0}, 1.0));   // second nearest
  const auto regions = select_occluded_regions(obs, 2);
  ASSERT_EQ(regions.size(), 2u);
  EXPECT_EQ(regions[0].obstacle_id, 11);
  EXPECT_EQ(regions[0].obstacle_index, 1);
  EXPECT_EQ(regions[1].obstacle_id, 15);
  EXPECT_EQ(select_occluded_regions(obs, 10).size(), 3u);
  EXPECT_TRUE(select_occluded_regions(obs, 0).empty());
}

TEST(Visibility, PointVisibleGivenObstacles) {
  Observation obs;
  obs.sensor.range = 12.0;
  obs.sensor.fov = 2.0 * kPi / 3.0;
  obs.obstacles.push_back(circle_obstacle(3, {5.0, 0.0}, 1.0));
  const Pose robot{};
  EXPECT_FALSE(is_point_visible(robot, obs.sensor, obs.obstacles, {8.0, 0.0}));   // behind the obstacle
  EXPECT_TRUE(is_point_visible(robot, obs.sensor, obs.obstacles, {8.0, 3.0}));    // beside its shadow
  EXPECT_TRUE(is_point_visible(robot, obs.sensor, obs.obstacles, {3.0, 0.0}));    // in front of it
  EXPECT_FALSE(is_point_visible(robot, obs.sensor, obs.obstacles, {5.0, 0.5}));   // inside it
  EXPECT_TRUE(is_point_visible(robot, obs.sensor, obs.obstacles, {5.0, 0.0}, 3)); // its own centre
  EXPECT_FALSE(is_point_visible(robot, obs.sensor, obs.obstacles, {12.5, 3.0}));  // beyond range
  EXPECT_FALSE(is_point_visible(robot, obs.sensor, obs.obstacles, {-3.0, 0.0}));  // outside the FoV
  EXPECT_FALSE(is_point_visible(robot, obs.sensor, obs.obstacles, {1.0, 2.0}));   // 63° > 60°
  EXPECT_TRUE(is_point_visible(robot, obs.sensor, obs.obstacles, {2.0, 1.0}));
  // Heading +y: the point ahead is (0, 3).
  EXPECT_TRUE(is_point_visible(Pose{{0, 0}, kPi / 2}, obs.sensor, obs.obstacles, {0.0, 3.0}));
  EXPECT_FALSE(is_point_visible(Pose{{0, 0}, kPi / 2}, obs.sensor, obs.obstacles, {3.0, 0.0}));
}

TEST(RiskRegions, HandComputedCentresAndRadii) {
  RobotSpec robot;
  Observation obs = make_obs(Pose{}, 1.8, &robot);
  obs.obstacles.push_back(circle_obstacle(4, {5.0, 0.0}, 1.0));
  RiskRegionParams p;
  p.r_max = 100.0;  // no cap here
  const auto circles = compute_risk_regions(obs, 1.0, p);
  ASSERT_EQ(circles.size(), 4u);  // 1 region × 2 lines × 2 circles
  // Line 1 (+α), i = 0: (4.8, √24/5); i = 1 (d_risk = r_obs = 1): ((24+√24)/5, (√24+1)/5).
  EXPECT_EQ(circles[0].line, 0);
  EXPECT_EQ(circles[0].index, 0);
  EXPECT_EQ(circles[0].obstacle_id, 4);
  EXPECT_NEAR(circles[0].circle.c.x, 4.8, kTol);
  EXPECT_NEAR(circles[0].circle.c.y, 0.9797958971132712, kTol);
  EXPECT_NEAR(circles[1].circle.c.x, 5.77979589711327, kTol);
  EXPECT_NEAR(circles[1].circle.c.y, 1.1797958971132712, kTol);
  // Line 2 (−α) mirrors line 1.
  EXPECT_EQ(circles[2].line, 1);
  EXPECT_NEAR(circles[2].circle.c.x, 4.8, kTol);
  EXPECT_NEAR(circles[2].circle.c.y, -0.9797958971132712, kTol);
  EXPECT_NEAR(circles[3].circle.c.y, -1.1797958971132712, kTol);
  // eq. (risk_radius): √24/(1.8 + 1e-4)·1 + 1 and (√24 + 1)/(1.8001) + 1.
  EXPECT_NEAR(circles[0].circle.r, 3.7215040750882484, 1e-9);
  EXPECT_NEAR(circles[1].circle.r, 4.277028768160855, 1e-9);
  EXPECT_NEAR(circles[2].circle.r, circles[0].circle.r, kTol);
  for (const auto& rc : circles) EXPECT_FALSE(rc.capped || rc.shrunk);

  // A given d_risk spaces the centres by it.
  p.d_risk = 2.5;
  const auto spaced = compute_risk_regions(obs, 1.0, p);
  EXPECT_NEAR(distance(spaced[0].circle.c, spaced[1].circle.c), 2.5, kTol);
  // v_obs,max = 0.5 halves the reachability term.
  p.d_risk = 0.0;
  const auto half = compute_risk_regions(obs, 0.5, p);
  EXPECT_NEAR(half[0].circle.r, kLen / 1.8001 * 0.5 + 1.0, 1e-9);
  // Circles_per_line = 3 gives 6 circles.
  p.circles_per_line = 3;
  EXPECT_EQ(compute_risk_regions(obs, 1.0, p).size(), 6u);
}

TEST(RiskRegions, RotatedByRobotHeading) {
  RobotSpec robot;
  Observation obs = make_obs(Pose{{1.0, 2.0}, kPi / 2.0}, 1.8, &robot);
  obs.obstacles.push_back(circle_obstacle(0, {1.0, 7.0}, 1.0));
  RiskRegionParams p;
  p.r_max = 100.0;
  const auto circles = compute_risk_regions(obs, 1.0, p);
  ASSERT_EQ(circles.size(), 4u);
  // Body (4.8, √24/5) rotated by +90° and shifted by (1, 2): (1 − √24/5, 6.8).
  EXPECT_NEAR(circles[0].circle.c.x, 1.0 - 0.9797958971132712, kTol);
  EXPECT_NEAR(circles[0].circle.c.y, 6.8, kTol);
  EXPECT_NEAR(circles[2].circle.c.x, 1.0 + 0.9797958971132712, kTol);
  EXPECT_NEAR(circles[0].circle.r, 3.7215040750882484, 1e-9);
}

TEST(RiskRegions, StandingStartUsesSpeedFloor) {
  RobotSpec robot;
  Observation obs = make_obs(Pose{}, 0.0, &robot);
  obs.obstacles.push_back(circle_obstacle(0, {5.0, 0.0}, 1.0));
  RiskRegionParams p;  // v_floor = 0.5, r_max = 4
  const auto circles = compute_risk_regions(obs, 1.0, p);
  ASSERT_EQ(circles.size(), 4u);
  // Floor: √24/(0.5 + 1e-4) + 1 = 10.796 (the printed formula would give ≈ 4.9e4); capped at 4.
  EXPECT_NEAR(circles[0].paper_radius, 10.795999771178476, 1e-9);
  for (const auto& rc : circles) {
    EXPECT_TRUE(std::isfinite(rc.circle.r));
    EXPECT_TRUE(rc.capped);
    EXPECT_NEAR(rc.circle.r, 4.0, kTol);
  }
  // Below the floor the speed does not matter; above it, it does.
  EXPECT_DOUBLE_EQ(risk_radius(3.0, 0.0, 1.0, 1.0, p), risk_radius(3.0, 0.3, 1.0, 1.0, p));
  EXPECT_DOUBLE_EQ(risk_radius(3.0, -1.0, 1.0, 1.0, p), risk_radius(3.0, 0.5, 1.0, 1.0, p));
  EXPECT_LT(risk_radius(3.0, 1.0, 1.0, 1.0, p), risk_radius(3.0, 0.5, 1.0, 1.0, p));
}

TEST(RiskRegions, CirclesNeverContainTheRobot) {
  // Near an occluder's edge the printed radius would swallow the robot: (2, 0), r = 1.06.
  RobotSpec robot;
  const double keep = robot.bounding_radius() + RiskRegionParams{}.containment_clearance;
  Observation obs = make_obs(Pose{}, 1.8, &robot);
  obs.obstacles.push_back(circle_obstacle(0, {2.0, 0.0}, 1.06));
  const auto circles = compute_risk_regions(obs, 1.0);
  ASSERT_EQ(circles.size(), 4u);
  const double len = std::sqrt(4.0 - 1.06 * 1.06);
  EXPECT_GT(circles[0].paper_radius, len);  // would contain the robot
  EXPECT_TRUE(circles[0].shrunk);
  EXPECT_NEAR(circles[0].circle.r, len - keep, 1e-12);
  for (const auto& rc : circles) EXPECT_GE(distance(rc.circle.c, obs.pose.p) - rc.circle.r, keep - 1e-12);

  // Closer still: the i = 0 circles would shrink below min_radius and are dropped, i = 1 kept.
  obs.obstacles[0] = circle_obstacle(0, {1.2, 0.0}, 1.06);
  const auto near = compute_risk_regions(obs, 1.0);
  ASSERT_EQ(near.size(), 2u);
  for (const auto& rc : near) {
    EXPECT_EQ(rc.index, 1);
    EXPECT_TRUE(rc.shrunk);
    EXPECT_GE(distance(rc.circle.c, obs.pose.p) - rc.circle.r, keep - 1e-12);
  }
}

TEST(RiskRegions, UsesNearestRegionsOnly) {
  RobotSpec robot;
  Observation obs = make_obs(Pose{}, 1.8, &robot);
  obs.obstacles.push_back(circle_obstacle(0, {9.0, 2.0}, 1.0));
  obs.obstacles.push_back(circle_obstacle(1, {5.0, -2.0}, 1.0));
  obs.obstacles.push_back(circle_obstacle(2, {7.0, 3.0}, 1.0));
  const auto circles = compute_risk_regions(obs, 1.0);  // paper: 2 regions × 4 circles
  ASSERT_EQ(circles.size(), 8u);
  EXPECT_EQ(circles[0].obstacle_id, 1);
  EXPECT_EQ(circles[4].obstacle_id, 2);
  EXPECT_EQ(circles[4].region, 1);
}

TEST(Prediction, ConstantVelocity) {
  VisibleObstacle o = circle_obstacle(0, {3.0, 1.0}, 1.0);
  o.velocity = {0.0, -0.8};
  EXPECT_NEAR(predict_position(o, 2.5).y, -1.0, kTol);
  EXPECT_NEAR(predict_bound(o, 2.5).r, 1.0, kTol);
  EXPECT_NEAR(predict_box(o, 1.0).c.x, 3.0, kTol);
  EXPECT_NEAR(predict_box(o, 1.0).c.y, 0.2, kTol);
}

}  // namespace
}  // namespace occnav
