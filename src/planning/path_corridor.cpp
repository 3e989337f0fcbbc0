// The reference path's soft corridor; see path_corridor.hpp.
#include "occnav/planning/path_corridor.hpp"

#include <algorithm>

#include "occnav/planning/polyline.hpp"

namespace occnav {

bool PathCorridor::applies(const std::vector<Vec2>* path) const {
  return params_.half_width > 0.0 && params_.weight > 0.0 && path != nullptr && path->size() >= 3;
}

void PathCorridor::update_progress(const std::vector<Vec2>& path, Vec2 robot, bool first) {
  if (first || !rounded_ready_) {
    rounded_ = PathFrame(path, params_.corner_radius).polyline(kCorridorChordAngle);
    rounded_ready_ = true;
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
