// Constant-velocity prediction of visible obstacles (docs/DESIGN.md §3: visible movers are given with
// their current velocity; prediction is constant velocity). Static obstacles have velocity 0, so
// the same calls serve both. `t` is the time ahead of the observation, s (e.g. k·dt for step k).
#pragma once

#include <cstddef>
#include <vector>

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

// Time after which a moving obstacle, going on at its velocity, would first touch another visible
// obstacle that stands still, within `horizon` seconds; +inf when it touches none in that time
// (or does not move). The prediction then holds it there: solid obstacles do not pass through one
// another, and in a lane lined with blocks a constant velocity would otherwise send a crossing
// mover through the row on the far side and close the whole lane for the horizon (ours; the
// CMPC family's parameter predict_stop). Found by moving the box in steps of kStopStep along its
// path (boxes and box parts of the other obstacles, separating axes); the time returned is that of
// the last step clear of contact.
inline constexpr double kStopStep = 0.05;  // m
double stop_time(const std::vector<VisibleObstacle>& obstacles, std::size_t mover, double horizon);

}  // namespace occnav
