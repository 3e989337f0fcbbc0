// The "robust" family: every kind over many seeds against the guarantees and the geometry its
// header promises, checked from the scene alone (not from how the generator placed things).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "occnav/core/error.hpp"
#include "occnav/scenario/loader.hpp"
#include "occnav/scenegen/generator.hpp"
#include "occnav/scenegen/robust_generator.hpp"
#include "occnav/scenegen/scene_family.hpp"

namespace occnav {
namespace {

constexpr double kDeg = kPi / 180.0;

double path_length(const std::vector<Vec2>& p) {
  double L = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) L += distance(p[i - 1], p[i]);
  return L;
}

// The scene mapped back to its build frame: the start at the origin, heading +x (for kinds whose
// start faces along the path) — rotation and shift undone from the start pose alone.
Scenario to_build_frame(Scenario s) {
  const Pose start = s.robot.start;
  auto tf = [&](Vec2 p) { return rotate(p - start.p, -start.theta); };
  s.robot.start = Pose{{0.0, 0.0}, 0.0};
  s.robot.goal = tf(s.robot.goal);
  for (auto& q : s.reference_path) q = tf(q);
  for (auto& o : s.obstacles) {
    o.box.c = tf(o.box.c);
    o.box.yaw = wrap_angle(o.box.yaw - start.theta);
  }
  return s;
}

// The bounding box of path points and obstacle boxes, grown by `m`.
void bounds(const Scenario& s, double m, double& x0, double& x1, double& y0, double& y1) {
  x0 = y0 = 1e300;
  x1 = y1 = -1e300;
  auto grow = [&](Vec2 p, double r) {
    x0 = std::min(x0, p.x - r), x1 = std::max(x1, p.x + r), y0 = std::min(y0, p.y - r), y1 = std::max(y1, p.y + r);
  };
  for (const Vec2& p : s.reference_path) grow(p, m);
  for (const auto& o : s.obstacles) grow(o.box.c, o.box.bounding_radius() + m);
}

TEST(RobustGenerator, EveryKindValidWithPassageHiddenMoversAndMatchingName) {
  const auto& kinds = robust_kinds();
  ASSERT_GE(kinds.size(), 12u);
  for (std::size_t k = 0; k < kinds.size(); ++k)
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      RobustParams p;
      p.kind = kinds[k];
      SCOPED_TRACE(kinds[k] + " seed " + std::to_string(seed));
      const Scenario s = generate_robust(p, seed);
      EXPECT_EQ(s.name, "robust-" + std::to_string(seed) + "-" + kinds[k]);
      EXPECT_NO_THROW(validate_scenario(s));
      EXPECT_NO_THROW(load_scenario_text(scenario_to_yaml(s), "generated.yaml"));
      // A passage within the scene's bounds (grown by 1 m), in the frame the scene is in.
      double x0, x1, y0, y1;
      bounds(s, 1.0, x0, x1, y0, y1);
      EXPECT_TRUE(passage_exists(s, x0, x1, y0, y1, 0.1));
      // Hidden movers cross the reference path: they start on one side and stop on the other.
      for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
        const ObstacleSpec& o = s.obstacles[i];
        if (!o.motion) continue;
        EXPECT_TRUE(occluded_from(s, s.robot.start, static_cast<int>(i))) << o.name;
        const PathProjection a = project_on_path(s.reference_path, o.box.c);
        const Vec2 n = path_left_normal(s.reference_path, o.box.c);
        const double sign = o.motion->velocity > 0 ? 1.0 : -1.0;
        const Vec2 end = o.box.c + n * (sign * o.motion->travel);
        const PathProjection b = project_on_path(s.reference_path, end);
        EXPECT_LT(a.d * b.d, 0.0) << o.name << " does not cross the path";
        EXPECT_GE(std::abs(o.motion->velocity), 0.4);
        EXPECT_LE(std::abs(o.motion->velocity), 1.4);
      }
      // The time limit leaves 2.5 × the path length at v_ref.
      EXPECT_GE(s.sim.time_limit, 2.5 * path_length(s.reference_path) / s.robot.v_ref);
      // Goal at the path's end; the start on its first point.
      EXPECT_EQ(s.robot.goal, s.reference_path.back());
      EXPECT_EQ(s.robot.start.p, s.reference_path.front());
    }
}

TEST(RobustGenerator, KindGeometryAsPromised) {
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    RobustParams p;
    p.variants = false;  // heading +x from the origin: the build frame
    // gap: every wall across the route has one opening of 2.0–2.5 m.
    p.kind = "gap";
    {
      const Scenario s = generate_robust(p, seed);
      std::vector<const ObstacleSpec*> walls;
      for (const auto& o : s.obstacles)
        if (o.name.rfind("wall-", 0) == 0) walls.push_back(&o);
      ASSERT_TRUE(walls.size() == 2 || walls.size() == 4);
      for (std::size_t w = 0; w < walls.size(); w += 2) {
        const OrientedBox& a = walls[w]->box;
        const OrientedBox& b = walls[w + 1]->box;
        EXPECT_NEAR(a.c.x, b.c.x, 1e-9);
        const double opening = (b.c.y - 0.5 * b.size.x) - (a.c.y + 0.5 * a.size.x);
        EXPECT_GE(opening, 2.0 - 1e-9);
        EXPECT_LE(opening, 2.5 + 1e-9);
      }
    }
    // chicane: each board leaves a 2.0–2.8 m gap to the opposite wall.
    p.kind = "chicane";
    {
      const Scenario s = generate_robust(p, seed);
      double half_w = 0.0;
      for (const auto& o : s.obstacles)
        if (o.name == "wall-left") half_w = o.box.c.y - 0.5 * o.box.size.y;
      ASSERT_GT(half_w, 2.4);
      int boards = 0;
      for (const auto& o : s.obstacles) {
        if (o.name.rfind("board-", 0) != 0) continue;
        ++boards;
        // A board runs across from its wall: its tip is size.x/2 from its centre, towards the route.
        const double side = o.box.c.y > 0 ? 1.0 : -1.0;
        const double tip = o.box.c.y - side * 0.5 * o.box.size.x;
        const double gap = half_w + side * tip;  // tip to the opposite wall's face
        EXPECT_GE(gap, 2.0 - 1e-9);
        EXPECT_LE(gap, 2.8 + 1e-9);
      }
      EXPECT_GE(boards, 2);
    }
    // l_turn: the straight start→goal segment cuts the building; the path turns 90°.
    p.kind = "l_turn";
    {
      const Scenario s = generate_robust(p, seed);
      ASSERT_EQ(s.reference_path.size(), 3u);
      const Vec2 a = s.reference_path[1] - s.reference_path[0], b = s.reference_path[2] - s.reference_path[1];
      EXPECT_NEAR(dot(a, b), 0.0, 1e-9);
      const auto it = std::find_if(s.obstacles.begin(), s.obstacles.end(), [](const ObstacleSpec& o) { return o.name == "building"; });
      ASSERT_NE(it, s.obstacles.end());
      EXPECT_GE(segment_box_entry(s.robot.start.p, s.robot.goal, it->box), 0.0);
    }
    // hairpin: the divider lies between start and goal; the path turns by 180°.
    p.kind = "hairpin";
    {
      const Scenario s = generate_robust(p, seed);
      const auto it = std::find_if(s.obstacles.begin(), s.obstacles.end(), [](const ObstacleSpec& o) { return o.name == "divider"; });
      ASSERT_NE(it, s.obstacles.end());
      EXPECT_GE(segment_box_entry(s.robot.start.p, s.robot.goal, it->box), 0.0);
      const auto& q = s.reference_path;
      const Vec2 first = q[1] - q[0], last = q[q.size() - 1] - q[q.size() - 2];
      EXPECT_LT(dot(first, last) / (norm(first) * norm(last)), -0.999);
    }
    // facing_block: reversing allowed, the bay's end wall 0.4–1.0 m ahead of the robot's front.
    p.kind = "facing_block";
    {
      const Scenario s = generate_robust(p, seed);
      EXPECT_LT(s.robot.min_speed, 0.0);
      const auto it = std::find_if(s.obstacles.begin(), s.obstacles.end(), [](const ObstacleSpec& o) { return o.name == "bay-end"; });
      ASSERT_NE(it, s.obstacles.end());
      const double ahead = (it->box.c.x - 0.5 * it->box.size.y) - 0.5 * s.robot.length;
      EXPECT_GE(ahead, 0.4 - 1e-9);
      EXPECT_LE(ahead, 1.0 + 1e-9);
      EXPECT_NEAR(std::abs(s.robot.start.theta), 0.0, 1e-12);
    }
    // narrow_view: a 40–70° sensor.
    p.kind = "narrow_view";
    {
      const Scenario s = generate_robust(p, seed);
      EXPECT_GE(s.sensor.fov, 40.0 * kDeg - 1e-12);
      EXPECT_LE(s.sensor.fov, 70.0 * kDeg + 1e-12);
    }
    // long_route: 150–170 m.
    p.kind = "long_route";
    {
      const Scenario s = generate_robust(p, seed);
      const double L = path_length(s.reference_path);
      EXPECT_GE(L, 150.0 - 1e-9);
      EXPECT_LE(L, 170.0 + 1e-9);
      int movers = 0;
      for (const auto& o : s.obstacles) movers += o.motion ? 1 : 0;
      EXPECT_GE(movers, 1);
    }
    // arc: every interior path point lies on one circle through the start tangent to +x.
    p.kind = "arc";
    {
      const Scenario s = generate_robust(p, seed);
      const auto& q = s.reference_path;
      const Vec2 m = q[q.size() / 2];
      // The centre is (0, c) with |m − (0, c)| = |c|: c = (m.x² + m.y²) / (2 m.y).
      const double c = (m.x * m.x + m.y * m.y) / (2.0 * m.y);
      EXPECT_GE(std::abs(c), 12.0 - 1e-6);
      EXPECT_LE(std::abs(c), 30.0 + 1e-6);
      for (const Vec2& v : q) EXPECT_NEAR(distance(v, {0.0, c}), std::abs(c), 1e-6);
    }
  }
}

TEST(RobustGenerator, RoundRobinVariantsFramesAndDeterminism) {
  const RobustParams p;
  const auto& kinds = robust_kinds();
  std::set<std::string> seen_kinds;
  bool rotated = false, west = false, other_rate = false, other_robot = false;
  for (std::uint64_t seed = 1; seed <= 2 * kinds.size(); ++seed) {
    const Scenario s = generate_robust(p, seed);
    EXPECT_EQ(robust_kind_for(p, seed), kinds[(seed - 1) % kinds.size()]);
    seen_kinds.insert(robust_kind_for(p, seed));
    const Vec2 d = s.reference_path[1] - s.reference_path[0];
    const double heading = std::atan2(d.y, d.x);
    if (robust_kind_for(p, seed) == "facing_block") continue;  // its path starts backwards
    if (std::abs(std::abs(heading) - kPi) < 1e-9) west = true;
    else if (std::abs(heading) > 1e-9) rotated = true;
    other_rate = other_rate || s.sim.control_rate != 10.0;
    other_robot = other_robot || s.robot.length != 0.8;
    // Undoing the frame from the start pose restores the unrotated build's geometry (lengths).
    const Scenario b = to_build_frame(s);
    EXPECT_NEAR(path_length(b.reference_path), path_length(s.reference_path), 1e-9);
  }
  EXPECT_EQ(seen_kinds.size(), kinds.size());
  EXPECT_TRUE(rotated);
  EXPECT_TRUE(west);
  EXPECT_TRUE(other_rate);
  EXPECT_TRUE(other_robot);
  EXPECT_EQ(scenario_to_yaml(generate_robust(p, 9)), scenario_to_yaml(generate_robust(p, 9)));
  EXPECT_NE(scenario_to_yaml(generate_robust(p, 9)), scenario_to_yaml(generate_robust(p, 9 + kinds.size())));
  const SceneFamily fam = SceneFamily::named("robust");
  EXPECT_EQ(scenario_to_yaml(fam.generate(9)), scenario_to_yaml(generate_robust(p, 9)));
}

TEST(RobustGenerator, BadParametersAreInputErrors) {
  RobustParams p;
  EXPECT_THROW(p.set("kind", "spiral"), InputError);
  EXPECT_THROW(p.set("gap", "-1"), InputError);
  EXPECT_THROW(p.set("gap", "x"), InputError);
  EXPECT_THROW(p.set("variants", "maybe"), InputError);
  EXPECT_THROW(p.set("length", "30"), InputError);
  p.set("kind", "slalom");
  EXPECT_EQ(robust_kind_for(p, 1), "slalom");
  SceneFamily fam = SceneFamily::named("robust");
  EXPECT_THROW(fam.set("pairs", "2"), InputError);
}

}  // namespace
}  // namespace occnav
