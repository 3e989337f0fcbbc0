// Hiding room along tangent lines (hiding_room.hpp) against dense sampling of the same geometry.
#include <gtest/gtest.h>

#include <cmath>

#include "occnav/planning/hiding_room.hpp"
#include "occnav/planning/risk_regions.hpp"

namespace occnav {
namespace {

VisibleObstacle square(int id, Vec2 c, double edge) {
  VisibleObstacle o;
  o.id = id;
  o.box = {c, {edge, edge}, 0.0};
  o.bound = o.box.bounding_circle();
  return o;
}

// First distance along the ray from `apex` through `corner` (from the corner on, step 1e-4 m)
// whose point is `r_in` from every box; or where the ray is first inside a box (as −distance).
double sampled_first_room(Vec2 apex, Vec2 corner, const std::vector<VisibleObstacle>& obs, double r_in,
                          double until) {
  const Vec2 dir = (corner - apex) * (1.0 / norm(corner - apex));
  for (double a = norm(corner - apex) + 1e-4; a < until; a += 1e-4) {
    const Vec2 q = apex + dir * a;
    double c = 1e9;
    for (const VisibleObstacle& o : obs) {
      if (o.box.contains(q)) return -a;  // (the ray only grazes its own box at the corner)
      c = std::min(c, o.box.distance_to(q));
    }
    if (c >= r_in) return a;
  }
  return -until;
}

TEST(HidingRoom, FirstPointBehindALoneOccluderMatchesSampling) {
  const Pose robot{{0.0, 0.0}, 0.0};
  Observation o;
  o.pose = robot;
  o.obstacles = {square(0, {5.0, 1.5}, 1.5)};
  OccludedRegion reg = make_occluded_region(robot, o.obstacles[0].bound, 0, 0);
  set_shadow_rays(o, reg);
  // The shadow's edges from the origin: the corners (4.25, 2.25) (largest bearing, line 1) and
  // (5.75, 0.75) (smallest, line 2).
  const Vec2 corner[2] = {{4.25, 2.25}, {5.75, 0.75}};
  const double r_in = o.obstacles[0].bound.r / std::sqrt(2.0);  // 0.75: the occluder's inscribed radius
  EXPECT_NEAR(r_in, 0.75, 1e-12);
  for (int j = 0; j < 2; ++j) {
    EXPECT_NEAR(reg.room_start[j], norm(corner[j]), 1e-12);
    EXPECT_NEAR(reg.room_dir[j].x, corner[j].x / norm(corner[j]), 1e-12);
    EXPECT_NEAR(reg.room_dir[j].y, corner[j].y / norm(corner[j]), 1e-12);
    const double from = reg.room_start[j];
    const double stop = hiding_line_stop(reg, j, o.obstacles, from, 30.0);
    EXPECT_EQ(stop, 30.0);  // the edge ray only touches the occluder at its corner
    const double a = next_hiding_point(reg, j, o.obstacles, r_in, from, stop);
    const double want = sampled_first_room(robot.p, corner[j], o.obstacles, r_in, 30.0);
    ASSERT_GT(want, 0.0);
    // Never before the first point with room; at most one search step after it.
    EXPECT_GE(a, want - 1e-4);
    EXPECT_LE(a, want + kHidingStep + 1e-4);
    // The paper's tangent point (on the bounding circle) has no room: a hidden centre there
    // would overlap the occluder.
    EXPECT_LT(hiding_clearance(o.obstacles, reg.tangent_point[j]), r_in);
  }
}

TEST(HidingRoom, NarrowGapBeforeTheNextBlockHasNoRoom) {
  const Pose robot{{0.0, 0.0}, 0.0};
  // A block 0.1 m behind the occluder, across its lower shadow edge (line 2, through (5.75, 0.75)).
  Observation o;
  o.pose = robot;
  o.sensor.range = 12.0;
  o.obstacles = {square(0, {5.0, 1.5}, 1.5), square(1, {6.6, 1.2}, 1.5)};
  OccludedRegion reg = make_occluded_region(robot, o.obstacles[0].bound, 0, 0);
  set_shadow_rays(o, reg);
  const int j = 1;
  const double stop = hiding_line_stop(reg, j, o.obstacles, reg.room_start[j], 30.0);
  const double sampled = sampled_first_room(robot.p, {5.75, 0.75}, o.obstacles, 0.75, 30.0);
  ASSERT_LT(sampled, 0.0);              // sampling: the ray enters the block first
  EXPECT_NEAR(stop, -sampled, 2e-4);    // where it enters
  EXPECT_EQ(next_hiding_point(reg, j, o.obstacles, 0.75, reg.room_start[j], stop), -1.0);

  // keep_regions_with_room: line 2 has no room; line 1 (above the occluder, open) has, so the
  // region stays with room_first[1] = −1.
  RiskRegionParams p;
  p.hiding_room = true;
  p.regions = 2;
  std::vector<OccludedRegion> regs = {make_occluded_region(robot, o.obstacles[0].bound, 0, 0)};
  keep_regions_with_room(o, p, regs);
  ASSERT_EQ(regs.size(), 1u);
  EXPECT_EQ(regs[0].room_first[1], -1.0);
  EXPECT_GT(regs[0].room_first[0], regs[0].room_start[0]);
}

TEST(HidingRoom, RegionsWithoutRoomGiveWayToTheNextCandidate) {
  const Pose robot{{0.0, 0.0}, 0.0};
  // Occluder A boxed in: blocks tight around it on every side along both tangent lines (gaps of
  // 0.1 m), then a far occluder B in the open.
  std::vector<VisibleObstacle> obs = {square(0, {5.0, 0.0}, 1.5), square(1, {6.6, 0.9}, 1.5),
                                      square(2, {6.6, -0.9}, 1.5), square(3, {5.0, 9.0}, 1.5)};
  Observation o;
  o.pose = robot;
  o.sensor.range = 12.0;
  o.sensor.fov = 2.0 * kPi;
  o.obstacles = obs;
  std::vector<OccludedRegion> regs;
  select_occluded_regions(o, 32, regs);
  ASSERT_GE(regs.size(), 2u);
  ASSERT_EQ(regs[0].obstacle_id, 0);  // A is the nearest
  RiskRegionParams p;
  p.hiding_room = true;
  p.regions = 1;
  keep_regions_with_room(o, p, regs);
  ASSERT_EQ(regs.size(), 1u);
  EXPECT_NE(regs[0].obstacle_id, 0);
  // Its circles start where the room is, not at the tangent point.
  std::vector<RiskCircle> circles;
  o.v = 1.0;
  compute_risk_regions(o, regs, 1.0, p, circles);
  ASSERT_FALSE(circles.empty());
  for (const RiskCircle& c : circles)
    EXPECT_GE(hiding_clearance(obs, c.circle.c), regs[0].occluder.r / std::sqrt(2.0) - 1e-9);
}

TEST(HidingRoom, CirclePartsBlockByTheirExactDistance) {
  VisibleObstacle pillar;
  pillar.id = 0;
  pillar.box = {{2.0, 0.0}, {1.0, 1.0}, 0.0};
  pillar.bound = {{2.0, 0.0}, 0.5};
  pillar.parts.push_back({pillar.box, 0.5, ObstaclePart::Kind::kCircle});
  // A point on the diagonal of the bounding square: 0.7071 − 0.5 from the circle, 0 from the box.
  const Vec2 q{2.5, 0.5};
  EXPECT_NEAR(hiding_clearance({pillar}, q), std::hypot(0.5, 0.5) - 0.5, 1e-12);
  // A polygon part is not a blocker.
  pillar.parts[0].kind = ObstaclePart::Kind::kPolygon;
  EXPECT_TRUE(std::isinf(hiding_clearance({pillar}, q)));
}

}  // namespace
}  // namespace occnav
