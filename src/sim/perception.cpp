// Perception under Assumption 1: an obstacle whose centre is not visible is occluded.
#include "occnav/sim/perception.hpp"

#include <algorithm>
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
  // The robot's centre inside the box: it is in contact, and sees it (a ray starting inside a
  // box would not report that box). Otherwise range, field of view and line of sight, all on
  // the centre.
  if (box.contains(pose.p)) return true;
  return sight_line_reaches(pose, obstacle, box.c);
}

void Perception::observe(const Pose& pose, std::vector<VisibleObstacle>& out, std::vector<char>& visible) const {
  const int n = world_.obstacle_count();
  // `out`'s elements are overwritten in place, so the `parts` of an obstacle of another shape
  // keep their capacity from one control step to the next (no allocation while the visible set
  // does not shrink below it).
  std::size_t used = 0;
  visible.assign(static_cast<std::size_t>(n), 0);
  // Only obstacles whose bounding box comes within range can have their centre within range (or
  // contain the robot); the rest are not visible. Candidates come in index order, as before.
  world_.obstacles_near(pose.p, sensor_.range + 1e-6, candidates_);  // margin: rounding of the box bound
  for (const int i : candidates_) {
    if (!is_visible(pose, i)) continue;
    visible[static_cast<std::size_t>(i)] = 1;
    const OrientedBox box = world_.obstacle_box(i);
    if (used == out.size()) out.emplace_back();
    VisibleObstacle& o = out[used++];
    o.id = i;
    o.box = box;
    o.bound = box.bounding_circle();
    o.velocity = world_.obstacle_velocity(i);
    o.parts.clear();
    if (!world_.obstacle_is_box(i)) {
      // Any other shape: its pieces, for the planners' circle covers (observation.hpp), as far
      // as the sensor reaches: a piece longer than kMaxPartLength (a long wall segment) is cut
      // into equal parts along its length, and parts farther than the range are left out.
      constexpr double kMaxPartLength = 2.0;  // m
      world_.obstacle_pieces(i, pieces_);
      for (const ShapePiece& p : pieces_) {
        const double len = std::max(p.box.size.x, p.box.size.y);
        // A four-cornered piece with its bounding box's area is that box.
        const bool rectangle = !p.is_circle && p.polygon.size() == 4 &&
                               std::abs(std::abs(polygon_signed_area(p.polygon)) - p.box.size.x * p.box.size.y) <=
                                   1e-9 * std::max(1.0, p.box.size.x * p.box.size.y);
        const ObstaclePart::Kind kind = p.is_circle   ? ObstaclePart::Kind::kCircle
                                        : rectangle   ? ObstaclePart::Kind::kBox
                                                      : ObstaclePart::Kind::kPolygon;
        if (p.is_circle || len <= kMaxPartLength) {
          if (p.box.distance_to(pose.p) <= sensor_.range) o.parts.push_back({p.box, p.bound_r, kind});
          continue;
        }
        const int cuts = static_cast<int>(std::ceil(len / kMaxPartLength));
        const bool along_x = p.box.size.x >= p.box.size.y;
        const Vec2 axis = unit(along_x ? p.box.yaw : p.box.yaw + 0.5 * kPi);
        const double piece = len / cuts;
        for (int k = 0; k < cuts; ++k) {
          OrientedBox b = p.box;
          b.c = p.box.c + axis * (-0.5 * len + (k + 0.5) * piece);
          (along_x ? b.size.x : b.size.y) = piece;
          if (b.distance_to(pose.p) <= sensor_.range) o.parts.push_back({b, b.bounding_radius(), kind});
        }
      }
    }
  }
  out.resize(used);
}

}  // namespace occnav
