// The reference path with rounded corners, for the lateral metrics (see path_frame.hpp).
#include "occnav/scenario/path_frame.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace occnav {

PathFrame::PathFrame(const std::vector<Vec2>& path, double corner_radius) {
  // The polyline's segments, zero-length ones dropped (project_on_path skips them too).
  struct Segment {
    Vec2 a, b, t;
    double len;
  };
  std::vector<Segment> segs;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Vec2 ab = path[i + 1] - path[i];
    const double len = norm(ab);
    if (len > 0.0) segs.push_back({path[i], path[i + 1], ab / len, len});
  }
  if (segs.empty()) return;

  // One fillet per corner: tangent length L = R·tan(|φ|/2) with φ the turn angle, at most half of
  // either adjacent segment (the radius shrinks to L / tan(|φ|/2) when it is cut).
  const std::size_t n = segs.size();
  std::vector<double> trim_start(n, 0.0), trim_end(n, 0.0);
  std::vector<Arc> corner(n > 1 ? n - 1 : 0);
  std::vector<bool> has_arc(corner.size(), false);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Vec2 t1 = segs[i].t, t2 = segs[i + 1].t;
    const double phi = std::atan2(cross(t1, t2), dot(t1, t2));
    const double half = std::min(std::abs(phi), kPi - 1e-6) / 2.0;
    if (half < 1e-9 || corner_radius <= 0.0) continue;  // no turn: the legs simply meet
    const double tan_half = std::tan(half);
    const double len = std::min({corner_radius * tan_half, segs[i].len / 2.0, segs[i + 1].len / 2.0});
    if (len <= 0.0) continue;
    trim_end[i] = len;
    trim_start[i + 1] = len;
    Arc arc;
    arc.turn = phi > 0.0 ? 1.0 : -1.0;
    arc.radius = len / tan_half;
    const Vec2 from_pt = segs[i].b - t1 * len, to_pt = segs[i + 1].a + t2 * len;
    arc.centre = from_pt + perp(t1) * (arc.radius * arc.turn);
    arc.from = (from_pt - arc.centre) / arc.radius;
    arc.to = (to_pt - arc.centre) / arc.radius;
    corner[i] = arc;
    has_arc[i] = true;
  }
  for (std::size_t i = 0; i < n; ++i) {
    Leg leg;
    leg.t = segs[i].t;
    leg.a = segs[i].a + leg.t * trim_start[i];
    leg.b = segs[i].b - leg.t * trim_end[i];
    leg.len = std::max(0.0, segs[i].len - trim_start[i] - trim_end[i]);
    leg.open_start = i == 0;
    leg.open_end = i + 1 == n;
    if (i < corner.size() && has_arc[i]) {
      leg.arc_after = static_cast<int>(arcs_.size());
      arcs_.push_back(corner[i]);
    }
    legs_.push_back(leg);
  }
}

std::vector<Vec2> PathFrame::polyline(double max_chord_angle) const {
  std::vector<Vec2> out;
  const auto add = [&out](Vec2 p) {
    if (out.empty() || !(out.back() == p)) out.push_back(p);
  };
  for (const Leg& leg : legs_) {
    add(leg.a);
    add(leg.b);
    if (leg.arc_after < 0) continue;
    const Arc& arc = arcs_[static_cast<std::size_t>(leg.arc_after)];
    const double sweep = std::atan2(cross(arc.from, arc.to), dot(arc.from, arc.to));  // signed
    const int pieces = std::max(1, static_cast<int>(std::ceil(std::abs(sweep) / std::max(max_chord_angle, 1e-3))));
    // The interior points; the arc's ends are this leg's b and the next leg's a.
    for (int i = 1; i < pieces; ++i) {
      const double phi = sweep * i / pieces, c = std::cos(phi), sn = std::sin(phi);
      add(arc.centre + Vec2{c * arc.from.x - sn * arc.from.y, sn * arc.from.x + c * arc.from.y} * arc.radius);
    }
  }
  return out;
}

Vec2 PathFrame::tangent(Vec2 p) const {
  Vec2 best{1.0, 0.0};
  double best_dist = std::numeric_limits<double>::infinity();
  // Straight legs, clamped to their ends except past the path's own ends (as project_on_path).
  for (const Leg& leg : legs_) {
    double u = dot(p - leg.a, leg.t);
    if (!leg.open_start) u = std::max(u, 0.0);
    if (!leg.open_end) u = std::min(u, leg.len);
    const double dist = distance(p, leg.a + leg.t * u);
    if (dist < best_dist) {
      best_dist = dist;
      best = leg.t;
    }
  }
  // Arcs: only points within the arc's sector project onto it (elsewhere a leg end is nearer).
  for (const Arc& arc : arcs_) {
    const Vec2 v = p - arc.centre;
    const double r = norm(v);
    if (r <= 1e-12) continue;
    if (arc.turn * cross(arc.from, v) < 0.0 || arc.turn * cross(v, arc.to) < 0.0) continue;
    const double dist = std::abs(r - arc.radius);
    if (dist < best_dist) {
      best_dist = dist;
      best = perp(v / r) * arc.turn;
    }
  }
  return best;
}

}  // namespace occnav
