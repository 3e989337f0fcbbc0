// Perception under Assumption 1: an obstacle whose centre is not visible is occluded.
#include "occnav/sim/perception.hpp"

#include <cmath>

namespace occnav {

Perception::Perception(const SensorSpec& sensor, const World& world) : sensor_(sensor), world_(world) {}

bool Perception::sight_line_reaches(const Pose& pose, int obstacle, Vec2 target) const {
  const Vec2 d = target - pose.p;
  if (norm(d) > sensor_.range) return false;
  if (std::abs(wrap_angle(std::atan2(d.y, d.x) - pose.theta)) > 0.5 * sensor_.fov) return false;
  return world_.ray_cast(pose.p, target).obstacle == obstacle;
}

bool Perception::is_visible(const Pose& pose, int obstacle) const {
  if (!world_.obstacle_is_box(obstacle) || sensor_.visibility == VisibilityRule::kBoundary) {
    // Any shape: inside it (in contact) sees it; otherwise the rule's sight-line targets.
    world_.obstacle_pieces(obstacle, pieces_);
    if (pieces_contain(pieces_, pose.p)) return true;
    const ObstacleSpec& spec = world_.obstacle_spec(obstacle);
    const Pose at = world_.obstacle_pose(obstacle);
    if (sensor_.visibility == VisibilityRule::kCentre) return sight_line_reaches(pose, obstacle, shape_reference_point(spec, at));
    shape_boundary_samples(spec, at, samples_);
    for (const Vec2& q : samples_)
      if (sight_line_reaches(pose, obstacle, q)) return true;
    return false;
  }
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
    if (!world_.obstacle_is_box(i)) {
      // Any other shape: its pieces, for the planners' circle covers (observation.hpp).
      world_.obstacle_pieces(i, pieces_);
      for (const ShapePiece& p : pieces_) out.back().parts.push_back({p.box, p.bound_r});
    }
  }
}

}  // namespace occnav
