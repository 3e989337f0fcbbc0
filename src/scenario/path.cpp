#include <limits>

#include "occnav/scenario/scenario.hpp"

namespace occnav {

PathProjection project_on_path(const std::vector<Vec2>& path, Vec2 p) {
  PathProjection best;
  if (path.size() < 2) return best;
  double best_dist = std::numeric_limits<double>::infinity();
  double s_acc = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Vec2 a = path[i], b = path[i + 1];
    const Vec2 ab = b - a;
    const double len = norm(ab);
    if (len <= 0.0) continue;
    const Vec2 t = ab / len;
    // Clamp to the segment, except past the ends of the whole path (extend the end segments).
    double u = dot(p - a, t);
    if (i > 0) u = std::max(u, 0.0);
    if (i + 2 < path.size()) u = std::min(u, len);
    const Vec2 q = a + t * u;
    const double dist = distance(p, q);
    if (dist < best_dist) {
      best_dist = dist;
      best.s = s_acc + u;
      best.d = cross(t, p - a);
      best.tangent = t;
    }
    s_acc += len;
  }
  return best;
}

Vec2 path_left_normal(const std::vector<Vec2>& path, Vec2 p) {
  return perp(project_on_path(path, p).tangent);
}

}  // namespace occnav
