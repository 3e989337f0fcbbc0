#include "occnav/core/geometry.hpp"

#include <algorithm>
#include <limits>

namespace occnav {

namespace {

// Projection interval of a box's corners on axis `n`.
void project(const Vec2 corners[4], Vec2 n, double& lo, double& hi) {
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  for (int i = 0; i < 4; ++i) {
    const double s = dot(corners[i], n);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
}

double segment_segment_distance(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  return std::min({point_segment_distance(a, c, d), point_segment_distance(b, c, d),
                   point_segment_distance(c, a, b), point_segment_distance(d, a, b)});
}

}  // namespace

bool boxes_overlap(const OrientedBox& a, const OrientedBox& b) {
  Vec2 ca[4], cb[4];
  a.corners(ca);
  b.corners(cb);
  const Vec2 axes[4] = {unit(a.yaw), perp(unit(a.yaw)), unit(b.yaw), perp(unit(b.yaw))};
  for (const Vec2& n : axes) {
    double alo, ahi, blo, bhi;
    project(ca, n, alo, ahi);
    project(cb, n, blo, bhi);
    if (ahi < blo || bhi < alo) return false;  // separating axis found
  }
  return true;
}

double box_distance(const OrientedBox& a, const OrientedBox& b) {
  if (boxes_overlap(a, b)) return 0.0;
  Vec2 ca[4], cb[4];
  a.corners(ca);
  b.corners(cb);
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      best = std::min(best, segment_segment_distance(ca[i], ca[(i + 1) % 4], cb[j], cb[(j + 1) % 4]));
  return best;
}

double point_segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = squared_norm(ab);
  double t = len2 > 0.0 ? dot(p - a, ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return distance(p, a + ab * t);
}

bool segment_hits_circle(Vec2 a, Vec2 b, const Circle& c) {
  return point_segment_distance(c.c, a, b) <= c.r;
}

bool line_box_interval(Vec2 o, Vec2 d, const OrientedBox& box, double& t0, double& t1) {
  const Vec2 q = rotate(o - box.c, -box.yaw), u = rotate(d, -box.yaw), h = box.half();
  t0 = -std::numeric_limits<double>::infinity();
  t1 = std::numeric_limits<double>::infinity();
  const double qs[2] = {q.x, q.y}, us[2] = {u.x, u.y}, hs[2] = {h.x, h.y};
  for (int a = 0; a < 2; ++a) {
    if (std::abs(us[a]) < 1e-15) {
      if (std::abs(qs[a]) > hs[a]) {  // parallel to this slab and outside it
        t0 = 1.0;
        t1 = 0.0;
        return false;
      }
      continue;
    }
    double lo = (-hs[a] - qs[a]) / us[a], hi = (hs[a] - qs[a]) / us[a];
    if (lo > hi) std::swap(lo, hi);
    t0 = std::max(t0, lo);
    t1 = std::min(t1, hi);
  }
  return t0 <= t1;
}

}  // namespace occnav
