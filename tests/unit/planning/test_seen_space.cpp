// Seen space and blind hiding points (seen_space.hpp), and their risk circles
// (compute_blind_risk_regions), against geometry worked out by hand and brute-force scans.
#include <algorithm>
#include <gtest/gtest.h>

#include <cmath>

#include "occnav/planning/hiding_room.hpp"
#include "occnav/planning/risk_regions.hpp"
#include "occnav/planning/seen_space.hpp"
#include "support/scene_builder.hpp"

namespace occnav {
namespace {

VisibleObstacle square(int id, Vec2 c, double edge) { return test::visible_box(id, OrientedBox{c, {edge, edge}, 0.0}); }

Observation view(Vec2 p, double theta, double range, double fov_deg) {
  Observation o;
  o.pose = {p, theta};
  o.sensor.range = range;
  o.sensor.fov = fov_deg * kPi / 180.0;
  return o;
}

TEST(SeenSpace, TheFirstLookIsAllAroundThenOnlyTheViewCone) {
  SeenSpace s;
  s.update(view({0.0, 0.0}, 0.0, 5.0, 90.0));
  // All around within the 5 m range, none beyond it.
  EXPECT_TRUE(s.seen({-3.1, 0.1}));
  EXPECT_TRUE(s.seen({0.1, -4.1}));
  EXPECT_TRUE(s.seen({3.1, 3.1}));  // 4.4 m away
  EXPECT_FALSE(s.seen({5.6, 0.1}));
  EXPECT_FALSE(s.seen({-4.1, -4.1}));  // 5.8 m away
  // 30 m on, the 90° cone only: 44° off the heading is seen, 90° is not.
  s.update(view({30.0, 0.0}, 0.0, 5.0, 90.0));
  EXPECT_TRUE(s.seen({33.1, 2.9}));
  EXPECT_FALSE(s.seen({30.1, 3.4}));
  EXPECT_FALSE(s.seen({27.1, 0.1}));
  EXPECT_TRUE(s.seen({34.6, 0.1}));
  s.clear();
  EXPECT_EQ(s.seen_count(), 0u);
  EXPECT_FALSE(s.seen({0.1, 0.1}));
}

TEST(SeenSpace, AnObstacleStopsTheRaysAndItsShadowIsNotSeen) {
  SeenSpace s;
  Observation o = view({0.0, 0.0}, 0.0, 8.0, 90.0);  // the first look is all around
  o.obstacles = {square(0, {3.0, 0.0}, 1.0)};  // x ∈ [2.5, 3.5], y ∈ [−0.5, 0.5]
  s.update(o);
  EXPECT_TRUE(s.seen({1.75, 0.25}));   // in front of the box
  EXPECT_FALSE(s.seen({5.25, 0.25}));  // behind it: the ray to (5.25, 0.25) crosses the box
  EXPECT_FALSE(s.seen({7.25, -0.25}));
  // Beside the shadow: the ray to (5.25, 2.25) passes the box at y = 1.07 (x = 2.5) .. 1.5.
  EXPECT_TRUE(s.seen({5.25, 2.25}));
}

TEST(SeenSpace, AFullViewHasNoBlindPoints) {
  SeenSpace s;
  Observation o = view({0.0, 0.0}, 0.0, 8.0, 360.0);
  o.obstacles = {square(0, {3.0, 1.5}, 1.5)};
  s.update(o);
  std::vector<BlindPoint> pts;
  s.blind_points(o, pts);
  EXPECT_TRUE(pts.empty());
}

// The blind points against a brute-force scan of the same rules over every cell near the robot.
TEST(SeenSpace, BlindPointsAreTheNearestHiddenFrontierCellsOutOfView) {
  SeenSpaceParams sp;
  sp.points = 2;
  SeenSpace s(sp);
  // The robot looks all around at the origin: a 1.5 m block 3 m ahead and 2 m to the right
  // hides the space behind it. Then it drives to x = 3.5, y = 0.5 with a 60° view: the block and
  // its shadow are beside it, out of view, never seen.
  const std::vector<VisibleObstacle> blocks = {square(0, {3.0, -2.0}, 1.5)};
  Observation o0 = view({0.0, 0.0}, 0.0, 10.0, 60.0);
  o0.obstacles = blocks;
  s.update(o0);
  Observation o = view({3.5, 0.5}, 0.0, 10.0, 60.0);
  o.obstacles = blocks;
  s.update(o);
  std::vector<BlindPoint> pts;
  s.blind_points(o, pts);
  ASSERT_EQ(pts.size(), 2u);

  // Brute force: cell centres with the rules written out again.
  const double cell = sp.cell, r_in = 0.75;
  struct Cand {
    Vec2 p;
    double d;
  };
  std::vector<Cand> want;
  for (int iy = -40; iy < 40; ++iy)
    for (int ix = -40; ix < 40; ++ix) {
      const Vec2 c{(ix + 0.5) * cell, (iy + 0.5) * cell};
      if (s.seen(c)) continue;
      const bool frontier = s.seen(c + Vec2{cell, 0.0}) || s.seen(c - Vec2{cell, 0.0}) ||
                            s.seen(c + Vec2{0.0, cell}) || s.seen(c - Vec2{0.0, cell});
      if (!frontier) continue;
      const Vec2 rel = c - o.pose.p;
      const double d = norm(rel);
      if (d > sp.reach || rel.x < 0.0) continue;
      if (std::abs(std::atan2(rel.y, rel.x)) <= o.sensor.fov / 2 && d <= o.sensor.range) continue;
      const double clear = blocks[0].box.distance_to(c);
      if (clear < r_in || clear > r_in + sp.hide_distance * 2.0 * r_in) continue;
      // In the block's shadow seen from the origin: the segment from the origin crosses the box.
      double t0 = 0.0, t1 = 0.0;
      if (!line_box_interval({0.0, 0.0}, c, blocks[0].box, t0, t1) || t1 <= 0.0 || t0 >= 1.0) continue;
      want.push_back({c, d});
    }
  ASSERT_FALSE(want.empty());
  std::sort(want.begin(), want.end(), [](const Cand& a, const Cand& b) { return a.d < b.d; });
  EXPECT_NEAR(pts[0].p.x, want[0].p.x, 1e-9);
  EXPECT_NEAR(pts[0].p.y, want[0].p.y, 1e-9);
  EXPECT_NEAR(pts[0].distance, want[0].d, 1e-9);
  // The second: the nearest at least one hidden-obstacle width (1.5 m) from the first.
  const Cand* second = nullptr;
  for (const Cand& c : want)
    if (distance(c.p, pts[0].p) >= 2.0 * r_in) {
      second = &c;
      break;
    }
  ASSERT_NE(second, nullptr);
  EXPECT_NEAR(pts[1].p.x, second->p.x, 1e-9);
  EXPECT_NEAR(pts[1].p.y, second->p.y, 1e-9);
  // Both behind the block as seen from the start, to the right of the robot and out of its view.
  for (const BlindPoint& b : pts) {
    EXPECT_LT(b.p.y, -1.25 + 1e-9);
    EXPECT_GT(std::abs(std::atan2(b.p.y - 0.5, b.p.x - 3.5)), kPi / 6);
  }
}

TEST(SeenSpace, ARememberedBlockOutOfViewIsABlindPointButAWallIsNot) {
  SeenSpace s;
  Observation o = view({0.0, 0.0}, 0.0, 10.0, 60.0);
  VisibleObstacle block = square(3, {1.0, 3.0}, 1.5);  // 71.6° off the heading: out of view
  block.remembered = true;
  VisibleObstacle wall = square(4, {2.0, -6.0}, 1.0);
  wall.box.size = {12.0, 0.5};  // bounding radius 6.0 > twice the default 1.06
  wall.bound = wall.box.bounding_circle();
  wall.remembered = true;
  VisibleObstacle ahead = square(5, {6.0, 0.0}, 1.5);  // remembered but in the view cone
  ahead.remembered = true;
  o.obstacles = {block, wall, ahead};
  s.update(o);
  std::vector<BlindPoint> all, pts;
  s.blind_points(o, all);
  // (The shadows of the three, seen all around at the first look, give frontier points too.)
  for (const BlindPoint& b : all)
    if (b.key >= kRememberedKey) pts.push_back(b);
  ASSERT_EQ(pts.size(), 1u);
  EXPECT_EQ(pts[0].key, kRememberedKey + 3);
  EXPECT_NEAR(pts[0].p.x, 1.0, 1e-12);
  EXPECT_NEAR(pts[0].p.y, 3.0, 1e-12);
  EXPECT_NEAR(pts[0].radius, block.bound.r, 1e-12);
}

// A 3.6 m × 0.3 m board has a bounding radius (1.81 m) under twice the default 1.5 m block's
// (2.12 m), so by radius alone it may be a mover; with mover_sides its longer side (3.6 m >
// 1.25 × 1.5 m) rules it out, and a 1.8 m square (1.8 ≤ 1.875) still counts.
TEST(SeenSpace, MoverSidesRuleOutABoardButNotASquare) {
  VisibleObstacle board = square(3, {1.0, 3.0}, 1.0);  // 71.6° off the heading: out of view
  board.box.size = {3.6, 0.3};
  board.bound = board.box.bounding_circle();
  board.remembered = true;
  VisibleObstacle big = square(4, {1.0, -3.0}, 1.8);
  big.remembered = true;
  for (bool sides : {false, true}) {
    SeenSpaceParams sp;
    sp.mover_sides = sides;
    SeenSpace s(sp);
    Observation o = view({0.0, 0.0}, 0.0, 10.0, 60.0);
    o.obstacles = {board, big};
    s.update(o);
    std::vector<BlindPoint> all;
    s.blind_points(o, all);
    std::vector<std::int64_t> keys;
    for (const BlindPoint& b : all)
      if (b.key >= kRememberedKey) keys.push_back(b.key - kRememberedKey);
    std::sort(keys.begin(), keys.end());
    if (sides) EXPECT_EQ(keys, (std::vector<std::int64_t>{4}));
    else EXPECT_EQ(keys, (std::vector<std::int64_t>{3, 4}));
  }
}

TEST(BlindRisk, CirclesFollowTheModelWithTheHiddenObstaclesRadius) {
  RobotSpec robot;  // 0.8 m × 0.4 m: bounding radius 0.4472 m
  Observation o = view({0.0, 0.0}, 0.0, 10.0, 60.0);
  o.robot = &robot;
  o.v = 1.2;
  const std::vector<BlindPoint> pts = {{{2.0, 3.0}, std::hypot(2.0, 3.0), 7, 0.0}};
  const double r_h = std::hypot(1.5, 1.5) / 2;  // the default 1.5 m obstacle
  RiskRegionParams p;
  p.braking = true;
  p.braking_delay = 0.1;
  p.braking_decel = 4.0;
  std::vector<RiskCircle> out;
  compute_blind_risk_regions(o, pts, 1.0, p, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].region, -1);
  EXPECT_EQ(out[0].blind_key, 7);
  EXPECT_NEAR(out[0].circle.r, r_h + 0.1, 1e-12);  // r_h + v_obs·T
  EXPECT_NEAR(out[0].speed_gain, 1.0 / 4.0 + 0.1, 1e-12);
  EXPECT_NEAR(out[0].speed_gain2, 1.0 / 8.0, 1e-12);
  // Reachable sets: from r_h at v_obs,max, up to eq. (risk_radius) = d/v·v_obs + r_h (v = 1.2).
  p.braking = false;
  p.reachable = true;
  p.blind_reachable = true;
  p.r_max = 100.0;
  out.clear();
  compute_blind_risk_regions(o, pts, 1.0, p, out);
  ASSERT_EQ(out.size(), 1u);
  const double d = std::hypot(2.0, 3.0);
  const double want = std::min(d / (1.2 + p.sigma) + r_h, d - (robot.bounding_radius() + p.containment_clearance));
  EXPECT_NEAR(out[0].circle.r, want, 1e-12);
  EXPECT_TRUE(out[0].shrunk);  // the containment rule binds: 3.05 m > 3.61 − 0.65 m
  EXPECT_NEAR(out[0].r_start, r_h, 1e-12);
  EXPECT_NEAR(out[0].growth, 1.0, 1e-12);
  // The reaction bound stops the growth at r_h + v_obs·T_r.
  p.blind_reaction_time = 0.5;
  out.clear();
  compute_blind_risk_regions(o, pts, 1.0, p, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].circle.r, r_h + 0.5, 1e-12);
  EXPECT_TRUE(out[0].reaction_bounded);
  // A remembered obstacle carries its own radius and is not reaction-bounded (out of view it is
  // not seen when it starts): eq. (risk_radius) 5/1.2 + 0.4 = 4.57 m, shrunk to 5 − 0.65 m. A
  // point at the robot leaves no circle.
  const std::vector<BlindPoint> more = {{{0.5, 0.2}, 0.54, 8, 0.0}, {{5.0, 0.0}, 5.0, kRememberedKey + 2, 0.4}};
  out.clear();
  compute_blind_risk_regions(o, more, 1.0, p, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].blind_key, kRememberedKey + 2);
  EXPECT_NEAR(out[0].r_start, 0.4, 1e-12);
  EXPECT_NEAR(out[0].circle.r, 5.0 - (robot.bounding_radius() + p.containment_clearance), 1e-12);
  EXPECT_FALSE(out[0].reaction_bounded);
  EXPECT_NEAR(out[0].growth, 1.0, 1e-12);
  // Even under the braking model a remembered obstacle is a reachable set; a frontier point is not.
  p.braking = true;
  p.blind_reachable = false;
  out.clear();
  compute_blind_risk_regions(o, {pts[0], more[1]}, 1.0, p, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_GT(out[0].speed_gain, 0.0);
  EXPECT_EQ(out[0].growth, 0.0);
  EXPECT_EQ(out[1].speed_gain, 0.0);
  EXPECT_NEAR(out[1].growth, 1.0, 1e-12);
}

}  // namespace
}  // namespace occnav
