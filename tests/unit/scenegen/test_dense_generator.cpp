// The "dense" family (the paper's obstacle-dense kind, Fig. 3): its guarantees and its layout
// checked on many seeds with the test's own small geometry (axis-aligned boxes, a sampled
// constant-speed blind drive), independently of how the generator places blocks.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "occnav/scenario/loader.hpp"
#include "occnav/scenegen/dense_generator.hpp"
#include "occnav/scenegen/generator.hpp"
#include "occnav/scenegen/scene_family.hpp"

namespace occnav {
namespace {

struct Aabb {
  double x0, x1, y0, y1;
};
Aabb aabb(Vec2 c, Vec2 size) { return {c.x - size.x / 2, c.x + size.x / 2, c.y - size.y / 2, c.y + size.y / 2}; }
bool overlap(const Aabb& a, const Aabb& b) { return a.x0 <= b.x1 && b.x0 <= a.x1 && a.y0 <= b.y1 && b.y0 <= a.y1; }
double point_box_distance(Vec2 p, const Aabb& a) {
  const double dx = std::max({0.0, a.x0 - p.x, p.x - a.x1});
  const double dy = std::max({0.0, a.y0 - p.y, p.y - a.y1});
  return std::hypot(dx, dy);
}
double gap(const Aabb& a, const Aabb& b) {
  const double dx = std::max({0.0, b.x0 - a.x1, a.x0 - b.x1});
  const double dy = std::max({0.0, b.y0 - a.y1, a.y0 - b.y1});
  return std::hypot(dx, dy);
}
bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

// Movers that touch a blind robot driving along y = 0 at constant `v` from x = 0 (1 ms steps);
// each starts when the robot's centre comes within its trigger distance of its box.
int blind_drive_hits(const Scenario& s, double v) {
  int hits = 0;
  for (const ObstacleSpec& o : s.obstacles) {
    if (!o.motion) continue;
    const double dir = o.motion->velocity > 0 ? 1.0 : -1.0;
    bool moving = false;
    double moved = 0.0;
    const double dt = 1e-3;
    for (double t = 0.0; t < s.sim.time_limit; t += dt) {
      const Vec2 robot{v * t, 0.0};
      Aabb box = aabb(o.box.c, o.box.size);
      box.y0 += dir * moved;
      box.y1 += dir * moved;
      if (!moving && point_box_distance(robot, box) <= o.motion->trigger_distance) moving = true;
      if (overlap(aabb(robot, {s.robot.length, s.robot.width}), box)) {
        ++hits;
        break;
      }
      if (moving) moved = std::min(moved + std::abs(o.motion->velocity) * dt, o.motion->travel);
    }
  }
  return hits;
}

// True when some point of the segment a→b (sampled every 5 mm, ends excluded) lies inside a box
// of `boxes`.
bool segment_blocked(Vec2 a, Vec2 b, const std::vector<Aabb>& boxes) {
  const int n = static_cast<int>(distance(a, b) / 5e-3) + 1;
  for (int i = 1; i < n; ++i) {
    const Vec2 p = a + (b - a) * (static_cast<double>(i) / n);
    for (const Aabb& box : boxes)
      if (p.x >= box.x0 && p.x <= box.x1 && p.y >= box.y0 && p.y <= box.y1) return true;
  }
  return false;
}

TEST(DenseGenerator, GuaranteesAndLayoutHoldOverManySeeds) {
  const DenseParams p;  // rows from x = 14 to 34, lane 3–6 m, three pairs, goal at 38 m
  const double hb = 0.75;
  double lane_lo = 1e9, lane_hi = 0.0;
  int movers_total = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Scenario s = generate_dense(p, seed);
    EXPECT_EQ(s.name, "dense-" + std::to_string(seed));
    EXPECT_DOUBLE_EQ(s.robot.goal.x, 38.0);
    EXPECT_EQ(s.robot.length, 0.8);
    EXPECT_EQ(s.robot.width, 0.4);
    EXPECT_EQ(s.robot.v_ref, 1.8);
    EXPECT_NO_THROW(validate_scenario(s));
    EXPECT_NO_THROW(load_scenario_text(scenario_to_yaml(s), "generated.yaml"));
    std::vector<const ObstacleSpec*> occluders, movers, blocks, walls;
    for (const auto& o : s.obstacles) {
      if (starts_with(o.name, "wall-")) {
        walls.push_back(&o);
        continue;
      }
      EXPECT_NEAR(o.box.size.x, 1.5, 1e-12);
      EXPECT_NEAR(o.box.size.y, 1.5, 1e-12);
      if (o.motion) movers.push_back(&o);
      else if (starts_with(o.name, "occluder-")) occluders.push_back(&o);
      else blocks.push_back(&o);
    }
    ASSERT_EQ(occluders.size(), 3u);
    ASSERT_EQ(movers.size(), 3u);
    movers_total += 3;
    // The street's walls run past both ends of the route, one on each side, outside every block.
    ASSERT_EQ(walls.size(), 2u);
    for (const ObstacleSpec* w : walls) {
      const Aabb a = aabb(w->box.c, w->box.size);
      EXPECT_LE(a.x0, -3.0 + 1e-9);
      EXPECT_GE(a.x1, 41.0 - 1e-9);
      for (const ObstacleSpec* b : blocks) EXPECT_GE(std::abs(w->box.c.y) - 0.25, std::abs(b->box.c.y) + hb + 0.5 - 1e-9);
    }
    EXPECT_LT(walls[0]->box.c.y * walls[1]->box.c.y, 0.0);
    // Rows on both sides: the lane is the gap between the nearest row blocks on each side.
    double near_left = 1e9, near_right = 1e9;
    int left = 0, right = 0;
    for (const ObstacleSpec* b : blocks) {
      EXPECT_GE(b->box.c.x - hb, 14.0 - 1e-9) << b->name;
      EXPECT_LE(b->box.c.x + hb, 34.0 + 1e-9) << b->name;
      const double near = std::abs(b->box.c.y) - hb;
      (b->box.c.y > 0 ? near_left : near_right) = std::min(b->box.c.y > 0 ? near_left : near_right, near);
      ++(b->box.c.y > 0 ? left : right);
    }
    EXPECT_GE(left, 5);  // 20 m of rows, two per side (pairs take the inner row's place)
    EXPECT_GE(right, 5);
    // Half the lane: the nearest row block's near edge, 1.5–3 m (+ up to 0.4 m of jitter).
    const double half_lane_est = std::min(near_left, near_right);
    EXPECT_GE(half_lane_est, 1.5 - 1e-9);
    EXPECT_LE(half_lane_est, 3.0 + 0.4 + 1e-9);
    lane_lo = std::min(lane_lo, half_lane_est);
    lane_hi = std::max(lane_hi, half_lane_est);
    const double half_lane_max = half_lane_est + 0.4;
    for (std::size_t k = 0; k < 3; ++k) {
      const ObstacleSpec& occ = *occluders[k];
      const ObstacleSpec& mov = *movers[k];
      // The occluder juts into the lane, 0.7–1.1 m from the route; its mover right behind it.
      EXPECT_GE(std::abs(occ.box.c.y) - hb, 0.7 - 1e-12);
      EXPECT_LE(std::abs(occ.box.c.y) - hb, 1.1 + 1e-12);
      EXPECT_DOUBLE_EQ(mov.box.c.y, occ.box.c.y);
      const double behind = mov.box.c.x - occ.box.c.x - 1.5;
      EXPECT_GE(behind, 0.6 - 1e-12);
      EXPECT_LE(behind, 1.2 + 1e-12);
      // Hidden from the start (the test's own ray test against every other box), crossing the
      // lane toward the other side at 0.6–1.0 m/s after a 2 m trigger, stopping inside it.
      std::vector<Aabb> others;
      for (const auto& o : s.obstacles)
        if (&o != &mov) others.push_back(aabb(o.box.c, o.box.size));
      EXPECT_TRUE(segment_blocked(s.robot.start.p, mov.box.c, others)) << mov.name;
      EXPECT_LT(mov.motion->velocity * mov.box.c.y, 0.0);
      EXPECT_GE(std::abs(mov.motion->velocity), 0.6);
      EXPECT_LE(std::abs(mov.motion->velocity), 1.0);
      EXPECT_DOUBLE_EQ(mov.motion->trigger_distance, 2.0);
      const double stop_leading_edge = mov.motion->travel - (std::abs(mov.box.c.y) - hb);  // beyond y = 0
      EXPECT_GT(stop_leading_edge, 0.0);                     // it crosses the route
      EXPECT_LE(stop_leading_edge, half_lane_max - 0.3 + 1e-9);  // and stops inside the lane
    }
    // Consecutive occluders ≥ 6 m apart.
    for (std::size_t k = 1; k < 3; ++k) EXPECT_GE(occluders[k]->box.c.x - occluders[k - 1]->box.c.x, 6.0 - 1e-9);
    // No two boxes closer than the 0.3 m gap, movers at their start and where they stop included.
    const Scenario stopped = with_movers_stopped(s);
    for (const Scenario* sc : {&s, &stopped})
      for (std::size_t i = 0; i < sc->obstacles.size(); ++i)
        for (std::size_t j = i + 1; j < sc->obstacles.size(); ++j)
          EXPECT_GE(gap(aabb(sc->obstacles[i].box.c, sc->obstacles[i].box.size),
                        aabb(sc->obstacles[j].box.c, sc->obstacles[j].box.size)),
                    0.3 - 1e-9)
              << sc->obstacles[i].name << " / " << sc->obstacles[j].name;
    // Passages: at the start and for a robot that waited for every mover to stop.
    const double band = std::abs(walls[0]->box.c.y) - 0.25;  // inside the walls
    EXPECT_TRUE(passage_exists(s, -1.0, 39.0, -band, band));
    EXPECT_TRUE(passage_exists(stopped, -1.0, 39.0, -band, band));
    // A robot blind to the movers, driving the route at 1.8 m/s (and at 1.0 m/s), meets and is
    // hit by every mover: each starts 1.7–1.9 m before it and reaches y = 0.2 within 0.5–1.5 s.
    EXPECT_EQ(blind_drive_hits(s, 1.8), 3);
    EXPECT_EQ(blind_drive_hits(s, 1.0), 3);
  }
  // The drawn lane widths span the range (half-widths 1.5–3 m, rows jittered by up to 0.4 m).
  EXPECT_LT(lane_lo, 1.9);
  EXPECT_GT(lane_hi, 2.6);
  EXPECT_EQ(movers_total, 90);
}

TEST(DenseGenerator, WithMoversStoppedMovesEachMoverByItsTravel) {
  const Scenario s = generate_dense(DenseParams{}, 3);
  const Scenario t = with_movers_stopped(s);
  ASSERT_EQ(s.obstacles.size(), t.obstacles.size());
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const ObstacleSpec& a = s.obstacles[i];
    const ObstacleSpec& b = t.obstacles[i];
    EXPECT_FALSE(b.motion.has_value());
    const double moved = a.motion ? std::copysign(a.motion->travel, a.motion->velocity) : 0.0;
    EXPECT_DOUBLE_EQ(b.box.c.y, a.box.c.y + moved);
    EXPECT_DOUBLE_EQ(b.box.c.x, a.box.c.x);
  }
}

TEST(DenseGenerator, DeterministicPerSeedAndFamilyDispatch) {
  const DenseParams p;
  EXPECT_EQ(scenario_to_yaml(generate_dense(p, 5)), scenario_to_yaml(generate_dense(p, 5)));
  EXPECT_NE(scenario_to_yaml(generate_dense(p, 5)), scenario_to_yaml(generate_dense(p, 6)));
  SceneFamily dense = SceneFamily::named("dense");
  EXPECT_EQ(scenario_to_yaml(dense.generate(5)), scenario_to_yaml(generate_dense(p, 5)));
  dense.set("pairs", "1");
  DenseParams one;
  one.pairs = 1;
  EXPECT_EQ(scenario_to_yaml(dense.generate(5)), scenario_to_yaml(generate_dense(one, 5)));
  EXPECT_THAT(SceneFamily::names(), ::testing::Contains("dense"));
}

TEST(DenseGenerator, ParameterErrorsNameKeyAndValue) {
  DenseParams p;
  try {
    p.set("lane", "4", "suite.yaml:4:9");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("suite.yaml:4:9"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("unknown generator parameter 'lane'"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("lane_min"));
  }
  try {
    p.set("row_missing", "1.5", "suite.yaml:5:9");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("'row_missing': value 1.5 out of range"));
  }
  EXPECT_THROW(p.set("pairs", "2.5"), InputError);
  EXPECT_THROW(p.set("outer_rows", "maybe"), InputError);
  EXPECT_THROW(p.set("lane_max", "nan"), InputError);
  DenseParams q;
  q.pairs = 5;  // 5 pairs 6 m apart do not fit in 20 m of rows
  EXPECT_THROW(q.validate(), InputError);
  EXPECT_THROW(generate_dense(q, 1), InputError);
  DenseParams r;
  r.lane_min = 5.0;
  r.lane_max = 4.0;
  EXPECT_THROW(r.validate(), InputError);
  DenseParams t;
  t.lane_min = 2.0;  // an occluder 1.1 m from the route would stand in the opposite row
  EXPECT_THROW(t.validate(), InputError);
}

}  // namespace
}  // namespace occnav
