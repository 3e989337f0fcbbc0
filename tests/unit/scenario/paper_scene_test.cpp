// scenarios/paper.yaml reconstructs the paper's scene (Section V-A, Fig. 3). These tests check
// the properties the reconstruction promises with their own small geometry (axis-aligned boxes,
// sampled segments, a constant-speed blind drive) rather than occnav's geometry code.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "occnav/scenario/loader.hpp"

using namespace occnav;

namespace {

struct Aabb {
  double x0, x1, y0, y1;
};

Aabb aabb(Vec2 c, Vec2 size) { return {c.x - size.x / 2, c.x + size.x / 2, c.y - size.y / 2, c.y + size.y / 2}; }
bool overlap(const Aabb& a, const Aabb& b) { return a.x0 <= b.x1 && b.x0 <= a.x1 && a.y0 <= b.y1 && b.y0 <= a.y1; }
bool inside(const Aabb& a, Vec2 p) { return p.x >= a.x0 && p.x <= a.x1 && p.y >= a.y0 && p.y <= a.y1; }
double gap(const Aabb& a, const Aabb& b) {
  const double dx = std::max({0.0, b.x0 - a.x1, a.x0 - b.x1});
  const double dy = std::max({0.0, b.y0 - a.y1, a.y0 - b.y1});
  return std::hypot(dx, dy);
}
double point_box_distance(Vec2 p, const Aabb& a) {
  const double dx = std::max({0.0, a.x0 - p.x, p.x - a.x1});
  const double dy = std::max({0.0, a.y0 - p.y, p.y - a.y1});
  return std::hypot(dx, dy);
}
// True when the segment from `a` to `b` passes through the box (sampled every 1 mm).
bool segment_crosses(Vec2 a, Vec2 b, const Aabb& box) {
  const int n = static_cast<int>(distance(a, b) / 1e-3) + 1;
  for (int i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    if (inside(box, a + (b - a) * t)) return true;
  }
  return false;
}

const Scenario& paper() {
  static const Scenario s = load_scenario_file(std::string(OCCNAV_SOURCE_DIR) + "/scenarios/paper.yaml");
  return s;
}

// A blind robot drives along y = 0 at constant `v` from x = 0; each mover starts when the
// robot's centre is within its trigger distance of the box. Returns the names of the movers that
// touch the robot's 0.8 × 0.4 footprint (time step 1 ms).
std::vector<std::string> blind_drive_hits(const Scenario& s, double v) {
  std::vector<std::string> hits;
  for (const ObstacleSpec& o : s.obstacles) {
    if (!o.motion) continue;
    const Aabb start_box = aabb(o.box.c, o.box.size);
    bool moving = false;
    double moved = 0.0;
    const double dt = 1e-3;
    for (double t = 0.0; t < s.sim.time_limit; t += dt) {
      const Vec2 robot{v * t, 0.0};
      Aabb box = start_box;
      box.y0 += moved * (o.motion->velocity > 0 ? 1 : -1);
      box.y1 += moved * (o.motion->velocity > 0 ? 1 : -1);
      if (!moving && point_box_distance(robot, box) <= o.motion->trigger_distance) moving = true;
      if (overlap(aabb(robot, {s.robot.length, s.robot.width}), box)) {
        hits.push_back(o.name);
        break;
      }
      if (moving) moved = std::min(moved + std::abs(o.motion->velocity) * dt, o.motion->travel);
    }
  }
  return hits;
}

}  // namespace

TEST(PaperScene, UsesThePapersDimensionsAndSettings) {
  const Scenario& s = paper();
  EXPECT_EQ(s.robot.length, 0.8);
  EXPECT_EQ(s.robot.width, 0.4);
  EXPECT_EQ(s.robot.v_ref, 1.8);
  for (const ObstacleSpec& o : s.obstacles) EXPECT_EQ(o.box.size, (Vec2{1.5, 1.5})) << o.name;
  EXPECT_EQ(s.sensor.range, 12.0);
  EXPECT_DOUBLE_EQ(s.sensor.fov * 180.0 / kPi, 120.0);
  // Route along +x, goal 30–40 m ahead.
  EXPECT_EQ(s.robot.start.p, (Vec2{0.0, 0.0}));
  EXPECT_EQ(s.robot.start.theta, 0.0);
  EXPECT_GE(s.robot.goal.x, 30.0);
  EXPECT_LE(s.robot.goal.x, 40.0);
  EXPECT_EQ(s.robot.goal.y, 0.0);
  // The paper's names.
  EXPECT_EQ(s.obstacles[0].name, "Obs1");
  EXPECT_EQ(s.obstacles[2].name, "Obs3");
}

TEST(PaperScene, HasAtLeastTwoMoversWithThePapersSpeedAndTrigger) {
  int movers = 0;
  for (const ObstacleSpec& o : paper().obstacles) {
    if (!o.motion) continue;
    ++movers;
    EXPECT_GE(std::abs(o.motion->velocity), 0.6) << o.name;
    EXPECT_LE(std::abs(o.motion->velocity), 1.0) << o.name;
    EXPECT_EQ(o.motion->trigger_distance, 2.0) << o.name;
    // It moves towards the route (y = 0) and crosses it completely: its final box clears the
    // 0.4 m wide car on the centre line.
    EXPECT_LT(o.motion->velocity * o.box.c.y, 0.0) << o.name;
    const double final_y = o.box.c.y + (o.motion->velocity > 0 ? 1 : -1) * o.motion->travel;
    EXPECT_GT(std::abs(final_y) - o.box.size.y / 2, 0.2) << o.name;  // car half width
    EXPECT_LT(final_y * o.box.c.y, 0.0) << o.name;  // ends on the other side of the route
  }
  EXPECT_GE(movers, 2);
}

TEST(PaperScene, MoversAreHiddenBehindAStaticBlockFromTheStart) {
  const Scenario& s = paper();
  for (const ObstacleSpec& m : s.obstacles) {
    if (!m.motion) continue;
    bool hidden = false;
    for (const ObstacleSpec& o : s.obstacles)
      if (!o.motion && segment_crosses(s.robot.start.p, m.box.c, aabb(o.box.c, o.box.size))) hidden = true;
    EXPECT_TRUE(hidden) << m.name << " is visible from the start pose";
  }
}

TEST(PaperScene, ABlindRobotIsHitByEveryMover) {
  // At the reference speed, and slower or faster, every mover reaches the route while the car
  // passes it.
  for (double v : {1.0, 1.8, 2.5}) {
    const auto hits = blind_drive_hits(paper(), v);
    EXPECT_EQ(hits.size(), 2u) << "at " << v << " m/s";
  }
}

TEST(PaperScene, LeavesPassagesAndAFreeLane) {
  const Scenario& s = paper();
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const ObstacleSpec& a = s.obstacles[i];
    const Aabb box_a = aabb(a.box.c, a.box.size);
    // Nothing stands on the route: the lane |y| < 0.9 m is free (0.7 m each side of the car).
    EXPECT_GE(std::min(std::abs(box_a.y0), std::abs(box_a.y1)), 0.9 - 1e-9) << a.name;
    EXPECT_FALSE(box_a.y0 < 0.0 && box_a.y1 > 0.0) << a.name;
    for (std::size_t j = i + 1; j < s.obstacles.size(); ++j) {
      const ObstacleSpec& b = s.obstacles[j];
      const Aabb box_b = aabb(b.box.c, b.box.size);
      EXPECT_FALSE(overlap(box_a, box_b)) << a.name << " / " << b.name;
      // Static blocks leave passages of at least 1.6 m (4 robot widths, 2 lengths).
      if (!a.motion && !b.motion) {
        EXPECT_GE(gap(box_a, box_b), 1.6 - 1e-9) << a.name << " / " << b.name;
      }
    }
  }
}

TEST(PaperScene, MoversSweepThroughFreeSpace) {
  const Scenario& s = paper();
  for (const ObstacleSpec& m : s.obstacles) {
    if (!m.motion) continue;
    Aabb swept = aabb(m.box.c, m.box.size);
    const double dy = (m.motion->velocity > 0 ? 1 : -1) * m.motion->travel;
    swept.y0 = std::min(swept.y0, swept.y0 + dy);
    swept.y1 = std::max(swept.y1, swept.y1 + dy);
    for (const ObstacleSpec& o : s.obstacles)
      if (!o.motion) {
        EXPECT_FALSE(overlap(swept, aabb(o.box.c, o.box.size))) << m.name << " sweeps into " << o.name;
      }
  }
}

TEST(CorridorScene, ABlindRobotIsHitByTheMover) {
  const Scenario s = load_scenario_file(std::string(OCCNAV_SOURCE_DIR) + "/scenarios/corridor.yaml");
  EXPECT_EQ(blind_drive_hits(s, 1.8), std::vector<std::string>{"Obs2"});
}
