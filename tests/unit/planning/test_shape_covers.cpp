// Circle covers and occluded regions of obstacles of other shapes than boxes (their parts).
#include <gtest/gtest.h>

#include "occnav/planning/occlusion.hpp"

namespace occnav {
namespace {

TEST(ShapeCovers, CirclePartIsItsOwnCircleAndWallPartsAreBoxCovers) {
  VisibleObstacle o;
  o.box = {{5.0, 0.0}, {1.0, 1.0}, 0.0};
  o.bound = o.box.bounding_circle();
  std::vector<Circle> cover;
  obstacle_cover(o, cover);  // no parts: the box's cover, as before
  ASSERT_EQ(cover.size(), 1u);
  EXPECT_DOUBLE_EQ(cover[0].r, o.bound.r);

  o.parts = {{{{5.0, 0.0}, {1.0, 1.0}, 0.3}, 0.5}};  // a circle of radius 0.5: its square, bound 0.5
  obstacle_cover(o, cover);
  ASSERT_EQ(cover.size(), 1u);
  EXPECT_EQ(cover[0].c, (Vec2{5.0, 0.0}));
  EXPECT_DOUBLE_EQ(cover[0].r, 0.5);

  // Two wall segments 4 x 0.2: each n = 2 / 0.1 = 20 circles of radius hypot(0.1, 0.1).
  const OrientedBox a{{0.0, 3.0}, {4.0, 0.2}, 0.0}, b{{2.0, 5.0}, {4.0, 0.2}, 0.5 * kPi};
  o.parts = {{a, a.bounding_radius()}, {b, b.bounding_radius()}};
  obstacle_cover(o, cover);
  std::vector<Circle> ca, cb;
  box_cover(a, a.bounding_radius(), ca);
  box_cover(b, b.bounding_radius(), cb);
  ASSERT_EQ(ca.size(), 20u);
  ASSERT_EQ(cover.size(), ca.size() + cb.size());
  for (std::size_t k = 0; k < ca.size(); ++k) EXPECT_EQ(cover[k].c, ca[k].c);
  EXPECT_NEAR(cover[0].r, std::hypot(0.1, 0.1), 1e-15);
}

TEST(ShapeCovers, EveryPartOfAShapeIsAnOccluder) {
  Observation obs;
  obs.pose = {{0.0, 0.0}, 0.0};
  obs.sensor.range = 20.0;
  VisibleObstacle o;
  o.id = 3;
  o.box = {{6.0, 0.0}, {2.0, 6.0}, 0.0};
  o.bound = o.box.bounding_circle();
  // Two pillars (circle parts) at (6, -2) and (6, 2), radius 0.5.
  o.parts = {{{{6.0, -2.0}, {1.0, 1.0}, 0.0}, 0.5}, {{{6.0, 2.0}, {1.0, 1.0}, 0.0}, 0.5}};
  obs.obstacles = {o};
  const std::vector<OccludedRegion> regions = select_occluded_regions(obs, 4);
  ASSERT_EQ(regions.size(), 2u);
  for (const OccludedRegion& r : regions) {
    EXPECT_EQ(r.obstacle_id, 3);
    EXPECT_DOUBLE_EQ(r.occluder.r, 0.5);
  }
  // Behind the upper pillar (on the line from the robot through (6, 2)): inside its region.
  EXPECT_TRUE(point_in_occluded_region(regions[0], {9.0, 3.0}) || point_in_occluded_region(regions[1], {9.0, 3.0}));
  // Between the pillars, straight ahead: in neither (the gap is open).
  EXPECT_FALSE(point_in_occluded_region(regions[0], {9.0, 0.0}) || point_in_occluded_region(regions[1], {9.0, 0.0}));
  // is_point_visible sees through the gap too (the parts' circles, not the whole bound).
  EXPECT_TRUE(is_point_visible(obs.pose, obs.sensor, obs.obstacles, {9.0, 0.0}));
  EXPECT_FALSE(is_point_visible(obs.pose, obs.sensor, obs.obstacles, {9.0, 3.0}));
}

}  // namespace
}  // namespace occnav
