// Constant-velocity prediction of visible obstacles (docs/DESIGN.md §3: visible movers are given with
// their current velocity; prediction is constant velocity). Static obstacles have velocity 0, so
// the same calls serve both. `t` is the time ahead of the observation, s (e.g. k·dt for step k).
#pragma once

#include "occnav/core/geometry.hpp"
#include "occnav/planning/observation.hpp"

namespace occnav {

// Centre of the obstacle t seconds ahead: c + v·t, m.
inline Vec2 predict_position(const VisibleObstacle& o, double t) { return o.box.c + o.velocity * t; }

// Bounding circle t seconds ahead (same radius, moved centre), as eq. (Gobs) uses it.
inline Circle predict_bound(const VisibleObstacle& o, double t) { return {predict_position(o, t), o.bound.r}; }

// Box t seconds ahead (translated, yaw unchanged: movers translate laterally without turning).
inline OrientedBox predict_box(const VisibleObstacle& o, double t) {
  OrientedBox b = o.box;
  b.c = predict_position(o, t);
  return b;
}

}  // namespace occnav
