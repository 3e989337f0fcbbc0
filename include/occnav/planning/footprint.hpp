// The robot's footprint in the keep-out constraints of eqs. (Gobs) and (Grisk). The paper treats
// the robot as one circle about its centre, of the bounding radius ½·√(L² + W²): a car of
// 4.5 × 1.6 m then needs a 2.4 m keep-out radius on every side and does not fit a 3.5 m lane.
// A capsule — the axis segment from −L/2 to +L/2 along the heading swept by a disc of radius W/2 —
// contains the L × W rectangle, is exact along both sides, and reaches W/2 beyond the front and
// the back. Each obstacle or risk circle stays one solver constraint: the distance from its centre
// to the axis segment must exceed its radius + W/2 + margin (solver::MovingCircle::
// body_half_length = L/2).
#pragma once

#include <string>

#include "occnav/scenario/scenario.hpp"

namespace occnav {

enum class FootprintModel {
  kCircle,   // the bounding circle (paper)
  kCapsule,  // axis segment ±L/2 swept by a disc of radius W/2
};

// The parameter value ("circle", "capsule") of a model, and back (false for an unknown name).
const char* to_string(FootprintModel m);
bool footprint_from_string(const std::string& name, FootprintModel& out);

struct BodyShape {
  double half_length = 0.0;  // half-length of the axis segment, m (0: a circle)
  double radius = 0.0;       // radius swept along it, m
  // Where the segment's midpoint (the footprint centre) lies ahead of the pose the shape is placed
  // at, m: 0 when that pose is the footprint centre; half the wheelbase when it is the rear axle,
  // the point of a car that moves as a unicycle (plan_point = rear_axle, branch_common.hpp).
  double offset = 0.0;

  // Distance from point `c` to the shape of a robot at `pose`, m (negative inside; the distance
  // to the axis segment {pose.p + σ·h : offset − half_length ≤ σ ≤ offset + half_length} less the
  // radius).
  double distance(const Pose& pose, const Vec2& c) const;
};

// The shape of `robot` under `model`: kCircle {0, bounding radius}; kCapsule {L/2, W/2} (a robot
// wider than long: its width's capsule across is not modelled, the circle is used).
BodyShape body_shape(const RobotSpec& robot, FootprintModel model);

}  // namespace occnav
