// Hiding room along tangent lines; see hiding_room.hpp.
#include "occnav/planning/hiding_room.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace occnav {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Parameter interval [t0, t1] of the ray o + t·d (|d| = 1) inside the box; t0 > t1 when it misses.
void ray_box(const OrientedBox& b, Vec2 o, Vec2 d, double& t0, double& t1) {
  const Vec2 q = rotate(o - b.c, -b.yaw);
  const Vec2 u = rotate(d, -b.yaw);
  const Vec2 h = b.half();
  t0 = -kInf;
  t1 = kInf;
  const double qs[2] = {q.x, q.y}, us[2] = {u.x, u.y}, hs[2] = {h.x, h.y};
  for (int a = 0; a < 2; ++a) {
    if (std::abs(us[a]) < 1e-15) {
      if (std::abs(qs[a]) > hs[a]) {
        t0 = 1.0;
        t1 = 0.0;
        return;
      }
      continue;
    }
    double lo = (-hs[a] - qs[a]) / us[a], hi = (hs[a] - qs[a]) / us[a];
    if (lo > hi) std::swap(lo, hi);
    t0 = std::max(t0, lo);
    t1 = std::min(t1, hi);
  }
}

// The same for a circle.
void ray_circle(Vec2 c, double r, Vec2 o, Vec2 d, double& t0, double& t1) {
  const Vec2 w = o - c;
  const double b = dot(w, d), cc = dot(w, w) - r * r, disc = b * b - cc;
  if (disc <= 0.0) {
    t0 = 1.0;
    t1 = 0.0;
    return;
  }
  const double s = std::sqrt(disc);
  t0 = -b - s;
  t1 = -b + s;
}

// First entry ≥ from of the ray into [t0, t1] over a positive length; `until` if none earlier.
double first_entry(double t0, double t1, double from, double until) {
  const double lo = std::max(t0, from);
  if (t1 - lo <= 1e-9) return until;  // missed, touched, or behind `from`
  return std::min(lo, until);
}

}  // namespace

double hiding_clearance(const std::vector<VisibleObstacle>& obstacles, Vec2 p) {
  double best = kInf;
  for (const VisibleObstacle& o : obstacles) {
    if (o.parts.empty()) {
      best = std::min(best, o.box.distance_to(p));
      continue;
    }
    for (const ObstaclePart& part : o.parts) {
      if (part.kind == ObstaclePart::Kind::kBox) best = std::min(best, part.box.distance_to(p));
      if (part.kind == ObstaclePart::Kind::kCircle)
        best = std::min(best, std::max(0.0, distance(p, part.box.c) - part.bound_r));
    }
  }
  return best;
}

double hiding_line_stop(const OccludedRegion& region, int j, const std::vector<VisibleObstacle>& obstacles,
                        double from, double until) {
  const Vec2 o = region.apex, d = region.direction[j];
  double stop = until;
  double t0 = 0.0, t1 = 0.0;
  for (const VisibleObstacle& ob : obstacles) {
    if (ob.parts.empty()) {
      ray_box(ob.box, o, d, t0, t1);
      stop = first_entry(t0, t1, from, stop);
      continue;
    }
    for (const ObstaclePart& part : ob.parts) {
      if (part.kind == ObstaclePart::Kind::kBox) ray_box(part.box, o, d, t0, t1);
      else if (part.kind == ObstaclePart::Kind::kCircle) ray_circle(part.box.c, part.bound_r, o, d, t0, t1);
      else continue;
      stop = first_entry(t0, t1, from, stop);
    }
  }
  return stop;
}

double next_hiding_point(const OccludedRegion& region, int j, const std::vector<VisibleObstacle>& obstacles,
                         double r_in, double from, double stop) {
  double a = from;
  while (a < stop) {
    const double c = hiding_clearance(obstacles, region.apex + region.direction[j] * a);
    if (c >= r_in) return a;
    // clearance is 1-Lipschitz along the line: nothing before a + (r_in − c) has room.
    a += std::max(r_in - c, kHidingStep);
  }
  return -1.0;
}

}  // namespace occnav
