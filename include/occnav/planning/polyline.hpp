// Arc-length geometry of a polyline (a reference path): its length, the projection of a point,
// the point and normal at an arc length, the distance to it. Used by the guidance planner's path
// following, the path corridor and the control tree's path distance.
#pragma once

#include <vector>

#include "occnav/core/geometry.hpp"

namespace occnav {

// Total length of the polyline, m (0 for fewer than two points).
double polyline_length(const std::vector<Vec2>& path);

// Arc length of the projection of `p` on the polyline, searched among the segments that overlap
// the arc-length window [lo, hi] (the whole path when lo > hi), the projection clamped to the
// window; 0 for a path of fewer than two points.
double polyline_project(const std::vector<Vec2>& path, Vec2 p, double lo, double hi);

// Point and left unit normal of the polyline at arc length s (clamped to its ends); the last
// point and (0, 1) when it has no segment of positive length.
void polyline_frame_at(const std::vector<Vec2>& path, double s, Vec2& point, Vec2& normal);

// Distance from `p` to the polyline (to its only point when it has one), m; +inf when empty.
double distance_to_polyline(const std::vector<Vec2>& path, Vec2 p);

}  // namespace occnav
