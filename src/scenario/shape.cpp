#include "occnav/scenario/shape.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace occnav {

namespace {

ShapePiece box_piece(const OrientedBox& b) {
  ShapePiece p;
  p.box = b;
  p.bound_r = b.bounding_radius();
  Vec2 c[4];
  b.corners(c);
  p.polygon.assign(c, c + 4);
  return p;
}

double point_polygon_distance(const std::vector<Vec2>& poly, Vec2 p) {
  if (convex_contains(poly, p)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < poly.size(); ++i)
    best = std::min(best, point_segment_distance(p, poly[i], poly[(i + 1) % poly.size()]));
  return best;
}

// Separating-axis test of two convex polygons (touching counts as overlap).
bool convex_overlap(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  for (const std::vector<Vec2>* poly : {&a, &b}) {
    const std::vector<Vec2>& p = *poly;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec2 n = perp(p[(i + 1) % p.size()] - p[i]);
      double amin = INFINITY, amax = -INFINITY, bmin = INFINITY, bmax = -INFINITY;
      for (const Vec2& v : a) amin = std::min(amin, dot(n, v)), amax = std::max(amax, dot(n, v));
      for (const Vec2& v : b) bmin = std::min(bmin, dot(n, v)), bmax = std::max(bmax, dot(n, v));
      if (amax < bmin || bmax < amin) return false;
    }
  }
  return true;
}

double convex_distance(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  if (convex_overlap(a, b)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) {
      best = std::min(best, point_segment_distance(a[i], b[j], b[(j + 1) % b.size()]));
      best = std::min(best, point_segment_distance(b[j], a[i], a[(i + 1) % a.size()]));
    }
  return best;
}

std::vector<Vec2> box_polygon(const OrientedBox& b) {
  Vec2 c[4];
  b.corners(c);
  return {c[0], c[1], c[2], c[3]};
}

}  // namespace

double polygon_signed_area(const std::vector<Vec2>& v) {
  double a = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) a += cross(v[i], v[(i + 1) % v.size()]);
  return 0.5 * a;
}

bool polygon_is_convex_ccw(const std::vector<Vec2>& v) {
  if (v.size() < 3) return false;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 a = v[i], b = v[(i + 1) % v.size()], c = v[(i + 2) % v.size()];
    if (!(cross(b - a, c - b) > 0.0)) return false;
  }
  // Turning left at every vertex and winding once: the angles sum to 2π.
  double turn = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 d0 = v[(i + 1) % v.size()] - v[i], d1 = v[(i + 2) % v.size()] - v[(i + 1) % v.size()];
    turn += std::atan2(cross(d0, d1), dot(d0, d1));
  }
  return std::abs(turn - 2.0 * kPi) < 1e-6;
}

bool convex_contains(const std::vector<Vec2>& ccw, Vec2 p) {
  for (std::size_t i = 0; i < ccw.size(); ++i)
    if (cross(ccw[(i + 1) % ccw.size()] - ccw[i], p - ccw[i]) < 0.0) return false;
  return true;
}

std::vector<Vec2> convex_hull(std::vector<Vec2> pts) {
  std::sort(pts.begin(), pts.end(), [](Vec2 a, Vec2 b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  std::vector<Vec2> h(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(h[k - 1] - h[k - 2], pts[i] - h[k - 2]) <= 0.0) --k;
    h[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 1] - h[k - 2], pts[i - 1] - h[k - 2]) <= 0.0) --k;
    h[k++] = pts[i - 1];
  }
  h.resize(k - 1);
  return h;
}

void shape_local_bounds(const ShapeSpec& shape, Vec2 box_size, Vec2& offset, Vec2& size) {
  using K = ShapeSpec::Kind;
  offset = {};
  size = box_size;
  if (shape.kind == K::kBox) return;
  if (shape.kind == K::kCircle) {
    size = {2.0 * shape.radius, 2.0 * shape.radius};
    return;
  }
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (const Vec2& p : shape.points) x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  // A wall segment's box reaches thickness/√2 beyond its end points at most.
  const double grow = shape.kind == K::kWall ? shape.thickness / std::sqrt(2.0) : 0.0;
  offset = {0.5 * (x0 + x1), 0.5 * (y0 + y1)};
  size = {x1 - x0 + 2.0 * grow, y1 - y0 + 2.0 * grow};
}

OrientedBox shape_bounds(const ObstacleSpec& o, const Pose& at) {
  if (o.shape.kind == ShapeSpec::Kind::kBox) return {at.p, o.box.size, at.theta};
  Vec2 offset, size;
  shape_local_bounds(o.shape, o.box.size, offset, size);
  return {to_world(at, offset), size, at.theta};
}

void shape_pieces(const ObstacleSpec& o, const Pose& at, std::vector<ShapePiece>& out) {
  out.clear();
  using K = ShapeSpec::Kind;
  switch (o.shape.kind) {
    case K::kBox:
      out.push_back(box_piece({at.p, o.box.size, at.theta}));
      return;
    case K::kCircle: {
      ShapePiece p;
      p.is_circle = true;
      p.circle = {at.p, o.shape.radius};
      p.box = {at.p, {2.0 * o.shape.radius, 2.0 * o.shape.radius}, at.theta};
      p.bound_r = o.shape.radius;
      out.push_back(p);
      return;
    }
    case K::kPolygon: {
      ShapePiece p;
      for (const Vec2& v : o.shape.points) p.polygon.push_back(to_world(at, v));
      Vec2 offset, size;
      shape_local_bounds(o.shape, o.box.size, offset, size);
      p.box = {to_world(at, offset), size, at.theta};
      p.bound_r = 0.0;
      for (const Vec2& v : p.polygon) p.bound_r = std::max(p.bound_r, distance(v, p.box.c));
      out.push_back(p);
      return;
    }
    case K::kWall: {
      const auto& pts = o.shape.points;
      for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
        const Vec2 a = to_world(at, pts[i]), b = to_world(at, pts[i + 1]);
        const Vec2 d = b - a;
        // Square caps (length + thickness): consecutive segments' boxes overlap at the joints.
        out.push_back(box_piece({(a + b) * 0.5, {norm(d) + o.shape.thickness, o.shape.thickness}, std::atan2(d.y, d.x)}));
      }
      return;
    }
  }
}

Vec2 shape_reference_point(const ObstacleSpec& o, const Pose& at) {
  using K = ShapeSpec::Kind;
  const auto& pts = o.shape.points;
  if (o.shape.kind == K::kPolygon) {
    Vec2 m;
    for (const Vec2& v : pts) m += v;
    return to_world(at, m / static_cast<double>(pts.size()));
  }
  if (o.shape.kind == K::kWall) {
    std::size_t best = 0;
    for (std::size_t i = 1; i + 1 < pts.size(); ++i)
      if (distance(pts[i], pts[i + 1]) > distance(pts[best], pts[best + 1])) best = i;
    return to_world(at, (pts[best] + pts[best + 1]) * 0.5);
  }
  return at.p;
}

void shape_boundary_samples(const ObstacleSpec& o, const Pose& at, std::vector<Vec2>& out) {
  out.clear();
  if (o.shape.kind == ShapeSpec::Kind::kWall) {
    const auto& pts = o.shape.points;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      out.push_back(to_world(at, pts[i]));
      if (i + 1 < pts.size()) out.push_back(to_world(at, (pts[i] + pts[i + 1]) * 0.5));
    }
    return;
  }
  std::vector<ShapePiece> pieces;
  shape_pieces(o, at, pieces);
  constexpr double kPull = 0.02;
  for (const ShapePiece& p : pieces) {
    if (p.is_circle) {
      for (int k = 0; k < 8; ++k) out.push_back(p.circle.c + unit(at.theta + k * kPi / 4.0) * (p.circle.r * (1.0 - kPull)));
      continue;
    }
    Vec2 m;
    for (const Vec2& v : p.polygon) m += v;
    m = m / static_cast<double>(p.polygon.size());
    for (std::size_t i = 0; i < p.polygon.size(); ++i) {
      const Vec2 v = p.polygon[i], w = p.polygon[(i + 1) % p.polygon.size()];
      out.push_back(v + (m - v) * kPull);
      const Vec2 mid = (v + w) * 0.5;
      out.push_back(mid + (m - mid) * kPull);
    }
  }
}

bool pieces_contain(const std::vector<ShapePiece>& pieces, Vec2 p) {
  for (const ShapePiece& s : pieces) {
    if (s.is_circle ? distance(p, s.circle.c) <= s.circle.r : convex_contains(s.polygon, p)) return true;
  }
  return false;
}

double pieces_point_distance(const std::vector<ShapePiece>& pieces, Vec2 p) {
  double best = std::numeric_limits<double>::infinity();
  for (const ShapePiece& s : pieces)
    best = std::min(best, s.is_circle ? std::max(0.0, distance(p, s.circle.c) - s.circle.r)
                                      : point_polygon_distance(s.polygon, p));
  return best;
}

bool pieces_overlap_box(const std::vector<ShapePiece>& pieces, const OrientedBox& box) {
  const std::vector<Vec2> bp = box_polygon(box);
  for (const ShapePiece& s : pieces) {
    if (s.is_circle ? box.distance_to(s.circle.c) <= s.circle.r : convex_overlap(s.polygon, bp)) return true;
  }
  return false;
}

double pieces_box_distance(const std::vector<ShapePiece>& pieces, const OrientedBox& box) {
  const std::vector<Vec2> bp = box_polygon(box);
  double best = std::numeric_limits<double>::infinity();
  for (const ShapePiece& s : pieces)
    best = std::min(best, s.is_circle ? std::max(0.0, box.distance_to(s.circle.c) - s.circle.r)
                                      : convex_distance(s.polygon, bp));
  return best;
}

bool GoalRegion::contains(const Pose& pose) const {
  const bool circle = !is_polygon && box.size.x == 0.0 && box.size.y == 0.0;
  const bool inside = is_polygon ? convex_contains(polygon, pose.p)
                      : circle   ? distance(pose.p, box.c) <= radius
                                 : box.contains(pose.p);
  if (!inside) return false;
  if (std::isnan(heading) || std::isnan(heading_tolerance)) return true;
  return std::abs(wrap_angle(pose.theta - heading)) <= heading_tolerance;
}

Vec2 GoalRegion::centre() const {
  if (!is_polygon) return box.c;
  Vec2 m;
  for (const Vec2& v : polygon) m += v;
  return polygon.empty() ? m : m / static_cast<double>(polygon.size());
}

}  // namespace occnav
