// The footprint models; see footprint.hpp.
#include "occnav/planning/footprint.hpp"

#include <algorithm>
#include <cmath>

namespace occnav {

const char* to_string(FootprintModel m) { return m == FootprintModel::kCapsule ? "capsule" : "circle"; }

bool footprint_from_string(const std::string& name, FootprintModel& out) {
  if (name == "circle") out = FootprintModel::kCircle;
  else if (name == "capsule") out = FootprintModel::kCapsule;
  else return false;
  return true;
}

double BodyShape::distance(const Pose& pose, const Vec2& c) const {
  const Vec2 h{std::cos(pose.theta), std::sin(pose.theta)};
  const double along = std::clamp(dot(c - pose.p, h), offset - half_length, offset + half_length);
  return occnav::distance(pose.p + h * along, c) - radius;
}

BodyShape body_shape(const RobotSpec& robot, FootprintModel model) {
  if (model == FootprintModel::kCapsule && robot.length > robot.width) return {0.5 * robot.length, 0.5 * robot.width};
  return {0.0, robot.bounding_radius()};
}

}  // namespace occnav
