// Perception under Assumption 1: an obstacle whose centre is not visible is occluded.
#include "occnav/sim/perception.hpp"

#include <cmath>

namespace occnav {

Perception::Perception(const SensorSpec& sensor, const World& world) : sensor_(sensor), world_(world) {}

bool Perception::is_visible(const Pose& pose, int obstacle) const {
  const OrientedBox box = world_.obstacle_box(obstacle);
  const Vec2 centre = box.c;
  const Vec2 d = centre - pose.p;
  const double dist = norm(d);
  // The robot's centre inside the box: it is in contact, and sees it (a ray starting inside a
  // box would not report that box).
  if (box.contains(pose.p)) return true;
  // Range and field of view, both on the centre.
  if (dist > sensor_.range) return false;
  if (std::abs(wrap_angle(std::atan2(d.y, d.x) - pose.theta)) > 0.5 * sensor_.fov) return false;
  // Line of sight: the segment to the centre must hit this obstacle before any other.
  return world_.ray_cast(pose.p, centre).obstacle == obstacle;
}

void Perception::observe(const Pose& pose, std::vector<VisibleObstacle>& out, std::vector<char>& visible) const {
  const int n = world_.obstacle_count();
  out.clear();
  visible.assign(static_cast<std::size_t>(n), 0);
  // Only obstacles whose bounding box comes within range can have their centre within range (or
  // contain the robot); the rest are not visible. Candidates come in index order, as before.
  world_.obstacles_near(pose.p, sensor_.range + 1e-6, candidates_);  // margin: rounding of the box bound
  for (const int i : candidates_) {
    if (!is_visible(pose, i)) continue;
    visible[static_cast<std::size_t>(i)] = 1;
    const OrientedBox box = world_.obstacle_box(i);
    out.push_back({i, box, box.bounding_circle(), world_.obstacle_velocity(i)});
  }
}

}  // namespace occnav
