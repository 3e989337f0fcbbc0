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

// First distance along line j (from `from`, step 1e-4 m) whose point is `r_in` from every box;
// or where the line is first inside a box other than `skip` (returned as −(distance)).
double sampled_first_room(const OccludedRegion& reg, int j, const std::vector<VisibleObstacle>& obs, double r_in,
                          double from, double until) {
  for (double a = from; a < until; a += 1e-4) {
    const Vec2 q = reg.apex + reg.direction[j] * a;
    double c = 1e9;
    for (const VisibleObstacle& o : obs) {
      if (o.box.contains(q)) return -a;
      c = std::min(c, o.box.distance_to(q));
    }
    if (c >= r_in) return a;
  }
  return -until;
}

TEST(HidingRoom, FirstPointBehindALoneOccluderMatchesSampling) {
  const Pose robot{{0.0, 0.0}, 0.0};
  const std::vector<VisibleObstacle> obs = {square(0, {5.0, 1.5}, 1.5)};
  const OccludedRegion reg = make_occluded_region(robot, obs[0].bound, 0, 0);
  const double r_in = obs[0].bound.r / std::sqrt(2.0);  // 0.75: the occluder's inscribed radius
  EXPECT_NEAR(r_in, 0.75, 1e-12);
  for (int j = 0; j < 2; ++j) {
    const double L = reg.lines.length;
    const double stop = hiding_line_stop(reg, j, obs, L, 30.0);
    EXPECT_EQ(stop, 30.0);  // the tangent line never enters the occluder
    const double a = next_hiding_point(reg, j, obs, r_in, L, stop);
    const double want = sampled_first_room(reg, j, obs, r_in, L, 30.0);
    ASSERT_GT(want, 0.0);
    // Never before the first point with room; at most one search step after it.
    EXPECT_GE(a, want - 1e-4);
    EXPECT_LE(a, want + kHidingStep + 1e-4);
    // The paper's tangent point has no room: a hidden centre there overlaps the occluder.
    EXPECT_LT(hiding_clearance(obs, reg.tangent_point[j]), r_in);
    EXPECT_GT(a, L + 0.1);
  }
}

TEST(HidingRoom, NarrowGapBeforeTheNextBlockHasNoRoom) {
  const Pose robot{{0.0, 0.0}, 0.0};
  // A block 0.1 m behind the occluder, across the occluder's lower tangent line (line 2, β − α).
  std::vector<VisibleObstacle> obs = {square(0, {5.0, 1.5}, 1.5), square(1, {6.6, 1.2}, 1.5)};
  const OccludedRegion reg = make_occluded_region(robot, obs[0].bound, 0, 0);
  const int j = 1;
  const double L = reg.lines.length;
  const double stop = hiding_line_stop(reg, j, obs, L, 30.0);
  const double sampled = sampled_first_room(reg, j, obs, 0.75, L, 30.0);
  ASSERT_LT(sampled, 0.0);                  // sampling: the line enters the block first
  EXPECT_NEAR(stop, -sampled, 2e-4);        // where it enters
  EXPECT_EQ(next_hiding_point(reg, j, obs, 0.75, L, stop), -1.0);

  // keep_regions_with_room: with only this region, nothing is kept on line 2; line 1 (above the
  // occluder, open) still has room, so the region stays with room_first[1] = −1.
  Observation o;
  o.pose = robot;
  o.sensor.range = 12.0;
  o.obstacles = obs;
  RiskRegionParams p;
  p.hiding_room = true;
  p.regions = 2;
  std::vector<OccludedRegion> regs = {reg};
  keep_regions_with_room(o, p, regs);
  ASSERT_EQ(regs.size(), 1u);
  EXPECT_EQ(regs[0].room_first[1], -1.0);
  EXPECT_GT(regs[0].room_first[0], L);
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
