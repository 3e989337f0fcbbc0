// Reversing out of a dead end (reverse_manoeuvre.hpp): the arc formula against hand values, and
// when a manoeuvre starts (facing a wall with min_speed < 0) and when it does not.
#include <gtest/gtest.h>

#include <cmath>

#include "occnav/planners/reverse_manoeuvre.hpp"

namespace occnav {
namespace {

constexpr double kHalfPi = 1.5707963267948966;

TEST(ReverseArc, QuarterCirclesForwardAndBackward) {
  // Curvature 1 from the origin heading +x: the circle of radius 1 centred at (0, 1).
  const Pose fwd = branch::arc_pose(Pose{{0.0, 0.0}, 0.0}, 1.0, kHalfPi);
  EXPECT_NEAR(fwd.p.x, 1.0, 1e-12);
  EXPECT_NEAR(fwd.p.y, 1.0, 1e-12);
  EXPECT_NEAR(fwd.theta, kHalfPi, 1e-12);
  const Pose back = branch::arc_pose(Pose{{0.0, 0.0}, 0.0}, 1.0, -kHalfPi);
  EXPECT_NEAR(back.p.x, -1.0, 1e-12);
  EXPECT_NEAR(back.p.y, 1.0, 1e-12);
  EXPECT_NEAR(back.theta, -kHalfPi, 1e-12);
  const Pose straight = branch::arc_pose(Pose{{1.0, 2.0}, kHalfPi}, 0.0, -1.5);
  EXPECT_NEAR(straight.p.x, 1.0, 1e-12);
  EXPECT_NEAR(straight.p.y, 0.5, 1e-12);
}

struct Bay {
  RobotSpec robot;
  Observation obs;
  Bay() {
    robot.min_speed = -1.0;
    obs.robot = &robot;
    obs.pose = Pose{{0.0, 0.0}, 0.0};
    obs.v = 0.0;
    obs.v_ref = 1.8;
    obs.control_period = 0.1;
  }
  void add_box(int id, Vec2 c, Vec2 size) {
    VisibleObstacle o;
    o.id = id;
    o.box = {c, size, 0.0};
    o.bound = o.box.bounding_circle();
    obs.obstacles.push_back(o);
  }
};

TEST(ReverseManoeuvre, BacksOutOfABayAndStops) {
  // A 6 m wall with its face 1.0 m ahead, nothing behind. The default car's tightest turn has
  // radius L / tan δ_max = 0.5 / tan 0.6 ≈ 0.73 m, so a quarter turn brings its centre to
  // x ≈ 0.73 m, 0.27 m from the face, inside the inflation 0.447 + 0.1 m: every forward arc is
  // blocked.
  Bay b;
  b.add_box(0, {1.2, 0.0}, {0.4, 6.0});
  const double kmax = std::tan(b.robot.max_steer) / b.robot.wheelbase;
  ASSERT_NEAR(1.0 / kmax, 0.73, 0.01);
  for (double k : {-kmax, 0.0, kmax}) ASSERT_FALSE(branch::arc_free(b.obs, k, 2.0, 0.1)) << k;
  EXPECT_TRUE(branch::arc_free(b.obs, 0.0, -1.5, 0.1));
  branch::ReverseManoeuvre m;
  ASSERT_TRUE(m.try_start(b.obs, Vec2{0.0, 10.0}));
  EXPECT_TRUE(m.active());
  Plan out;
  m.command(b.obs, out);
  EXPECT_LT(out.v_cmd, 0.0);
  EXPECT_NEAR(out.v_cmd, -0.5, 1e-12);  // min(0.5, |min_speed| = 1, v_ref / 2 = 0.9)
  EXPECT_EQ(out.status, PlanStatus::kOpenLoop);
  // Straight back first, when that is free.
  EXPECT_EQ(out.omega_cmd, 0.0);
  // Backing at 0.5 m/s for 1.5 m, then braking to a stop, ends the manoeuvre.
  b.obs.v = -0.5;
  int steps = 0;
  while (m.active() && steps < 100) {
    if (out.v_cmd == 0.0) b.obs.v = 0.0;  // stopped (the test moves no pose)
    m.command(b.obs, out);
    ++steps;
  }
  EXPECT_FALSE(m.active());
  EXPECT_GE(steps, 25);  // about 1.5 m / 0.5 m/s / 0.1 s, less the braking distance
  EXPECT_LE(steps, 31);
}

TEST(ReverseManoeuvre, StartsOnlyWhenAllowedBlockedAndFreeBehind) {
  Bay b;
  b.add_box(0, {1.2, 0.0}, {0.4, 6.0});
  branch::ReverseManoeuvre m;
  ASSERT_TRUE(m.try_start(b.obs, Vec2{10.0, 0.0}));  // the bay of the test above
  m.reset();
  b.robot.min_speed = 0.0;  // forward only
  EXPECT_FALSE(m.try_start(b.obs, Vec2{10.0, 0.0}));
  b.robot.min_speed = -1.0;
  b.obs.v = 0.5;  // still moving
  EXPECT_FALSE(m.try_start(b.obs, Vec2{10.0, 0.0}));
  b.obs.v = 0.0;
  b.add_box(1, {-1.2, 0.0}, {0.4, 6.0});  // a wall behind too: no free backward arc
  EXPECT_FALSE(m.try_start(b.obs, Vec2{10.0, 0.0}));
  b.obs.obstacles.pop_back();
  b.add_box(1, {-1.6, 0.0}, {0.4, 0.6});  // a short block behind: straight back is blocked,
  ASSERT_TRUE(m.try_start(b.obs, Vec2{0.0, 10.0}));  // an arc is not: backing turns the nose left
  Plan out;
  m.command(b.obs, out);
  EXPECT_GT(out.omega_cmd, 0.0);  // target on the left, v < 0 with the wheels turned right
  m.reset();
  b.obs.obstacles.clear();  // open space: a forward arc is free
  EXPECT_FALSE(m.try_start(b.obs, Vec2{10.0, 0.0}));
  branch::ReverseParams off;
  off.distance = 0.0;
  m.set_params(off);
  b.add_box(0, {1.2, 0.0}, {0.4, 6.0});
  EXPECT_FALSE(m.try_start(b.obs, Vec2{10.0, 0.0}));
}

}  // namespace
}  // namespace occnav
