// Stop of a mover at the obstacle in its way; see prediction.hpp.
#include "occnav/planning/prediction.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace occnav {

double stop_time(const std::vector<VisibleObstacle>& obstacles, std::size_t mover, double horizon) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const VisibleObstacle& m = obstacles[mover];
  const double speed = norm(m.velocity);
  if (!(speed > 1e-9) || !(horizon > 0.0) || !m.parts.empty()) return kInf;
  const Vec2 d = m.velocity * (1.0 / speed);
  const double reach = speed * horizon;
  // Candidates: standing boxes whose bounding circle comes within the mover's of its path.
  thread_local std::vector<OrientedBox> boxes;
  boxes.clear();
  const auto near_path = [&](Vec2 c, double r) {
    const double along = std::clamp(dot(c - m.box.c, d), 0.0, reach);
    return distance(c, m.box.c + d * along) <= r + m.bound.r;
  };
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const VisibleObstacle& o = obstacles[i];
    if (i == mover || norm(o.velocity) > 1e-9) continue;
    if (o.parts.empty()) {
      if (near_path(o.bound.c, o.bound.r)) boxes.push_back(o.box);
      continue;
    }
    for (const ObstaclePart& part : o.parts)
      if (part.kind == ObstaclePart::Kind::kBox && near_path(part.box.c, part.bound_r)) boxes.push_back(part.box);
  }
  // Not those it already touches: they are beside it, not in its way.
  boxes.erase(std::remove_if(boxes.begin(), boxes.end(), [&](const OrientedBox& b) { return boxes_overlap(m.box, b); }),
              boxes.end());
  if (boxes.empty()) return kInf;
  OrientedBox moved = m.box;
  for (double s = kStopStep; s <= reach + 1e-12; s += kStopStep) {
    moved.c = m.box.c + d * s;
    for (const OrientedBox& b : boxes)
      if (boxes_overlap(moved, b)) return (s - kStopStep) / speed;
  }
  return kInf;
}

}  // namespace occnav
