// PathFrame: the reference path with rounded corners. Straight parts must give exactly the
// polyline's tangent (so straight-route metrics do not move); corner arcs are checked against
// fillets worked out by hand; a point cutting a corner must see the tangent turn smoothly.
#include <gtest/gtest.h>

#include <cmath>

#include "occnav/core/rng.hpp"
#include "occnav/scenario/path_frame.hpp"
#include "occnav/scenario/scenario.hpp"

using namespace occnav;

namespace {
double angle_between(Vec2 a, Vec2 b) { return std::abs(std::atan2(cross(a, b), dot(a, b))); }
}  // namespace

TEST(PathFrame, StraightPathIsExactlyThePolylineTangent) {
  // A diagonal two-point path: every point, ahead, behind and beside, gets the very same doubles.
  const std::vector<Vec2> path{{1.0, 2.0}, {13.0, -3.0}};
  const PathFrame frame(path);
  Rng rng(7);
  for (int i = 0; i < 1000; ++i) {
    const Vec2 p{rng.uniform(-20.0, 30.0), rng.uniform(-20.0, 20.0)};
    const Vec2 t = frame.tangent(p);
    const Vec2 ref = project_on_path(path, p).tangent;
    EXPECT_EQ(t.x, ref.x);
    EXPECT_EQ(t.y, ref.y);
  }
}

TEST(PathFrame, EmptyOrDegeneratePathFallsBackToPlusX) {
  EXPECT_EQ(PathFrame(std::vector<Vec2>{}).tangent({3.0, 4.0}), (Vec2{1.0, 0.0}));
  EXPECT_EQ(PathFrame(std::vector<Vec2>{{2.0, 2.0}, {2.0, 2.0}}).tangent({3.0, 4.0}), (Vec2{1.0, 0.0}));
}

TEST(PathFrame, LegsAwayFromCornersKeepTheirExactDirection) {
  const std::vector<Vec2> path{{0.0, 0.0}, {10.0, 0.0}, {10.0, 10.0}};
  const PathFrame frame(path);  // corner arcs of 2 m: the first leg is straight up to x = 8
  EXPECT_EQ(frame.tangent({4.0, 1.0}), (Vec2{1.0, 0.0}));
  EXPECT_EQ(frame.tangent({-5.0, -1.0}), (Vec2{1.0, 0.0}));  // behind the start: the leg extends
  EXPECT_EQ(frame.tangent({11.0, 6.0}), (Vec2{0.0, 1.0}));
  EXPECT_EQ(frame.tangent({9.0, 25.0}), (Vec2{0.0, 1.0}));   // past the end: the leg extends
}

TEST(PathFrame, CornerArcIsTheHandComputedFillet) {
  // L-turn to the left at (10, 0), radius 2: tangent length 2·tan(45°) = 2, so the arc runs from
  // (8, 0) to (10, 2) about the centre (8, 2). A point on the radius at −45° (from the centre)
  // lies where the arc's tangent is (1, 1)/√2, whatever its distance from the arc (< 2 m).
  const PathFrame frame({{0.0, 0.0}, {10.0, 0.0}, {10.0, 10.0}});
  const double s = std::sqrt(0.5);
  for (double r : {1.2, 2.0, 2.9}) {
    const Vec2 t = frame.tangent(Vec2{8.0, 2.0} + Vec2{s, -s} * r);
    EXPECT_NEAR(t.x, s, 1e-12) << r;
    EXPECT_NEAR(t.y, s, 1e-12) << r;
  }
  // Right turn (clockwise): (0,0) → (10,0) → (10,−10), centre (8, −2); at +45° from it the
  // tangent is (1, −1)/√2.
  const PathFrame right({{0.0, 0.0}, {10.0, 0.0}, {10.0, -10.0}});
  const Vec2 t = right.tangent(Vec2{8.0, -2.0} + Vec2{s, s} * 1.5);
  EXPECT_NEAR(t.x, s, 1e-12);
  EXPECT_NEAR(t.y, -s, 1e-12);
}

TEST(PathFrame, ShortLegShrinksTheRadius) {
  // A 1 m jog: each corner may use at most 0.5 m of it, so radius 0.5·tan(45°)⁻¹ = 0.5 and the
  // first arc's centre is (9.5, 0.5); at −45° from it the tangent is (1, 1)/√2.
  const PathFrame frame({{0.0, 0.0}, {10.0, 0.0}, {10.0, 1.0}, {20.0, 1.0}});
  const double s = std::sqrt(0.5);
  const Vec2 t = frame.tangent(Vec2{9.5, 0.5} + Vec2{s, -s} * 0.3);
  EXPECT_NEAR(t.x, s, 1e-12);
  EXPECT_NEAR(t.y, s, 1e-12);
}

TEST(PathFrame, TangentTurnsSmoothlyWhereThePolylineJumps) {
  // A robot cutting the corner on the inside, along x − y = 7.5, in 5000 samples: the polyline's
  // tangent jumps by 90° once (where the point is as far from both legs, the projection leaves
  // the first leg for the second); the rounded frame's tangent turns by at most step / ρ per
  // sample, with ρ the distance to the arc's centre (8, 2), never below 1.5/√2 m on this line.
  const std::vector<Vec2> path{{0.0, 0.0}, {10.0, 0.0}, {10.0, 10.0}};
  const PathFrame frame(path);
  const Vec2 a{7.7, 0.2}, b{9.8, 2.3};
  const int n = 5000;
  double worst_frame = 0.0, worst_poly = 0.0;
  Vec2 prev_frame = frame.tangent(a), prev_poly = project_on_path(path, a).tangent;
  for (int i = 1; i <= n; ++i) {
    const Vec2 p = a + (b - a) * (static_cast<double>(i) / n);
    const Vec2 tf = frame.tangent(p), tp = project_on_path(path, p).tangent;
    worst_frame = std::max(worst_frame, angle_between(prev_frame, tf));
    worst_poly = std::max(worst_poly, angle_between(prev_poly, tp));
    prev_frame = tf;
    prev_poly = tp;
  }
  EXPECT_NEAR(worst_poly, kPi / 2.0, 1e-9);
  const double step = distance(a, b) / n, rho_min = 1.5 / std::sqrt(2.0);
  EXPECT_LT(worst_frame, step / rho_min * 1.001);
  // And the frame has turned the whole 90° from the first leg to the second by the end.
  EXPECT_EQ(frame.tangent(a), (Vec2{1.0, 0.0}));
  EXPECT_EQ(frame.tangent(b), (Vec2{0.0, 1.0}));
}
