// Perception under Assumption 1 of the paper: an obstacle is visible when its centre is within
// the sensor's range and field of view and the ray from the robot to that centre hits that
// obstacle first. Visible obstacles are reported with their box, bounding circle and velocity.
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
  bool is_visible(const Pose& pose, int obstacle) const;

 private:
  SensorSpec sensor_;
  const World& world_;
  mutable std::vector<int> candidates_;  // scratch of observe(): obstacles within range
};

}  // namespace occnav
