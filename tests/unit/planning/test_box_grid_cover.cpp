// Grid covers of large boxes (box_cover, occlusion.hpp) against hand counts and radii, and by
// sampling: the ring covers the band along the faces, the full grid the whole box, and no circle
// reaches more than kCoverReach past the faces.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "occnav/planning/occlusion.hpp"

namespace occnav {
namespace {

bool covered(const std::vector<Circle>& cover, Vec2 p) {
  for (const Circle& c : cover)
    if (distance(p, c.c) <= c.r + 1e-9) return true;
  return false;
}

TEST(BoxGridCover, BuildingBecomesARingOfCellCirclesHuggingItsFaces) {
  // 14.49 × 11.8 m at 30°: half-extents 7.245 and 5.9. Its two long-axis pieces are circles of
  // hypot(3.6225, 5.9) = 6.923 m reaching 6.923 − 3.6225 = 3.30 m past its ends, so the grid is
  // used. c = 0.5 / (√2 − 1) = 1.2071: nx = ⌈6.002⌉ = 7, ny = ⌈4.888⌉ = 5; cells 1.035 × 1.18
  // reach hypot − 1.035 = 0.535 > 0.5, so y is split once more: 7 × 6 cells of 1.035 × 0.98333,
  // radius 1.42764, reaching 0.44431. The ring has 2·7 + 2·6 − 4 = 22 cells, the grid 42.
  const OrientedBox b{{3.0, -2.0}, {14.49, 11.8}, kPi / 6.0};
  std::vector<Circle> pieces, ring, full;
  box_pieces(b, b.bounding_radius(), pieces);
  ASSERT_EQ(pieces.size(), 2u);
  EXPECT_NEAR(pieces[0].r, std::hypot(7.245 / 2.0, 5.9), 1e-9);
  box_cover(b, b.bounding_radius(), ring);
  box_cover(b, b.bounding_radius(), full, CoverFill::kFull);
  ASSERT_EQ(ring.size(), 22u);
  ASSERT_EQ(full.size(), 42u);
  const double r = std::hypot(7.245 / 7.0, 5.9 / 6.0);
  EXPECT_NEAR(r, 1.42764, 1e-5);
  for (const Circle& c : full) EXPECT_NEAR(c.r, r, 1e-12);
  // The first cell is the one at the box's (−hx, −hy) corner, in the box frame.
  const Vec2 first = b.c + rotate(Vec2{-7.245 + 7.245 / 7.0, -5.9 + 5.9 / 6.0}, b.yaw);
  EXPECT_NEAR(full[0].c.x, first.x, 1e-9);
  EXPECT_NEAR(full[0].c.y, first.y, 1e-9);
  // No ring circle holds the centre; the full grid does.
  EXPECT_FALSE(covered(ring, b.c));
  EXPECT_TRUE(covered(full, b.c));
}

TEST(BoxGridCover, SmallSquaresWallsAndCarsKeepTheirPieces) {
  // A square of side s: its bounding circle reaches (√2 − 1)·s/2 past the faces, at most 0.5 m up
  // to s = 1/(√2 − 1) = 2.414 m. A 0.5 × 30 m wall's pieces reach (√2 − 1)·0.25 = 0.10 m; a
  // 4.5 × 1.8 m car's three pieces reach hypot(0.75, 0.9) − 0.75 = 0.42 m.
  struct Case {
    OrientedBox box;
    std::size_t pieces;
  };
  for (const Case& k : {Case{{{0, 0}, {1.5, 1.5}, 0.2}, 1}, Case{{{0, 0}, {2.41, 2.41}, 0.0}, 1},
                        Case{{{1, 1}, {0.5, 30.0}, 1.0}, 60}, Case{{{0, 0}, {4.5, 1.8}, -0.4}, 3}}) {
    std::vector<Circle> a, b;
    box_pieces(k.box, k.box.bounding_radius(), a);
    box_cover(k.box, k.box.bounding_radius(), b, CoverFill::kFull);
    ASSERT_EQ(a.size(), k.pieces);
    ASSERT_EQ(b.size(), a.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].c, b[i].c);
      EXPECT_EQ(a[i].r, b[i].r);
    }
  }
  // A 2.5 m square is past the limit (its bounding circle reaches (√2 − 1)·1.25 = 0.518 m):
  // c = 1.2071 gives ⌈1.25 / 1.2071⌉ = 2 cells per axis, of half-size 0.625, reaching
  // (√2 − 1)·0.625 = 0.259 m: 2 × 2, every cell on the ring.
  std::vector<Circle> sq;
  const OrientedBox big{{0, 0}, {2.5, 2.5}, 0.0};
  box_cover(big, big.bounding_radius(), sq);
  ASSERT_EQ(sq.size(), 4u);
  EXPECT_NEAR(sq[0].r, std::hypot(0.625, 0.625), 1e-12);
}

TEST(BoxGridCover, RingCoversTheFacesBandFullCoversTheBoxAndNeitherReachesFar) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const OrientedBox boxes[] = {{{0, 0}, {14.49, 11.8}, 0.5}, {{5, -3}, {3.0, 2.9}, -1.2},
                               {{-2, 4}, {20.0, 6.0}, 2.0},  {{0, 0}, {8.0, 8.0}, 0.0},
                               {{1, 1}, {40.0, 2.0}, 0.3},   {{0, 0}, {6.0, 1.6}, 0.9}};
  for (const OrientedBox& b : boxes) {
    std::vector<Circle> ring, full;
    box_cover(b, b.bounding_radius(), ring);
    box_cover(b, b.bounding_radius(), full, CoverFill::kFull);
    const Vec2 h = b.half();
    // The ring is 2·min(cell half-size) thick (≥ 2 m for these boxes), so a 0.5 m band along the
    // faces lies inside it.
    const double band = 0.5;
    for (int s = 0; s < 4000; ++s) {
      const Vec2 q{(2 * u(rng) - 1) * h.x, (2 * u(rng) - 1) * h.y};
      const Vec2 p = b.c + rotate(q, b.yaw);
      EXPECT_TRUE(covered(full, p)) << "box " << b.size.x << "x" << b.size.y << " at " << q.x << ", " << q.y;
      if (std::min(h.x - std::abs(q.x), h.y - std::abs(q.y)) <= band) {
        EXPECT_TRUE(covered(ring, p)) << "band of " << b.size.x << "x" << b.size.y << " at " << q.x << ", " << q.y;
      }
    }
    // Reach: the farthest point of each circle from the box (its centre's distance + r along the
    // outward direction) is at most kCoverReach past the faces; sampled on each circle.
    for (const Circle& c : full)
      for (int k = 0; k < 64; ++k) {
        const double a = 2.0 * kPi * k / 64;
        const Vec2 p = c.c + Vec2{std::cos(a), std::sin(a)} * c.r;
        EXPECT_LE(b.distance_to(p), kCoverReach + 1e-9) << b.size.x << "x" << b.size.y;
      }
  }
}

}  // namespace
}  // namespace occnav
