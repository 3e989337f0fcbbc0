// Core value types against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>

#include "occnav/core/geometry.hpp"
#include "occnav/core/rng.hpp"
#include "occnav/planning/params.hpp"

namespace occnav {
namespace {

TEST(Geometry, WrapAngleStaysInHalfOpenInterval) {
  EXPECT_NEAR(wrap_angle(3.0 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(0.5 + 4.0 * kPi), 0.5, 1e-12);
}

TEST(Geometry, BodyWorldRoundTrip) {
  const Pose pose{{1.0, 2.0}, kPi / 2};
  // A point 1 m ahead of a robot facing +y lies at (1, 3).
  const Vec2 w = to_world(pose, {1.0, 0.0});
  EXPECT_NEAR(w.x, 1.0, 1e-12);
  EXPECT_NEAR(w.y, 3.0, 1e-12);
  const Vec2 b = to_body(pose, w);
  EXPECT_NEAR(b.x, 1.0, 1e-12);
  EXPECT_NEAR(b.y, 0.0, 1e-12);
}

TEST(Geometry, BoxContainsAndDistance) {
  const OrientedBox box{{0.0, 0.0}, {2.0, 1.0}, 0.0};
  EXPECT_TRUE(box.contains({0.9, 0.4}));
  EXPECT_FALSE(box.contains({1.1, 0.0}));
  // (3, 2) is 2 m right of the edge x=1 and 1.5 m above y=0.5: distance 2.5 (3-4-5 scaled).
  EXPECT_NEAR(box.distance_to({3.0, 2.0}), 2.5, 1e-12);
  EXPECT_NEAR(box.bounding_radius(), 0.5 * std::sqrt(5.0), 1e-12);
}

TEST(Geometry, RotatedBoxesOverlapBySeparatingAxes) {
  const OrientedBox a{{0.0, 0.0}, {2.0, 2.0}, 0.0};
  // A unit square rotated 45° has half-diagonal √2/2 ≈ 0.707: at x = 1.6 its corner reaches 0.893 < 1.
  const OrientedBox b{{1.8, 0.0}, {1.0, 1.0}, kPi / 4};
  EXPECT_FALSE(boxes_overlap(a, b));
  EXPECT_NEAR(box_distance(a, b), 1.8 - 1.0 - std::sqrt(0.5), 1e-12);
  const OrientedBox c{{1.6, 0.0}, {1.0, 1.0}, kPi / 4};
  EXPECT_TRUE(boxes_overlap(a, c));
  EXPECT_EQ(box_distance(a, c), 0.0);
}

TEST(Geometry, SegmentCircle) {
  EXPECT_NEAR(point_segment_distance({0.0, 1.0}, {-1.0, 0.0}, {1.0, 0.0}), 1.0, 1e-12);
  EXPECT_NEAR(point_segment_distance({3.0, 0.0}, {-1.0, 0.0}, {1.0, 0.0}), 2.0, 1e-12);
  EXPECT_TRUE(segment_hits_circle({-2.0, 0.5}, {2.0, 0.5}, {{0.0, 0.0}, 0.6}));
  EXPECT_FALSE(segment_hits_circle({-2.0, 0.7}, {2.0, 0.7}, {{0.0, 0.0}, 0.6}));
}

TEST(Rng, SameSeedSameSequenceAndUniformRange) {
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    const double x = a.uniform();
    EXPECT_EQ(x, b.uniform());
    differs = differs || x != c.uniform();
    EXPECT_GE(x, 0.0);
    EXPECT_LT(x, 1.0);
  }
  EXPECT_TRUE(differs);
  EXPECT_NE(derive_seed(1, 2), derive_seed(1, 3));
  EXPECT_NE(derive_seed(1, 2), derive_seed(2, 2));
}

TEST(Rng, MeanOfManyUniformsIsNearOneHalf) {
  Rng r(7);
  double sum = 0.0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) sum += r.uniform();
  // Standard error of the mean is 1/sqrt(12 n) ≈ 0.00091: 5 standard errors.
  EXPECT_NEAR(sum / n, 0.5, 0.0046);
}

TEST(Params, TextParsingAndRangeChecks) {
  ParamSet p({{"n", ParamKind::kInteger, 8.0, "steps", 0, 64, {}, ""},
              {"w", ParamKind::kNumber, 1.0, "", 0, 10, {}, ""},
              {"l", ParamKind::kList, std::vector<double>{0.0, 0.5}, "m/s", 0, 5, {}, ""},
              {"b", ParamKind::kBool, 0.0, "", 0, 1, {}, ""},
              {"c", ParamKind::kChoice, std::string("a"), "", 0, 0, {"a", "bb"}, ""}});
  p.set_from_text("n", "12");
  EXPECT_EQ(p.integer("n"), 12);
  EXPECT_THROW(p.set_from_text("n", "1.5"), InputError);
  EXPECT_THROW(p.set_from_text("n", "65"), InputError);
  p.set_from_text("l", "[0, 0.5, 1]");
  EXPECT_EQ(p.list("l"), (std::vector<double>{0.0, 0.5, 1.0}));
  EXPECT_THROW(p.set_from_text("l", "[0, x]"), InputError);
  p.set_from_text("b", "true");
  EXPECT_TRUE(p.boolean("b"));
  p.set_from_text("c", "bb");
  EXPECT_EQ(p.choice("c"), "bb");
  EXPECT_THROW(p.set_from_text("c", "zz"), InputError);
  EXPECT_THROW(p.set_from_text("w", "nan"), InputError);
  EXPECT_EQ(to_text(ParamValue(0.1)), "0.1");
  EXPECT_EQ(to_text(ParamValue(std::vector<double>{1, 2.5})), "[1, 2.5]");
}

TEST(Geometry, LineBoxIntervalMatchesHandGeometry) {
  // A 2 m × 1 m box at (3, 0) turned by 90°: it spans x ∈ [2.5, 3.5], y ∈ [−1, 1].
  const OrientedBox b{{3.0, 0.0}, {2.0, 1.0}, 0.5 * kPi};
  double t0 = 0.0, t1 = 0.0;
  // Along +x from the origin at half speed (d = (0.5, 0)): x = 0.5·t, inside for t ∈ [5, 7].
  ASSERT_TRUE(line_box_interval({0.0, 0.0}, {0.5, 0.0}, b, t0, t1));
  EXPECT_NEAR(t0, 5.0, 1e-12);
  EXPECT_NEAR(t1, 7.0, 1e-12);
  // The diagonal y = x − 2.5: enters at (2.5, 0), leaves at (3.5, 1).
  const Vec2 d{1.0 / std::sqrt(2.0), 1.0 / std::sqrt(2.0)};
  ASSERT_TRUE(line_box_interval({2.5, 0.0}, d, b, t0, t1));
  EXPECT_NEAR(t0, 0.0, 1e-12);  // x < 2.5 for t < 0: outside
  EXPECT_NEAR(t1, std::sqrt(2.0), 1e-12);
  // Parallel to a slab and outside it; and a line that passes beside the box.
  EXPECT_FALSE(line_box_interval({0.0, 1.5}, {1.0, 0.0}, b, t0, t1));
  EXPECT_GT(t0, t1);
  EXPECT_FALSE(line_box_interval({0.0, 3.0}, d, b, t0, t1));
}

}  // namespace
}  // namespace occnav
