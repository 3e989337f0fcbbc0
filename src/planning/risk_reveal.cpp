// Risk circles that end where the plan sees them; see risk_reveal.hpp.
#include "occnav/planning/risk_reveal.hpp"

#include <cmath>

#include "occnav/planning/hiding_room.hpp"

namespace occnav {

bool point_in_view(const Observation& obs, const SightPose& from, Vec2 c, int first) {
  const Vec2 rel = c - from.p;
  const double dist = norm(rel);
  if (!(dist <= obs.sensor.range)) return false;  // also NaN
  if (dist < 1e-9) return true;
  if (obs.sensor.fov < 2.0 * kPi - 1e-9 &&
      std::abs(wrap_angle(std::atan2(rel.y, rel.x) - from.theta)) > 0.5 * obs.sensor.fov)
    return false;
  const Vec2 d = rel * (1.0 / dist);
  const int n = static_cast<int>(obs.obstacles.size());
  if (first >= 0 && first < n && ray_obstacle_entry(from.p, d, obs.obstacles[static_cast<std::size_t>(first)], 0.0, dist) < dist)
    return false;
  for (int i = 0; i < n; ++i)
    if (i != first && ray_obstacle_entry(from.p, d, obs.obstacles[static_cast<std::size_t>(i)], 0.0, dist) < dist)
      return false;
  return true;
}

int first_state_seeing(const Observation& obs, Vec2 c, int first, const SightPose* path, int n) {
  for (int k = 1; k <= n; ++k)
    if (point_in_view(obs, path[k - 1], c, first)) return k;
  return n + 1;
}

}  // namespace occnav
