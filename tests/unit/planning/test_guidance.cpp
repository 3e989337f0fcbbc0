// Visibility-PRM guidance: finds the gap in a wall, stays clear of the inflated obstacles, is a
// pure function of its seed, and falls back to the straight line when the goal is enclosed.
#include <gtest/gtest.h>

#include <cmath>

#include "occnav/core/rng.hpp"
#include "occnav/planning/guidance.hpp"
#include "support/scene_builder.hpp"

namespace occnav {
namespace {

VisibleObstacle block(int id, Vec2 c) { return test::visible_block(id, c); }

struct Scene {
  RobotSpec robot;
  Observation obs;
  Scene() {
    obs.pose = Pose{{0.0, 0.0}, 0.0};
    obs.goal = {12.0, 0.0};
    obs.v_ref = 1.8;
    obs.seed = 42;
    obs.robot = &robot;
    obs.sensor.range = 12.0;
  }
};

// A wall of 1.5 m blocks at x = 6 from y = −9 to 9 with a gap around y = 3 (blocks at y = 1.5,
// 3, 4.5 removed): inflated circles of neighbours at y = 0 and 6 leave ≈ 2.8 m free.
void add_wall_with_gap(Observation& obs) {
  int id = 0;
  for (int k = -6; k <= 6; ++k) {
    if (k >= 1 && k <= 3) continue;
    obs.obstacles.push_back(block(id++, {6.0, 1.5 * k}));
  }
}

void expect_path_free(const GuidancePlanner& g) {
  const auto& path = g.path();
  for (std::size_t k = 1; k < path.size(); ++k)
    for (const Circle& c : g.inflated())
      EXPECT_FALSE(segment_hits_circle(path[k - 1], path[k], c))
          << "segment " << k << " (" << path[k].x << ", " << path[k].y << ") hits (" << c.c.x << ", " << c.c.y << ")";
}

TEST(Guidance, FindsGapInWall) {
  Scene s;
  add_wall_with_gap(s.obs);
  GuidancePlanner g;
  const GuidanceResult res = g.plan(s.obs, derive_seed(s.obs.seed, 0));
  ASSERT_EQ(res.status, GuidanceStatus::kRoadmap);
  EXPECT_FALSE(res.fallback);
  ASSERT_GE(g.path().size(), 3u);
  EXPECT_EQ(g.path().front(), s.obs.pose.p);
  EXPECT_EQ(g.path().back(), s.obs.goal);
  // Inflation = block bounding radius + robot bounding radius + margin.
  EXPECT_NEAR(g.inflated()[0].r, 0.75 * std::sqrt(2.0) + s.robot.bounding_radius() + 0.1, 1e-12);
  expect_path_free(g);
  // The path crosses x = 6 inside the gap.
  bool crossed = false;
  for (std::size_t k = 1; k < g.path().size(); ++k) {
    const Vec2 a = g.path()[k - 1], b = g.path()[k];
    if ((a.x - 6.0) * (b.x - 6.0) <= 0.0 && a.x != b.x) {
      const double y = a.y + (b.y - a.y) * (6.0 - a.x) / (b.x - a.x);
      EXPECT_GT(y, 1.6);
      EXPECT_LT(y, 4.4);
      crossed = true;
    }
  }
  EXPECT_TRUE(crossed);
  // The guidance point is v_ref·T_h = 10.8 m along the path, which is longer than the line.
  EXPECT_GT(res.path_length, 12.0);
  const Vec2 expected = GuidancePlanner::point_at_arc_length(g.path(), 10.8);
  EXPECT_NEAR(distance(res.point, expected), 0.0, 1e-12);
  EXPECT_GE(res.guards, 2);  // start and goal at least
  EXPECT_GE(res.connectors, 1);
}

TEST(Guidance, DeterministicForSeed) {
  Scene s;
  add_wall_with_gap(s.obs);
  GuidancePlanner a, b;
  const std::uint64_t seed = derive_seed(s.obs.seed, 17);
  const GuidanceResult ra = a.plan(s.obs, seed);
  // A reused planner (warm workspace, other call in between) gives the same answer.
  b.plan(s.obs, derive_seed(s.obs.seed, 3));
  const GuidanceResult rb = b.plan(s.obs, seed);
  EXPECT_EQ(ra.point, rb.point);
  EXPECT_EQ(ra.path_length, rb.path_length);
  ASSERT_EQ(a.path().size(), b.path().size());
  for (std::size_t k = 0; k < a.path().size(); ++k) EXPECT_EQ(a.path()[k], b.path()[k]);
}

TEST(Guidance, SucceedsAcrossSeeds) {
  Scene s;
  add_wall_with_gap(s.obs);
  GuidancePlanner g;
  int found = 0;
  for (int step = 0; step < 20; ++step) {
    const GuidanceResult res = g.plan(s.obs, derive_seed(s.obs.seed, static_cast<std::uint64_t>(step)));
    if (res.fallback) continue;
    ++found;
    expect_path_free(g);
  }
  EXPECT_GE(found, 19);
}

TEST(Guidance, PrefersTheShorterGapAcrossSeeds) {
  // Two gaps: near y = 3 (path ≈ 12.4 m) and y = −4.5 (path ≈ 13.5 m). Useful-cycle connectors
  // let Dijkstra choose the shorter one whichever gap the sampler connects first.
  Scene s;
  int id = 0;
  for (int k = -6; k <= 6; ++k) {
    if ((k >= 1 && k <= 3) || (k >= -4 && k <= -2)) continue;
    s.obs.obstacles.push_back(block(id++, {6.0, 1.5 * k}));
  }
  GuidancePlanner g;
  int near_gap = 0, found = 0;
  for (int step = 0; step < 20; ++step) {
    const GuidanceResult res = g.plan(s.obs, derive_seed(s.obs.seed, static_cast<std::uint64_t>(step)));
    if (res.fallback) continue;
    ++found;
    expect_path_free(g);
    near_gap += res.point.y > 0.0 ? 1 : 0;
  }
  EXPECT_GE(found, 19);
  EXPECT_GE(near_gap, 17);
}

TEST(Guidance, DirectWhenGoalVisible) {
  Scene s;
  GuidancePlanner g;
  GuidanceResult res = g.plan(s.obs, 1);
  EXPECT_EQ(res.status, GuidanceStatus::kDirect);
  EXPECT_NEAR(res.point.x, 10.8, 1e-12);
  EXPECT_NEAR(res.point.y, 0.0, 1e-12);
  // Clamped to a near goal.
  s.obs.goal = {3.0, 4.0};
  res = g.plan(s.obs, 1);
  EXPECT_EQ(res.point, s.obs.goal);
  EXPECT_NEAR(res.path_length, 5.0, 1e-12);
}

TEST(Guidance, FallbackWhenGoalEnclosed) {
  Scene s;
  // A ring of twelve blocks of radius 3 m around the goal: inflated circles overlap.
  for (int k = 0; k < 12; ++k)
    s.obs.obstacles.push_back(block(k, s.obs.goal + unit(2.0 * kPi * k / 12.0) * 3.0));
  GuidancePlanner g;
  const GuidanceResult res = g.plan(s.obs, 5);
  EXPECT_EQ(res.status, GuidanceStatus::kFallback);
  EXPECT_TRUE(res.fallback);
  ASSERT_EQ(g.path().size(), 2u);
  EXPECT_NEAR(res.point.x, 10.8, 1e-12);  // on the straight line to the goal
  EXPECT_NEAR(res.point.y, 0.0, 1e-12);
}

TEST(Guidance, FallbackWhenGoalInsideObstacle) {
  Scene s;
  s.obs.obstacles.push_back(block(0, {12.3, 0.0}));
  GuidancePlanner g;
  EXPECT_EQ(g.plan(s.obs, 5).status, GuidanceStatus::kFallback);
}

TEST(Guidance, LeavesAnInflatedCircleThatContainsTheRobot) {
  Scene s;
  add_wall_with_gap(s.obs);
  s.obs.obstacles.push_back(block(100, {0.3, -1.2}));  // inflated circle contains the start
  GuidancePlanner g;
  const GuidanceResult res = g.plan(s.obs, derive_seed(s.obs.seed, 1));
  EXPECT_FALSE(res.fallback);
}

TEST(Guidance, PointAtArcLength) {
  const std::vector<Vec2> line{{0, 0}, {3, 0}, {3, 4}};
  EXPECT_EQ(GuidancePlanner::point_at_arc_length(line, -1.0), (Vec2{0, 0}));
  EXPECT_EQ(GuidancePlanner::point_at_arc_length(line, 1.5), (Vec2{1.5, 0}));
  EXPECT_EQ(GuidancePlanner::point_at_arc_length(line, 5.0), (Vec2{3, 2}));
  EXPECT_EQ(GuidancePlanner::point_at_arc_length(line, 50.0), (Vec2{3, 4}));
}

}  // namespace
}  // namespace occnav
