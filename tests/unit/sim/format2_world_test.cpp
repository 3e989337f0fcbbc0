// Format 2 motions, triggers and shapes in the World, against closed forms: constant-velocity
// position c0 + v·(t − t_trigger), piecewise-linear waypoint interpolation, a time trigger
// starting at its time, shared triggers, and distances and contacts of circles, polygons and walls.
#include <gtest/gtest.h>

#include <cmath>

#include "occnav/scenario/loader.hpp"
#include "occnav/sim/perception.hpp"
#include "occnav/sim/world.hpp"

namespace occnav {
namespace {

// A format 2 scene; the robot starts at the origin facing +x, far from the obstacles below.
Scenario scene(const std::string& obstacles, const std::string& extra = "") {
  return load_scenario_text("format: 2\nname: t\nrobot:\n  start: {x: 0, y: 0}\n  goal: {x: 30, y: 0}\nobstacles:\n" +
                                obstacles + extra,
                            "t.yaml");
}

const Pose kFar{{-50.0, -50.0}, 0.0};  // a car pose that reaches no distance trigger

TEST(Format2World, ConstantVelocityFromTimeTrigger) {
  const Scenario s = scene(
      "  - name: m\n    center: [10, 5]\n    shape: {kind: circle, radius: 0.3}\n"
      "    motion: {kind: velocity, velocity: [-0.5, 0.25], duration: 4}\n    trigger: {kind: time, time: 1.0}\n");
  World w(s);
  const double dt = 0.01;
  double t_trigger = NAN;
  for (int k = 1; k <= 700; ++k) {
    w.step(dt, kFar, {});
    if (std::isnan(t_trigger) && w.obstacle_triggered(0)) t_trigger = w.obstacle_trigger_time(0);
    const double t = w.time();
    if (t < 1.0 - 1e-9) {
      EXPECT_FALSE(w.obstacle_triggered(0)) << t;
      EXPECT_EQ(w.obstacle_pose(0).p, (Vec2{10.0, 5.0}));
      continue;
    }
    // Started at the first step whose time reached 1 s; then c0 + v·min(t − t0, 4).
    EXPECT_NEAR(t_trigger, 1.0, 1e-9);
    const double tau = std::min(t - t_trigger, 4.0);
    EXPECT_NEAR(w.obstacle_pose(0).p.x, 10.0 - 0.5 * tau, 1e-12) << t;
    EXPECT_NEAR(w.obstacle_pose(0).p.y, 5.0 + 0.25 * tau, 1e-12) << t;
    const Vec2 v = w.obstacle_velocity(0);
    if (t - t_trigger < 4.0 - 1e-9) {
      EXPECT_EQ(v, (Vec2{-0.5, 0.25}));
    } else if (t - t_trigger > 4.0 + 1e-9) {
      EXPECT_EQ(v, (Vec2{}));
    }
  }
}

TEST(Format2World, TrajectoryInterpolatesPiecewiseLinearWithHeadings) {
  // Waypoints (0, 10) at 0 s, (4, 10) at 2 s, (4, 12) at 4 s; headings 0, 0, 90 deg.
  const Scenario s = scene(
      "  - name: m\n    shape: {kind: box, size: [1, 0.5]}\n"
      "    motion: {kind: trajectory, times: [0, 2, 4], points: [[0, 10], [4, 10], [4, 12]], heading_deg: [0, 0, 90]}\n"
      "    trigger: {kind: time, time: 0}\n");
  World w(s);
  for (int k = 1; k <= 500; ++k) {
    w.step(0.01, kFar, {});
    const double tau = w.time() - w.obstacle_trigger_time(0);
    const Pose p = w.obstacle_pose(0);
    Vec2 expected;
    double yaw = 0.0;
    if (tau < 2.0) {
      expected = {2.0 * tau, 10.0};
    } else if (tau < 4.0) {
      expected = {4.0, 10.0 + (tau - 2.0)};
      yaw = 0.5 * kPi * (tau - 2.0) / 2.0;
    } else {
      expected = {4.0, 12.0};
      yaw = 0.5 * kPi;
    }
    EXPECT_NEAR(p.p.x, expected.x, 1e-9) << tau;
    EXPECT_NEAR(p.p.y, expected.y, 1e-9) << tau;
    EXPECT_NEAR(p.theta, yaw, 1e-9) << tau;
    // The box turns with the heading (its bounding box is its own box for a box shape).
    EXPECT_NEAR(w.obstacle_box(0).yaw, yaw, 1e-9);
  }
  EXPECT_EQ(w.obstacle_velocity(0), (Vec2{}));
}

TEST(Format2World, SharedTriggerStartsEveryMemberTogether) {
  // Both movers share a point trigger: the robot within 1 m of (5, 0).
  const Scenario s = scene(
      "  - name: a\n    center: [10, 4]\n    motion: {kind: velocity, velocity: [0, -1]}\n    trigger: go\n"
      "  - name: b\n    center: [14, -4]\n    motion: {kind: velocity, velocity: [0, 1]}\n    trigger: go\n",
      "triggers:\n  go: {kind: point, point: [5, 0], distance: 1}\n");
  World w(s);
  // The car moves along x at 1 m/s from x = 0: it is within 1 m of (5, 0) from x = 4 on.
  for (int k = 1; k <= 600; ++k) {
    const double t = k * 0.01;
    w.step(0.01, Pose{{t, 0.0}, 0.0}, {1.0, 0.0});
    if (t < 4.0 - 1e-6) {
      EXPECT_FALSE(w.obstacle_triggered(0));
      EXPECT_FALSE(w.obstacle_triggered(1));
    }
  }
  ASSERT_TRUE(w.obstacle_triggered(0));
  EXPECT_EQ(w.obstacle_trigger_time(0), w.obstacle_trigger_time(1));
  EXPECT_NEAR(w.obstacle_trigger_time(0), 4.0, 0.011);
}

TEST(Format2World, RegionAndDistanceTriggers) {
  const Scenario s = scene(
      "  - name: r\n    center: [20, 5]\n    motion: {kind: velocity, velocity: [0, -1]}\n"
      "    trigger: {kind: region, center: [3, 0], size: [1, 1]}\n"
      "  - name: d\n    center: [8, 3]\n    shape: {kind: circle, radius: 0.5}\n"
      "    motion: {kind: velocity, velocity: [0, 1]}\n    trigger: {kind: distance, distance: 1.5}\n");
  World w(s);
  double t_region = NAN, t_dist = NAN;
  for (int k = 1; k <= 1000; ++k) {
    const double t = k * 0.01;
    w.step(0.01, Pose{{t, 0.0}, 0.0}, {1.0, 0.0});
    if (std::isnan(t_region) && w.obstacle_triggered(0)) t_region = w.time();
    if (std::isnan(t_dist) && w.obstacle_triggered(1)) t_dist = w.time();
  }
  // Region [2.5, 3.5] x [-0.5, 0.5]: entered at x = 2.5.
  EXPECT_NEAR(t_region, 2.5, 0.011);
  // Circle of radius 0.5 at (8, 3): its distance from any (x, 0) is at least 3 − 0.5 = 2.5 > 1.5,
  // so it never starts; the same circle with a 2.5 m trigger starts at x = 8 (below).
  EXPECT_TRUE(std::isnan(t_dist));
  const Scenario s2 = scene(
      "  - name: d\n    center: [8, 3]\n    shape: {kind: circle, radius: 0.5}\n"
      "    motion: {kind: velocity, velocity: [0, 1]}\n    trigger: {kind: distance, distance: 2.5}\n");
  World w2(s2);
  for (int k = 1; k <= 1000 && !w2.obstacle_triggered(0); ++k) w2.step(0.01, Pose{{k * 0.01, 0.0}, 0.0}, {1.0, 0.0});
  EXPECT_NEAR(w2.obstacle_trigger_time(0), 8.0, 0.011);
}

TEST(Format2World, ClearanceToCirclePolygonAndWall) {
  const Scenario s = scene(
      "  - name: c\n    center: [3, 0]\n    shape: {kind: circle, radius: 0.5}\n"
      "  - name: p\n    shape: {kind: polygon, vertices: [[-1, 2], [1, 2], [0, 3]]}\n"
      "  - name: w\n    shape: {kind: wall, thickness: 0.2, points: [[-5, -2], [5, -2], [5, -6]]}\n");
  World w(s);
  std::vector<ShapePiece> pieces;
  // Car footprint 0.8 x 0.4 at the origin: x in [-0.4, 0.4], y in [-0.2, 0.2].
  const OrientedBox car{{0.0, 0.0}, {0.8, 0.4}, 0.0};
  int nearest = -1;
  const double c = w.clearance(car, &nearest);
  // Circle: 3 − 0.5 − 0.4 = 2.1; polygon: its lowest edge y = 2, so 2 − 0.2 = 1.8;
  // wall: axis y = −2, half thickness 0.1: 2 − 0.1 − 0.2 = 1.7 (the nearest).
  EXPECT_NEAR(c, 1.7, 1e-12);
  EXPECT_EQ(nearest, 2);
  w.obstacle_pieces(0, pieces);
  EXPECT_NEAR(pieces_box_distance(pieces, car), 2.1, 1e-12);
  w.obstacle_pieces(1, pieces);
  EXPECT_NEAR(pieces_box_distance(pieces, car), 1.8, 1e-12);
  // The wall's bounding box spans both segments and their caps.
  const OrientedBox wb = w.obstacle_box(2);
  EXPECT_TRUE(wb.contains({5.0, -6.0}));
  EXPECT_TRUE(wb.contains({-5.0, -2.0}));
}

TEST(Format2World, ContactWithACircleAndOneEventForAMultiSegmentWall) {
  const Scenario s = scene(
      "  - name: c\n    center: [6, 0]\n    shape: {kind: circle, radius: 0.5}\n"
      "  - name: w\n    shape: {kind: wall, thickness: 0.2, points: [[10, -3], [10, 3], [14, 3]]}\n");
  World w(s);
  // Drive through the circle, then along x into the wall's corner region at (10, 3).
  int circle_contacts = 0, wall_contacts = 0;
  double t_circle = NAN;
  for (int k = 1; k <= 1200; ++k) {
    const double x = k * 0.01;
    w.step(0.01, Pose{{x, 2.9}, 0.0}, {1.0, 0.0});
    for (const ContactEvent& e : w.new_contacts()) (e.obstacle == 0 ? circle_contacts : wall_contacts)++;
  }
  EXPECT_EQ(circle_contacts, 0);  // at y = 2.9 the car passes far above the circle
  EXPECT_EQ(wall_contacts, 1);    // two segment fixtures touched: one event
  World w2(s);
  for (int k = 1; k <= 700; ++k) {
    const double x = k * 0.01;
    w2.step(0.01, Pose{{x, 0.0}, 0.0}, {1.0, 0.0});
    for (const ContactEvent& e : w2.new_contacts())
      if (e.obstacle == 0 && std::isnan(t_circle)) t_circle = e.t;
  }
  // Front edge x + 0.4 meets the circle's leftmost point 5.5 at x = 5.1.
  EXPECT_NEAR(t_circle, 5.1, 0.011);
}

TEST(Format2World, VisibilityOfShapesUnderBothRules) {
  // A pillar behind a wide block: its centre is hidden, but its top edge shows above the block
  // under the boundary rule.
  const std::string obstacles =
      "  - name: block\n    center: [5, 0]\n    shape: {kind: box, size: [1, 2]}\n"
      "  - name: pillar\n    center: [8, 0.6]\n    shape: {kind: circle, radius: 1.0}\n";
  const Scenario centre = scene(obstacles);
  const Scenario boundary = scene(obstacles, "sensor: {visibility: boundary}\n");
  World wc(centre), wb(boundary);
  const Perception pc(centre.sensor, wc), pb(boundary.sensor, wb);
  const Pose robot{{0.0, 0.0}, 0.0};
  EXPECT_TRUE(pc.is_visible(robot, 0));
  // The ray to (8, 0.6) passes x = 4.5 at y = 0.3375 < 1: blocked by the block.
  EXPECT_FALSE(pc.is_visible(robot, 1));
  // Boundary samples (8 points at 0.98 r): the highest, (8, 1.58), is seen along a ray that is at
  // y = 1.58·4.5/8 = 0.89 < 1 where it meets the block (x = 4.5): blocked, and every lower one
  // too. The pillar stays hidden under both rules.
  EXPECT_FALSE(pb.is_visible(robot, 1));
  // From (0, 1.5) the ray to (8, 1.58) is above y = 1 over the block: seen under the boundary
  // rule, while the centre (8, 0.6) is still behind it (at x = 4.5, y = 1.5 − 0.9·4.5/8 = 0.99).
  const Pose high{{0.0, 1.5}, 0.0};
  EXPECT_TRUE(pb.is_visible(high, 1));
  EXPECT_FALSE(pc.is_visible(high, 1));
}

TEST(Format2World, VisibleTriggerStartsOnFirstSight) {
  const Scenario s = scene(
      "  - name: block\n    center: [5, 0]\n    shape: {kind: box, size: [1, 4]}\n"
      "  - name: dog\n    center: [9, 0]\n    shape: {kind: circle, radius: 0.3}\n"
      "    motion: {kind: velocity, velocity: [0, 1], duration: 1}\n    trigger: {kind: visible}\n");
  World w(s);
  const Perception p(s.sensor, w);
  w.set_visibility_test([&p](const Pose& pose, int i) { return p.is_visible(pose, i); });
  // The robot moves up along x = 0: the dog's centre (9, 0) is behind the block (x 4.5..5.5,
  // y -2..2) until the ray from (0, y) to it clears the block's far top corner (5.5, 2):
  // y·(1 − 5.5/9) > 2, y > 18/3.5 = 5.142857.
  double t_start = NAN;
  for (int k = 1; k <= 600; ++k) {
    const double y = k * 0.01;
    w.step(0.01, Pose{{0.0, y}, 0.0}, {0.0, 1.0});
    if (std::isnan(t_start) && w.obstacle_triggered(1)) t_start = w.time();
  }
  EXPECT_NEAR(t_start, 18.0 / 3.5, 0.011);
}

}  // namespace
}  // namespace occnav
