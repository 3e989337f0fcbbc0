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

// Every segment of the last path misses every inflated circle, and keeps the inflation (robot
// bounding radius + margin) from every obstacle box, checked by walking each segment in 1 cm steps.
void expect_path_free(const GuidancePlanner& g, const Observation& obs) {
  const auto& path = g.path();
  const double inflate = obs.robot->bounding_radius() + g.params().margin;
  for (std::size_t k = 1; k < path.size(); ++k) {
    for (const Circle& c : g.inflated())
      EXPECT_FALSE(segment_hits_circle(path[k - 1], path[k], c)) << "segment " << k;
    const int n = std::max(1, static_cast<int>(distance(path[k - 1], path[k]) / 0.01));
    for (int i = 0; i <= n; ++i) {
      const Vec2 p = path[k - 1] + (path[k] - path[k - 1]) * (static_cast<double>(i) / n);
      for (const auto& o : obs.obstacles)
        EXPECT_GT(o.box.distance_to(p), inflate - 1e-9) << "segment " << k << " at (" << p.x << ", " << p.y << ")";
    }
  }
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
  expect_path_free(g, s.obs);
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
    expect_path_free(g, s.obs);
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
    expect_path_free(g, s.obs);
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

// A hairpin: the reference path runs east under a 21 m divider (y = 3, x from −5 to 16), turns
// around its end and comes back west above it to the goal (2, 6). The straight robot→goal line
// crosses the divider; following the path, the target is v_ref·T_h = 10.8 m along the first leg.
TEST(Guidance, FollowsAHairpinReferencePathAroundItsDivider) {
  Scene s;
  const std::vector<Vec2> path{{0.0, 0.0}, {18.0, 0.0}, {18.0, 6.0}, {2.0, 6.0}};
  s.obs.reference_path = &path;
  s.obs.goal = path.back();
  VisibleObstacle divider;
  divider.id = 0;
  divider.box = {{5.5, 3.0}, {21.0, 0.3}, 0.0};
  divider.bound = divider.box.bounding_circle();
  s.obs.obstacles.push_back(divider);
  GuidancePlanner g;
  const GuidanceResult res = g.plan(s.obs, derive_seed(s.obs.seed, 0));
  EXPECT_FALSE(res.fallback);
  EXPECT_NEAR(res.point.x, 10.8, 1e-9);
  EXPECT_NEAR(res.point.y, 0.0, 1e-9);
  EXPECT_EQ(g.path().back(), s.obs.goal);
  expect_path_free(g, s.obs);
  // From the far end of the first leg (progress 17 m), the target lies on the return leg.
  s.obs.step = 1;
  s.obs.pose = Pose{{17.0, 0.0}, 0.0};
  const GuidanceResult back = g.plan(s.obs, derive_seed(s.obs.seed, 1));
  EXPECT_FALSE(back.fallback);
  EXPECT_GT(back.point.y, 3.0);
  expect_path_free(g, s.obs);
  // Heading for the goal instead, the planner sees no way through the divider.
  GuidanceParams straight;
  straight.follow_path = false;
  GuidancePlanner h(straight);
  s.obs.step = 0;
  s.obs.pose = Pose{{0.0, 0.0}, 0.0};
  EXPECT_TRUE(h.plan(s.obs, derive_seed(s.obs.seed, 0)).fallback);
}

// A 20 m wall beside the route (1.5 m to its left, x from −2 to 18): its bounding circle (radius
// > 10 m) would hold the goal; its cover (⌈10 / 0.15⌉ = 67 circles of radius hypot(10/67, 0.15) ≈ 0.21 m)
// leaves the straight line free.
TEST(Guidance, CoverCirclesKeepTheLaneBesideALongWall) {
  Scene s;
  VisibleObstacle w;
  w.id = 0;
  w.box = {{8.0, 1.65}, {20.0, 0.3}, 0.0};
  w.bound = w.box.bounding_circle();
  s.obs.obstacles.push_back(w);
  ASSERT_LT(distance(s.obs.goal, w.bound.c), w.bound.r);  // the bounding circle holds the goal
  GuidancePlanner g;
  const GuidanceResult res = g.plan(s.obs, derive_seed(s.obs.seed, 0));
  EXPECT_EQ(res.status, GuidanceStatus::kDirect);
  EXPECT_EQ(g.inflated().size(), 67u);  // ceil(10 / 0.15)
  expect_path_free(g, s.obs);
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

namespace occnav {
namespace {

// A building split into a grid cover (box_cover): the solver keeps the ring of cells along its
// faces, but the guidance takes every cell, so that its middle is not free space: the inflated
// circles hold the building's centre and a point 2 m inside its face.
TEST(Guidance, ABuildingsMiddleIsNotFree) {
  Scene s;
  s.obs.goal = {24.0, 0.0};
  s.obs.obstacles.push_back(test::visible_box(0, OrientedBox{{12.0, 0.5}, {10.0, 10.0}, 0.0}));
  GuidancePlanner g;
  g.plan(s.obs, 1);
  const auto held = [&](Vec2 p) {
    for (const Circle& c : g.inflated())
      if (distance(p, c.c) <= c.r) return true;
    return false;
  };
  EXPECT_GE(g.inflated().size(), 16u);
  EXPECT_TRUE(held({12.0, 0.5}));
  EXPECT_TRUE(held({12.0, 3.5}));
  EXPECT_FALSE(held({12.0, 8.0}));  // 2.5 m outside the face: free
}

}  // namespace
}  // namespace occnav
