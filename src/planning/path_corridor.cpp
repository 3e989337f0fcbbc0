// The reference path's soft corridor; see path_corridor.hpp.
#include "occnav/planning/path_corridor.hpp"

#include <algorithm>
#include <cmath>

#include "occnav/planning/polyline.hpp"

namespace occnav {

std::vector<Vec2> round_corners(const std::vector<Vec2>& path, double radius) {
  if (path.size() < 3 || !(radius > 0.0)) return path;
  std::vector<Vec2> out;
  out.push_back(path.front());
  for (std::size_t k = 1; k + 1 < path.size(); ++k) {
    const Vec2 a = path[k - 1], b = path[k], c = path[k + 1];
    const double l1 = distance(a, b), l2 = distance(b, c);
    if (!(l1 > 1e-9) || !(l2 > 1e-9)) {
      out.push_back(b);
      continue;
    }
    const Vec2 u1 = (b - a) / l1, u2 = (c - b) / l2;
    const double turn = std::atan2(cross(u1, u2), dot(u1, u2));  // signed, (−π, π]
    const double half = 0.5 * std::abs(turn);
    if (half < 1e-6 || half > 0.5 * kPi - 1e-6) {  // straight on, or a reversal: keep the corner
      out.push_back(b);
      continue;
    }
    const double tangent = std::min({radius * std::tan(half), 0.5 * l1, 0.5 * l2});
    const double r = tangent / std::tan(half);
    const Vec2 from = b - u1 * tangent;
    const double side = turn > 0.0 ? 1.0 : -1.0;  // left turn: the centre on the left
    const Vec2 centre = from + perp(u1) * (side * r);
    const int pieces = std::max(1, static_cast<int>(std::ceil(std::abs(turn) / (10.0 * kPi / 180.0))));
    const Vec2 r0 = from - centre;
    for (int i = 0; i <= pieces; ++i) {
      const double phi = turn * i / pieces;
      const double cs = std::cos(phi), sn = std::sin(phi);
      out.push_back(centre + Vec2{cs * r0.x - sn * r0.y, sn * r0.x + cs * r0.y});
    }
  }
  out.push_back(path.back());
  return out;
}

bool PathCorridor::applies(const std::vector<Vec2>* path) const {
  return params_.half_width > 0.0 && params_.weight > 0.0 && path != nullptr && path->size() >= 3;
}

void PathCorridor::update_progress(const std::vector<Vec2>& path, Vec2 robot, bool first) {
  if (first || rounded_.empty()) {
    rounded_ = round_corners(path, params_.corner_radius);
    progress_ = polyline_project(rounded_, robot, 1.0, 0.0);  // lo > hi: the whole path
    return;
  }
  progress_ =
      std::max(progress_, polyline_project(rounded_, robot, progress_ - 1.0, progress_ + params_.progress_window));
}

KeepInHalfPlane PathCorridor::row(Vec2 q, double reach) const {
  if (rounded_.size() < 2) return {};
  const double s = polyline_project(rounded_, q, std::max(0.0, progress_ - 1.0), progress_ + std::max(reach, 0.0));
  Vec2 r, normal;
  polyline_frame_at(rounded_, s, r, normal);
  const Vec2 off = q - r;
  const double d = norm(off);
  if (!(d >= 1e-3)) return {};
  const Vec2 a = off / d;
  return {a, -dot(a, r) - params_.half_width};
}

}  // namespace occnav
