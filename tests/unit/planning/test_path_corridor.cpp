// The polyline geometry (polyline.hpp) and the corridor's half-planes (path_corridor.hpp) against
// hand values on an L-shaped path (0,0) → (10,0) → (10,10), 20 m long.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "occnav/planning/path_corridor.hpp"
#include "occnav/planning/polyline.hpp"

namespace occnav {
namespace {

const std::vector<Vec2> kL = {{0.0, 0.0}, {10.0, 0.0}, {10.0, 10.0}};

TEST(Polyline, LengthProjectionFrameAndDistance) {
  EXPECT_DOUBLE_EQ(polyline_length(kL), 20.0);
  EXPECT_DOUBLE_EQ(polyline_project(kL, {4.0, 1.0}, 1.0, 0.0), 4.0);     // foot on the first leg
  EXPECT_DOUBLE_EQ(polyline_project(kL, {9.0, 3.0}, 1.0, 0.0), 13.0);    // nearer the second leg
  EXPECT_DOUBLE_EQ(polyline_project(kL, {12.0, -2.0}, 1.0, 0.0), 10.0);  // outside the corner: the vertex
  // A window [0, 8] keeps the projection on the first leg, clamped at its end.
  EXPECT_DOUBLE_EQ(polyline_project(kL, {9.0, 3.0}, 0.0, 8.0), 8.0);
  Vec2 p, n;
  polyline_frame_at(kL, 15.0, p, n);
  EXPECT_EQ(p, (Vec2{10.0, 5.0}));
  EXPECT_EQ(n, (Vec2{-1.0, 0.0}));    // left of +y
  polyline_frame_at(kL, 99.0, p, n);  // clamped to the end
  EXPECT_EQ(p, (Vec2{10.0, 10.0}));
  EXPECT_DOUBLE_EQ(distance_to_polyline(kL, {12.0, -2.0}), std::sqrt(8.0));
  EXPECT_DOUBLE_EQ(distance_to_polyline(kL, {9.0, 3.0}), 1.0);
  EXPECT_EQ(distance_to_polyline({}, {0.0, 0.0}), std::numeric_limits<double>::infinity());
}

TEST(PathCorridor, AppliesToBendingPathsOnly) {
  const PathCorridor c;
  const std::vector<Vec2> straight = {{0.0, 0.0}, {10.0, 0.0}};
  EXPECT_TRUE(c.applies(&kL));
  EXPECT_FALSE(c.applies(&straight));
  EXPECT_FALSE(c.applies(nullptr));
  PathCorridorParams off;
  off.half_width = 0.0;
  EXPECT_FALSE(PathCorridor(off).applies(&kL));
}

// g(p) = aᵀp + b for the row of warm-start point q.
double g(const KeepInHalfPlane& r, Vec2 p) { return dot(r.a, p) + r.b; }

// The L rounded with the default 2 m fillet (PathFrame, as the corridor takes it): leg (0,0)–(8,0),
// an arc about (8,2) from (8,0) to (10,2) in nine 10° chords, leg (10,2)–(10,10).
TEST(PathCorridor, TheRoundedPathHasTangentArcs) {
  const std::vector<Vec2> r = PathFrame(kL, 2.0).polyline(kCorridorChordAngle);
  ASSERT_EQ(r.size(), 12u);
  EXPECT_EQ(r.front(), (Vec2{0.0, 0.0}));
  EXPECT_NEAR(r[1].x, 8.0, 1e-12);
  EXPECT_NEAR(r[1].y, 0.0, 1e-12);
  EXPECT_NEAR(r[10].x, 10.0, 1e-12);
  EXPECT_NEAR(r[10].y, 2.0, 1e-12);
  for (std::size_t i = 1; i <= 10; ++i) EXPECT_NEAR(distance(r[i], {8.0, 2.0}), 2.0, 1e-12) << i;
  EXPECT_EQ(r.back(), (Vec2{10.0, 10.0}));
  EXPECT_NEAR(polyline_length(r), 16.0 + 9 * 4.0 * std::sin(5.0 * kPi / 180.0), 1e-12);
  // Short legs shrink the arc: the tangent length is at most half a leg (here 1 m of 2 m).
  const std::vector<Vec2> tight = PathFrame({{0.0, 0.0}, {2.0, 0.0}, {2.0, 2.0}}, 5.0).polyline(kCorridorChordAngle);
  EXPECT_NEAR(tight[1].x, 1.0, 1e-12);
  EXPECT_NEAR(distance(tight[1], {1.0, 1.0}), 1.0, 1e-12);
  // A straight path keeps its points; a reversal is cut where its legs' halves end (5 m of 10).
  const std::vector<Vec2> straight = {{0.0, 0.0}, {5.0, 0.0}};
  EXPECT_EQ(PathFrame(straight).polyline(kCorridorChordAngle), straight);
  EXPECT_NEAR(polyline_length(PathFrame({{0.0, 0.0}, {5.0, 0.0}, {0.0, 0.0}}).polyline(kCorridorChordAngle)), 5.0,
              1e-5);
}

TEST(PathCorridor, HalfPlanesAtHalfWidthFromThePath) {
  PathCorridor c;  // half-width 1.5 m, corners rounded at 2 m
  c.update_progress(kL, {0.0, 0.0}, true);
  EXPECT_DOUBLE_EQ(c.progress(), 0.0);
  // Beside the first leg: the lateral offset, y ≤ 1.5.
  const KeepInHalfPlane a = c.row({5.0, 2.0}, 20.0);
  EXPECT_EQ(a.a, (Vec2{0.0, 1.0}));
  EXPECT_DOUBLE_EQ(g(a, {5.0, 1.5}), 0.0);
  EXPECT_DOUBLE_EQ(g(a, {7.0, 2.5}), 1.0);
  // Beside the second leg, past the arc: x ≥ 8.5.
  const KeepInHalfPlane b = c.row({9.0, 3.0}, 20.0);
  EXPECT_EQ(b.a, (Vec2{-1.0, 0.0}));
  EXPECT_DOUBLE_EQ(g(b, {8.5, 4.0}), 0.0);
  // Inside the turn, on the arc's −45° radius: the row points to the arc's centre (the sharp
  // corner would give the first leg's y ≤ 1.5), its edge 1.5 m inside the chord there.
  const double h = std::sqrt(0.5), chord = 2.0 * std::cos(5.0 * kPi / 180.0);
  const KeepInHalfPlane in = c.row({9.0, 1.0}, 20.0);
  EXPECT_NEAR(in.a.x, -h, 1e-12);
  EXPECT_NEAR(in.a.y, h, 1e-12);
  EXPECT_NEAR(g(in, Vec2{8.0 + h * (chord - 1.5), 2.0 - h * (chord - 1.5)}), 0.0, 1e-12);
  // Outside the turn on the same radius: pointing away from the centre.
  const KeepInHalfPlane out = c.row({12.0, -2.0}, 20.0);
  EXPECT_NEAR(out.a.x, h, 1e-12);
  EXPECT_NEAR(out.a.y, -h, 1e-12);
  EXPECT_NEAR(g(out, Vec2{8.0 + h * (chord + 1.5), 2.0 - h * (chord + 1.5)}), 0.0, 1e-12);
  // On the path: no row.
  const KeepInHalfPlane none = c.row({3.0, 0.0}, 20.0);
  EXPECT_EQ(none.a, (Vec2{0.0, 0.0}));
  EXPECT_LT(none.b, 0.0);
  // The search window: 2 m reach from progress 0 keeps (9, 3) on the first leg (foot clamped at 2 m).
  const KeepInHalfPlane w = c.row({9.0, 3.0}, 2.0);
  EXPECT_NEAR(g(w, {2.0, 0.0}), -1.5, 1e-12);
}

TEST(PathCorridor, ProgressNeverRunsBackwards) {
  PathCorridor c;
  c.update_progress(kL, {4.0, 0.5}, true);
  EXPECT_DOUBLE_EQ(c.progress(), 4.0);
  c.update_progress(kL, {3.0, 0.5}, false);
  EXPECT_DOUBLE_EQ(c.progress(), 4.0);
  // The nearest point overall is on the second leg, s ≈ 12.1; the window [3, 10] ends on the arc,
  // whose points come nearer (9, 3) all the way to the window's end.
  c.update_progress(kL, {9.0, 3.0}, false);
  EXPECT_NEAR(c.progress(), 10.0, 1e-9);
}

}  // namespace
}  // namespace occnav
