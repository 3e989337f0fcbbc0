// Hiding room along tangent lines; see hiding_room.hpp.
#include "occnav/planning/hiding_room.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace occnav {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Parameter interval [t0, t1] of the ray o + t·d (|d| = 1) inside a circle; t0 > t1 when it misses.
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

double ray_obstacle_entry(Vec2 o, Vec2 d, const VisibleObstacle& ob, double from, double until) {
  double t0 = 0.0, t1 = 0.0;
  if (ob.parts.empty()) {
    line_box_interval(o, d, ob.box, t0, t1);
    return first_entry(t0, t1, from, until);
  }
  double stop = until;
  for (const ObstaclePart& part : ob.parts) {
    if (part.kind == ObstaclePart::Kind::kBox) line_box_interval(o, d, part.box, t0, t1);
    else if (part.kind == ObstaclePart::Kind::kCircle) ray_circle(part.box.c, part.bound_r, o, d, t0, t1);
    else continue;
    stop = first_entry(t0, t1, from, stop);
  }
  return stop;
}

double ray_obstacle_entry(Vec2 o, Vec2 d, const std::vector<VisibleObstacle>& obstacles, double from, double until) {
  double stop = until;
  for (const VisibleObstacle& ob : obstacles) stop = ray_obstacle_entry(o, d, ob, from, stop);
  return stop;
}

double hiding_line_stop(const OccludedRegion& region, int j, const std::vector<VisibleObstacle>& obstacles,
                        double from, double until) {
  return ray_obstacle_entry(region.apex, region.room_dir[j], obstacles, from, until);
}

double next_hiding_point(const OccludedRegion& region, int j, const std::vector<VisibleObstacle>& obstacles,
                         double r_in, double from, double stop) {
  double a = from;
  while (a < stop) {
    const double c = hiding_clearance(obstacles, region.apex + region.room_dir[j] * a);
    if (c >= r_in) return a;
    // clearance is 1-Lipschitz along the line: nothing before a + (r_in − c) has room.
    a += std::max(r_in - c, kHidingStep);
  }
  return -1.0;
}

void set_shadow_rays(const Observation& obs, OccludedRegion& reg) {
  for (int j = 0; j < 2; ++j) {
    reg.room_dir[j] = reg.direction[j];
    reg.room_start[j] = reg.lines.length;
  }
  const int k = reg.obstacle_index;
  if (k < 0 || k >= static_cast<int>(obs.obstacles.size())) return;
  const VisibleObstacle& o = obs.obstacles[static_cast<std::size_t>(k)];
  if (!o.parts.empty() || std::abs(o.bound.r - reg.occluder.r) > 1e-12 || distance(o.bound.c, reg.occluder.c) > 1e-12)
    return;  // another shape, or one piece of an elongated box's cover: the tangent lines
  Vec2 corners[4];
  o.box.corners(corners);
  const double bearing = std::atan2(o.box.c.y - reg.apex.y, o.box.c.x - reg.apex.x);
  double hi = -kPi, lo = kPi;
  int i_hi = 0, i_lo = 0;
  for (int i = 0; i < 4; ++i) {
    const Vec2 d = corners[i] - reg.apex;
    const double a = wrap_angle(std::atan2(d.y, d.x) - bearing);
    if (a > hi) hi = a, i_hi = i;
    if (a < lo) lo = a, i_lo = i;
  }
  // Line 1 is the β + α side (counter-clockwise), line 2 the β − α side.
  const int idx[2] = {i_hi, i_lo};
  for (int j = 0; j < 2; ++j) {
    const Vec2 d = corners[idx[j]] - reg.apex;
    const double len = norm(d);
    if (len <= 1e-9) return;
    reg.room_dir[j] = d * (1.0 / len);
    reg.room_start[j] = len;
  }
}

}  // namespace occnav
