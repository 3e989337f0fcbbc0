// Kinematic Ackermann (bicycle) car. It takes the planner's unicycle command (v, ω), turns ω into
// a steering angle δ = atan(ω·L / v) (held when v ≈ 0), and integrates at the physics rate with
// the speed, acceleration, steering-angle and steering-rate limits of RobotSpec.
//
// Kinematics are those of the rear-axle midpoint (its path has radius L / tan δ); the reported
// pose is the footprint centre, which sits L/2 ahead of the rear axle (midway between the axles).
#pragma once

#include "occnav/core/geometry.hpp"
#include "occnav/scenario/scenario.hpp"

namespace occnav {

struct VehicleState {
  Pose pose;             // footprint centre and heading
  Pose rear_axle;        // rear-axle midpoint and heading
  double v = 0.0;        // speed of the rear-axle midpoint along the heading, m/s
  double steer = 0.0;    // steering angle δ, rad
  double omega = 0.0;    // yaw rate v·tan δ / L, rad/s
  Vec2 velocity;         // world velocity of the footprint centre, m/s
  double accel = 0.0;    // longitudinal acceleration over the last step, m/s²
};

class AckermannVehicle {
 public:
  explicit AckermannVehicle(const RobotSpec& spec);
  // Places the car with its footprint centre at `pose`: at rest, or rolling straight ahead at `speed` (m/s; format 2's start.speed).
  void reset(const Pose& pose, double speed = 0.0);
  // Sets the command: target speed from v, target steering from ω (both saturated at the limits).
  // δ comes from the commanded v (the curvature ω/v the planner asked for), not the current speed.
  void set_command(double v_cmd, double omega_cmd);
  // Sets the command directly as speed and steering angle (saturated).
  void set_speed_steer(double v_cmd, double steer_cmd);
  // Advances by dt seconds: speed toward its target within the accel/decel limits (max_accel when
  // |v| grows, max_decel when it shrinks), steering toward its target within the rate limit, then
  // exact integration of the bicycle arc over dt: distance (v0 + v1)/2·dt (constant acceleration)
  // on the curvature tan δ1 / L of the step's final steering angle.
  void step(double dt);

  const VehicleState& state() const { return state_; }
  // The footprint as an oriented box.
  OrientedBox footprint() const;
  // Steering angle that yields yaw rate ω at speed v, atan(ω·L / v), not yet saturated; when
  // |v| < 1 mm/s the ratio means nothing and the current angle is returned (held).
  double steer_for(double v, double omega) const;

 private:
  RobotSpec spec_;
  VehicleState state_;
  double v_target_ = 0.0;
  double steer_target_ = 0.0;
};

}  // namespace occnav
