// Braking risk regions (RiskRegionParams::braking, risk_regions.hpp) against hand values.
#include <gtest/gtest.h>

#include <cmath>

#include "occnav/planning/risk_regions.hpp"
#include "occnav/solver/problem.hpp"

namespace occnav {
namespace {

Observation one_occluder(Vec2 robot, double v, const RobotSpec* spec) {
  Observation o;
  o.pose = {robot, 0.0};
  o.v = v;
  o.sensor.range = 12.0;
  o.sensor.fov = 2.0 * kPi;
  o.robot = spec;
  VisibleObstacle b;
  b.id = 0;
  b.box = {{5.0, 1.5}, {1.5, 1.5}, 0.0};
  b.bound = b.box.bounding_circle();
  o.obstacles.push_back(b);
  return o;
}

TEST(BrakingRisk, RadiusAndSpeedTermsFollowTheStoppingArgument) {
  RobotSpec robot;  // 0.8 m × 0.4 m: bounding radius 0.4472 m
  const Observation o = one_occluder({0.0, 0.0}, 1.2, &robot);
  RiskRegionParams p;
  p.braking = true;
  p.braking_delay = 0.1;  // T
  p.braking_decel = 4.0;  // a
  const double v_obs = 1.0;
  const std::vector<RiskCircle> circles = compute_risk_regions(o, v_obs, p);
  ASSERT_EQ(circles.size(), 4u);  // 2 lines × 2 circles, none near the robot
  const double r_obs = std::hypot(0.75, 0.75);
  for (const RiskCircle& c : circles) {
    // r_obs + v_obs·T; speed terms v_obs/a + T and 1/(2a); no growth along the horizon.
    EXPECT_NEAR(c.circle.r, r_obs + v_obs * 0.1, 1e-12);
    EXPECT_NEAR(c.speed_gain, 1.0 / 4.0 + 0.1, 1e-12);
    EXPECT_NEAR(c.speed_gain2, 1.0 / 8.0, 1e-12);
    EXPECT_EQ(c.growth, 0.0);
    EXPECT_FALSE(c.shrunk);
  }
  // In the solver the keep-out radius at 2 m/s: r + 0.35·2 + 0.125·4 (+ what the caller inflates).
  solver::BranchSpec b;
  ASSERT_TRUE(b.add_speed_risk({0.0, 0.0}, circles[0].circle.r, circles[0].speed_gain, circles[0].speed_gain2).ok());
  EXPECT_NEAR(b.circles[0].radius_at(5, 0.25, 2.0), r_obs + 0.1 + 0.7 + 0.5, 1e-12);
  EXPECT_NEAR(b.circles[0].radius_at(5, 0.25, 0.0), r_obs + 0.1, 1e-12);
  EXPECT_NEAR(b.circles[0].radius_speed_slope(2.0), 0.35 + 2.0 * 0.125 * 2.0, 1e-12);
}

TEST(BrakingRisk, AStandingRobotBesideTheOccluderSatisfiesItsRegion) {
  RobotSpec robot;
  // 1.6 m before the occluder's centre, beside its lane-side edge: the constant part is cut by the
  // containment rule so that the robot at rest keeps its bounding radius + clearance free.
  const Observation o = one_occluder({3.6, 0.0}, 0.0, &robot);
  RiskRegionParams p;
  p.braking = true;
  const std::vector<RiskCircle> circles = compute_risk_regions(o, 1.0, p);
  ASSERT_FALSE(circles.empty());
  for (const RiskCircle& c : circles)
    EXPECT_LE(c.circle.r + robot.bounding_radius() + p.containment_clearance,
              distance(c.circle.c, o.pose.p) + 1e-12);
}

}  // namespace
}  // namespace occnav
