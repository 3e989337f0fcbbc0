// Arc-length geometry of a polyline; see polyline.hpp.
#include "occnav/planning/polyline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace occnav {

double polyline_length(const std::vector<Vec2>& path) {
  double L = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) L += distance(path[k - 1], path[k]);
  return L;
}

double polyline_project(const std::vector<Vec2>& path, Vec2 p, double lo, double hi) {
  double best_s = 0.0, best_d2 = std::numeric_limits<double>::infinity(), s0 = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const Vec2 a = path[k - 1], ab = path[k] - a;
    const double len = norm(ab);
    const double s1 = s0 + len;
    if (lo > hi || (s1 >= lo && s0 <= hi)) {
      double t = len > 0.0 ? std::clamp(dot(p - a, ab) / (len * len), 0.0, 1.0) : 0.0;
      if (lo <= hi) t = std::clamp(t, len > 0.0 ? (lo - s0) / len : 0.0, len > 0.0 ? (hi - s0) / len : 1.0);
      t = std::clamp(t, 0.0, 1.0);
      const double d2 = squared_norm(p - (a + ab * t));
      if (d2 < best_d2) best_d2 = d2, best_s = s0 + t * len;
    }
    s0 = s1;
  }
  return best_s;
}

void polyline_frame_at(const std::vector<Vec2>& path, double s, Vec2& point, Vec2& normal) {
  double s0 = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const Vec2 ab = path[k] - path[k - 1];
    const double len = norm(ab);
    if ((s <= s0 + len || k + 1 == path.size()) && len > 0.0) {
      const double t = std::clamp((s - s0) / len, 0.0, 1.0);
      point = path[k - 1] + ab * t;
      normal = perp(ab / len);
      return;
    }
    s0 += len;
  }
  point = path.empty() ? Vec2{} : path.back();
  normal = {0.0, 1.0};
}

double distance_to_polyline(const std::vector<Vec2>& path, Vec2 p) {
  if (path.empty()) return std::numeric_limits<double>::infinity();
  double best = distance(p, path.front());
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Vec2 a = path[i - 1], ab = path[i] - path[i - 1];
    const double len2 = squared_norm(ab);
    const double t = len2 > 0.0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, distance(p, a + ab * t));
  }
  return best;
}

}  // namespace occnav
