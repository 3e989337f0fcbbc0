// Perception under Assumption 1 of the paper: an obstacle is visible when its centre is within
// the sensor's range and field of view and the ray from the robot to that centre hits that
// obstacle first (other shapes and the boundary rule: see is_visible and SensorSpec). Visible obstacles are reported with their box, bounding circle and velocity.
#pragma once

#include <vector>

#include "occnav/planning/observation.hpp"
#include "occnav/sim/world.hpp"

namespace occnav {

class Perception {
 public:
  Perception(const SensorSpec& sensor, const World& world);
  // Fills `out` with the visible obstacles seen from `pose`, and `visible[i]` (resized to the
  // obstacle count) with each obstacle's visibility.
  void observe(const Pose& pose, std::vector<VisibleObstacle>& out, std::vector<char>& visible) const;
  // Visibility of one obstacle from `pose`: centre within range and within ±fov/2 of the
  // heading, and the segment from pose.p to the centre hits this obstacle first. A robot whose
  // centre is inside the box (in collision) sees it.
  // Any other shape, or any obstacle under VisibilityRule::kBoundary: a robot inside one of its
  // pieces sees it; otherwise it is seen when the segment to one of the rule's targets
  // (shape_reference_point, or each of shape_boundary_samples) is within range and field of view
  // and hits this obstacle first.
  bool is_visible(const Pose& pose, int obstacle) const;

 private:
  SensorSpec sensor_;
  const World& world_;
  bool sight_line_reaches(const Pose& pose, int obstacle, Vec2 target) const;

  mutable std::vector<int> candidates_;  // scratch of observe(): obstacles within range
  mutable std::vector<ShapePiece> pieces_;
  mutable std::vector<Vec2> samples_;
};

}  // namespace occnav
