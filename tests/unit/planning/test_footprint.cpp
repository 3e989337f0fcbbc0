// The footprint models (planning/footprint.hpp): the capsule's size by hand, its distance by hand
// in a turned frame, and the invariant the keep-out constraints rely on — the capsule contains the
// robot's rectangle, so clearing the capsule clears the car.
#include "occnav/planning/footprint.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace occnav {
namespace {

RobotSpec robot(double length, double width) {
  RobotSpec r;
  r.length = length;
  r.width = width;
  return r;
}

TEST(Footprint, ShapesByHand) {
  const BodyShape circle = body_shape(robot(0.8, 0.4), FootprintModel::kCircle);
  EXPECT_EQ(circle.half_length, 0.0);
  EXPECT_NEAR(circle.radius, 0.5 * std::sqrt(0.8 * 0.8 + 0.4 * 0.4), 1e-15);  // 0.4472 m
  const BodyShape capsule = body_shape(robot(4.5, 1.6), FootprintModel::kCapsule);
  EXPECT_EQ(capsule.half_length, 2.25);
  EXPECT_EQ(capsule.radius, 0.8);
  // It reaches L/2 + W/2 = 3.05 m ahead of the centre and W/2 = 0.8 m to the side.
  const Pose origin{{0.0, 0.0}, 0.0};
  EXPECT_NEAR(capsule.distance(origin, {3.05, 0.0}), 0.0, 1e-12);
  EXPECT_NEAR(capsule.distance(origin, {-1.0, 0.8}), 0.0, 1e-12);
  // A robot as wide as long (or wider) keeps its bounding circle.
  EXPECT_EQ(body_shape(robot(1.0, 1.0), FootprintModel::kCapsule).half_length, 0.0);
  EXPECT_NEAR(body_shape(robot(0.5, 1.0), FootprintModel::kCapsule).radius, 0.5 * std::hypot(0.5, 1.0), 1e-15);
  FootprintModel m = FootprintModel::kCircle;
  ASSERT_TRUE(footprint_from_string("capsule", m));
  EXPECT_EQ(m, FootprintModel::kCapsule);
  EXPECT_STREQ(to_string(m), "capsule");
  EXPECT_FALSE(footprint_from_string("discs", m));
}

TEST(Footprint, CapsuleDistanceByHand) {
  // A 4 × 1 robot at (1, 2) facing +y: axis from (1, 0) to (1, 4), radius 0.5.
  const BodyShape b = body_shape(robot(4.0, 1.0), FootprintModel::kCapsule);
  const Pose pose{{1.0, 2.0}, M_PI / 2};
  EXPECT_NEAR(b.distance(pose, {3.0, 3.0}), 2.0 - 0.5, 1e-12);                 // beside the axis
  EXPECT_NEAR(b.distance(pose, {1.0, 7.0}), 3.0 - 0.5, 1e-12);                 // ahead of the front end
  EXPECT_NEAR(b.distance(pose, {4.0, -4.0}), std::hypot(3.0, 4.0) - 0.5, 1e-12);  // behind, off to the side
  EXPECT_NEAR(b.distance(pose, {1.2, 2.5}), 0.2 - 0.5, 1e-12);                 // inside: negative
}

TEST(Footprint, CapsuleDistanceFromAPoseBehindItsCentre) {
  // The same 4 × 1 robot placed by a pose 1.5 m behind its centre (offset 1.5): the pose (1, 0.5)
  // facing +y puts the axis again from (1, 0) to (1, 4), so every distance is the one above.
  BodyShape b = body_shape(robot(4.0, 1.0), FootprintModel::kCapsule);
  b.offset = 1.5;
  const Pose pose{{1.0, 0.5}, M_PI / 2};
  EXPECT_NEAR(b.distance(pose, {3.0, 3.0}), 2.0 - 0.5, 1e-12);
  EXPECT_NEAR(b.distance(pose, {1.0, 7.0}), 3.0 - 0.5, 1e-12);
  EXPECT_NEAR(b.distance(pose, {4.0, -4.0}), std::hypot(3.0, 4.0) - 0.5, 1e-12);
  EXPECT_NEAR(b.distance(pose, {1.2, 2.5}), 0.2 - 0.5, 1e-12);
  // Behind the pose: the rear end is 1.5 − 2 = −0.5 m along the heading, at (1, 0).
  EXPECT_NEAR(b.distance(pose, {1.0, -1.0}), 1.0 - 0.5, 1e-12);
}

TEST(Footprint, CapsuleContainsTheRobotRectangle) {
  // For any point, the capsule is at least as near as the rectangle (it contains it), and no
  // nearer than the rectangle less W/2 (it reaches W/2 beyond the ends and is exact at the sides).
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-6.0, 6.0), a(-M_PI, M_PI);
  for (const auto& [length, width] : {std::pair{0.8, 0.4}, std::pair{4.5, 1.6}, std::pair{2.0, 1.9}}) {
    const RobotSpec r = robot(length, width);
    const BodyShape b = body_shape(r, FootprintModel::kCapsule);
    for (int i = 0; i < 2000; ++i) {
      const Pose pose{{u(rng), u(rng)}, a(rng)};
      const OrientedBox box{pose.p, {length, width}, pose.theta};
      const Vec2 c{u(rng), u(rng)};
      const double rect = box.distance_to(c);
      const double cap = std::max(b.distance(pose, c), 0.0);
      EXPECT_LE(cap, rect + 1e-12);
      EXPECT_GE(cap, rect - 0.5 * width - 1e-12);
      // Beside the body (within its length), exact.
      const Vec2 q = to_body(pose, c);
      if (std::abs(q.x) <= 0.5 * length) {
        EXPECT_NEAR(cap, rect, 1e-12);
      }
    }
  }
}

}  // namespace
}  // namespace occnav
