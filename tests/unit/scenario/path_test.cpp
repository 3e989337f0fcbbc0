// project_on_path: arc length and signed lateral offset on a polyline, checked against values
// worked out by hand.
#include <gtest/gtest.h>

#include "occnav/scenario/scenario.hpp"

using namespace occnav;

TEST(ProjectOnPath, StraightPathGivesXAsArcLengthAndYAsOffset) {
  const std::vector<Vec2> path{{0.0, 0.0}, {10.0, 0.0}};
  PathProjection p = project_on_path(path, {3.0, 2.0});
  EXPECT_DOUBLE_EQ(p.s, 3.0);
  EXPECT_DOUBLE_EQ(p.d, 2.0);  // left is positive
  EXPECT_EQ(p.tangent, (Vec2{1.0, 0.0}));
  EXPECT_DOUBLE_EQ(project_on_path(path, {3.0, -1.0}).d, -1.0);
}

TEST(ProjectOnPath, EndSegmentsExtendPastTheEnds) {
  const std::vector<Vec2> path{{0.0, 0.0}, {10.0, 0.0}};
  EXPECT_DOUBLE_EQ(project_on_path(path, {12.0, 1.0}).s, 12.0);
  EXPECT_DOUBLE_EQ(project_on_path(path, {-2.0, 1.0}).s, -2.0);
  EXPECT_DOUBLE_EQ(project_on_path(path, {-2.0, 1.0}).d, 1.0);
}

TEST(ProjectOnPath, LShapedPath) {
  // Along +x for 10 m, then +y for 10 m.
  const std::vector<Vec2> path{{0.0, 0.0}, {10.0, 0.0}, {10.0, 10.0}};
  // (12, 5) is 2 m right of the second leg, 5 m up it: s = 10 + 5, d = −2.
  PathProjection p = project_on_path(path, {12.0, 5.0});
  EXPECT_DOUBLE_EQ(p.s, 15.0);
  EXPECT_DOUBLE_EQ(p.d, -2.0);
  EXPECT_EQ(p.tangent, (Vec2{0.0, 1.0}));
  EXPECT_EQ(path_left_normal(path, {12.0, 5.0}), (Vec2{-1.0, 0.0}));
  // (5, 1) is on the first leg.
  p = project_on_path(path, {5.0, 1.0});
  EXPECT_DOUBLE_EQ(p.s, 5.0);
  EXPECT_DOUBLE_EQ(p.d, 1.0);
  // (8, 3) is 2 m from the second leg (at (10, 3)) and 3 m from the first (at (8, 0)).
  p = project_on_path(path, {8.0, 3.0});
  EXPECT_DOUBLE_EQ(p.s, 13.0);
  EXPECT_DOUBLE_EQ(p.d, 2.0);
}

TEST(ProjectOnPath, DiagonalSegment) {
  // A 3-4-5 segment from (0, 0) to (3, 4): tangent (0.6, 0.8). The point (4, 3) projects at
  // u = 0.6·4 + 0.8·3 = 4.8 with offset cross((0.6, 0.8), (4, 3)) = 0.6·3 − 0.8·4 = −1.4.
  const std::vector<Vec2> path{{0.0, 0.0}, {3.0, 4.0}};
  const PathProjection p = project_on_path(path, {4.0, 3.0});
  EXPECT_NEAR(p.s, 4.8, 1e-12);
  EXPECT_NEAR(p.d, -1.4, 1e-12);
}

TEST(ProjectOnPath, ZeroLengthSegmentsAreSkipped) {
  const std::vector<Vec2> path{{0.0, 0.0}, {0.0, 0.0}, {4.0, 0.0}};
  const PathProjection p = project_on_path(path, {2.0, 1.0});
  EXPECT_DOUBLE_EQ(p.s, 2.0);
  EXPECT_DOUBLE_EQ(p.d, 1.0);
}

TEST(ProjectOnPath, DegeneratePathGivesTheDefault) {
  const PathProjection p = project_on_path({{1.0, 1.0}}, {5.0, 5.0});
  EXPECT_EQ(p.s, 0.0);
  EXPECT_EQ(p.d, 0.0);
  EXPECT_EQ(p.tangent, (Vec2{1.0, 0.0}));
}
