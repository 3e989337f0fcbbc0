// The goal approach (branch::approach_speed): the speed reference near the goal, checked against
// the closed forms of its header with the car's deceleration 4 m/s² (a = 2 m/s²), tolerance 0.5 m
// and a 6 s horizon.
#include <gtest/gtest.h>

#include <cmath>

#include "occnav/planners/branch_common.hpp"

namespace occnav {
namespace {

struct Scene {
  RobotSpec robot;
  Observation obs;
  Scene(Vec2 goal, double theta = 0.0) {
    robot.max_decel = 4.0;
    robot.goal_tolerance = 0.5;
    obs.robot = &robot;
    obs.pose = Pose{{0.0, 0.0}, theta};
    obs.goal = goal;
  }
};

TEST(ApproachSpeed, FarAheadKeepsTheReference) {
  Scene s({30.0, 0.0});
  EXPECT_EQ(branch::approach_speed(s.obs, 3.5, 6.0), 3.5);
}

TEST(ApproachSpeed, StraightAheadStopsWithinTheTolerance) {
  // d = 2 − 0.25 = 1.75 m: √(2·2·1.75) = √7; the horizon cap 2·2/6 + 3.5 does not bind.
  Scene s({2.0, 0.0});
  EXPECT_NEAR(branch::approach_speed(s.obs, 3.5, 6.0), std::sqrt(7.0), 1e-12);
  // Braking from that speed at a = 2 m/s² covers v²/(2a) = 1.75 m: it stops 0.25 m inside the goal circle.
  const double v = branch::approach_speed(s.obs, 3.5, 6.0);
  EXPECT_NEAR(2.0 - v * v / 4.0, 0.25, 1e-12);
}

TEST(ApproachSpeed, AGoalBesideTheCarIsApproachedSlowly) {
  // Goal 4 m to the left: κ = 2·4/16 = 0.5 1/m, √(a/κ) = 2 m/s; cos α = 0, so the horizon cap is
  // 2·4/6 = 4/3 m/s, the smallest of the bounds.
  Scene s({0.0, 4.0});
  EXPECT_NEAR(branch::approach_speed(s.obs, 3.5, 6.0), 4.0 / 3.0, 1e-12);
  // The same scene rotated by 90°: the car faces +y and the goal (−4, 0) lies 4 m to its left.
  Scene r({-4.0, 0.0}, 1.5707963267948966);
  EXPECT_NEAR(branch::approach_speed(r.obs, 3.5, 6.0), 4.0 / 3.0, 1e-12);
}

TEST(ApproachSpeed, BehindTheCarTheFloorKeepsItMoving) {
  // Goal 0.5 m behind, inside no bound but the floor: √(2·2·0.25) = 1, cap max(2·0.5/6, 0.3) = 0.3.
  Scene s({-0.5, 0.0});
  EXPECT_NEAR(branch::approach_speed(s.obs, 3.5, 6.0), 0.3, 1e-12);
}

}  // namespace
}  // namespace occnav
