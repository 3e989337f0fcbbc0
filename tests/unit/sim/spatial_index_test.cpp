// The simulator's spatial queries against brute force: World::clearance must equal the minimum of
// box_distance over every obstacle (and name the lowest index among equal distances) and
// World::obstacles_near must hold every obstacle whose centre is within the radius, on random
// fields of rotated blocks, long walls, movers, exact ties, far-away queries and empty worlds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "occnav/core/rng.hpp"
#include "occnav/sim/spatial_grid.hpp"
#include "occnav/sim/world.hpp"
#include "support/scene_builder.hpp"

namespace occnav {
namespace {

Scenario empty_scene() { return test::straight_road("grid", 50.0); }

Scenario random_scene(std::uint64_t seed, int n) {
  Scenario s = empty_scene();
  Rng rng(seed);
  for (int i = 0; i < n; ++i) {
    ObstacleSpec o;
    o.name = "o" + std::to_string(i);
    o.box.c = {rng.uniform(-20.0, 70.0), rng.uniform(-30.0, 30.0)};
    // Mostly blocks, some long thin walls (one spans many grid cells).
    o.box.size = i % 7 == 0 ? Vec2{rng.uniform(10.0, 40.0), 0.3} : Vec2{rng.uniform(0.2, 3.0), rng.uniform(0.2, 3.0)};
    o.box.yaw = rng.uniform(-kPi, kPi);
    if (i % 5 == 0) o.motion = LateralMotion{rng.uniform(1.0, 5.0), rng.uniform(-1.0, 1.0), rng.uniform(1.0, 6.0)};
    s.obstacles.push_back(o);
  }
  return s;
}

// The definition: the smallest box distance, the lowest index on ties.
double brute_clearance(const World& w, const OrientedBox& f, int* nearest) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < w.obstacle_count(); ++i) {
    const double d = box_distance(f, w.obstacle_box(i));
    if (d < best) {
      best = d;
      *nearest = i;
    }
  }
  return best;
}

TEST(SpatialIndex, ClearanceEqualsBruteForceOnRandomFields) {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const Scenario s = random_scene(seed, 150);
    World w(s);
    Rng rng(seed + 100);
    for (int q = 0; q < 200; ++q) {
      // Step the world now and then so that movers move (and some start).
      if (q % 20 == 0) w.step(0.5, {{rng.uniform(-20.0, 70.0), rng.uniform(-5.0, 5.0)}, 0.0}, {});
      // Queries inside the field and far outside it.
      const double spread = q % 10 == 0 ? 500.0 : 40.0;
      const OrientedBox f{{rng.uniform(-spread, spread + 50.0), rng.uniform(-spread, spread)},
                          {0.8, 0.4}, rng.uniform(-kPi, kPi)};
      int n_fast = -7, n_brute = -7;
      const double fast = w.clearance(f, &n_fast);
      const double brute = brute_clearance(w, f, &n_brute);
      ASSERT_EQ(fast, brute) << "seed " << seed << " query " << q;
      ASSERT_EQ(n_fast, n_brute) << "seed " << seed << " query " << q;
    }
  }
}

TEST(SpatialIndex, TiesGoToTheLowestIndex) {
  // Two identical blocks mirrored about the car, and a third further away: the distances to the
  // two are equal (both 1.0 m by hand: block edge at |y| = 1.2, car edge at |y| = 0.2).
  Scenario s = empty_scene();
  for (int k = 0; k < 3; ++k) {
    ObstacleSpec o;
    o.name = "b" + std::to_string(k);
    const double y = k == 2 ? 9.0 : (k == 0 ? -2.0 : 2.0);
    o.box = {{10.0, y}, {1.6, 1.6}, 0.0};
    s.obstacles.push_back(o);
  }
  // Put the mirrored pair in reverse index order as well: lowest index still wins.
  World w(s);
  int nearest = -1;
  EXPECT_DOUBLE_EQ(w.clearance({{10.0, 0.0}, {0.8, 0.4}, 0.0}, &nearest), 1.0);
  EXPECT_EQ(nearest, 0);
  std::swap(s.obstacles[0], s.obstacles[1]);
  World w2(s);
  EXPECT_DOUBLE_EQ(w2.clearance({{10.0, 0.0}, {0.8, 0.4}, 0.0}, &nearest), 1.0);
  EXPECT_EQ(nearest, 0);
}

TEST(SpatialIndex, EmptyWorldIsInfinitelyClear) {
  World w(empty_scene());
  int nearest = -1;
  EXPECT_TRUE(std::isinf(w.clearance({{0.0, 0.0}, {0.8, 0.4}, 0.0}, &nearest)));
  EXPECT_EQ(nearest, -1);
  std::vector<int> near{1, 2, 3};
  w.obstacles_near({0.0, 0.0}, 100.0, near);
  EXPECT_TRUE(near.empty());
}

TEST(SpatialIndex, ObstaclesNearHoldsEveryCentreWithinTheRadius) {
  const Scenario s = random_scene(5, 300);
  World w(s);
  Rng rng(9);
  std::vector<int> near;
  for (int q = 0; q < 300; ++q) {
    const Vec2 p{rng.uniform(-30.0, 80.0), rng.uniform(-40.0, 40.0)};
    const double r = rng.uniform(0.5, 25.0);
    w.obstacles_near(p, r, near);
    ASSERT_TRUE(std::is_sorted(near.begin(), near.end()));
    for (int i = 0; i < w.obstacle_count(); ++i) {
      const OrientedBox b = w.obstacle_box(i);
      const bool listed = std::binary_search(near.begin(), near.end(), i);
      // Superset of the centres within r; never a box whose bounding box is farther than r.
      if (distance(b.c, p) <= r) {
        ASSERT_TRUE(listed) << i;
      }
      if (listed) {
        ASSERT_LE(Aabb::of(b).distance_to({p, p}), r) << i;
      } else {
        ASSERT_GT(Aabb::of(b).distance_to({p, p}), r) << i;
      }
    }
  }
}

TEST(SpatialIndex, AabbDistanceByHand) {
  const Aabb a{{0.0, 0.0}, {1.0, 1.0}};
  EXPECT_DOUBLE_EQ(a.distance_to({{4.0, 5.0}, {6.0, 6.0}}), 5.0);  // dx 3, dy 4
  EXPECT_DOUBLE_EQ(a.distance_to({{0.5, 0.5}, {2.0, 2.0}}), 0.0);  // overlap
  EXPECT_DOUBLE_EQ(a.distance_to({{-3.0, 0.2}, {-2.0, 0.4}}), 2.0);
  // A unit square rotated by 45° reaches ±√2/2 about its centre.
  const Aabb r = Aabb::of({{0.0, 0.0}, {1.0, 1.0}, kPi / 4});
  EXPECT_NEAR(r.hi.x, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(r.lo.y, -std::sqrt(0.5), 1e-12);
}

}  // namespace
}  // namespace occnav
