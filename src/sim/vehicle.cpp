// Kinematic Ackermann (bicycle) car: command handling, limits and exact arc integration.
#include "occnav/sim/vehicle.hpp"

#include <algorithm>
#include <cmath>

namespace occnav {

namespace {

// Below this commanded speed, ω says nothing reliable about curvature: hold the steering, m/s.
constexpr double kSteerGuardSpeed = 1e-3;

// sin(x) / x, with its Taylor series near 0 so the straight-line limit is exact.
double sinc(double x) {
  if (std::abs(x) < 1e-4) return 1.0 - x * x / 6.0;
  return std::sin(x) / x;
}

}  // namespace

AckermannVehicle::AckermannVehicle(const RobotSpec& spec) : spec_(spec) { reset(spec.start, spec.start_speed); }

void AckermannVehicle::reset(const Pose& pose, double speed) {
  state_ = VehicleState{};
  state_.pose = pose;
  // The footprint centre sits half a wheelbase ahead of the rear axle.
  state_.rear_axle = {pose.p - unit(pose.theta) * (0.5 * spec_.wheelbase), pose.theta};
  // Rolling straight at `speed` (format 2 start.speed), wheels straight: held until commanded.
  state_.v = speed;
  state_.velocity = unit(pose.theta) * speed;
  v_target_ = speed;
  steer_target_ = 0.0;
}

double AckermannVehicle::steer_for(double v, double omega) const {
  // Bicycle model: ω = v·tan δ / L  ⇒  δ = atan(ω·L / v); at v ≈ 0 keep the current angle.
  if (std::abs(v) < kSteerGuardSpeed) return state_.steer;
  return std::atan(omega * spec_.wheelbase / v);
}

void AckermannVehicle::set_command(double v_cmd, double omega_cmd) {
  // The curvature ω/v is what the planner asks for, so δ comes from the commanded speed.
  set_speed_steer(v_cmd, steer_for(v_cmd, omega_cmd));
}

void AckermannVehicle::set_speed_steer(double v_cmd, double steer_cmd) {
  v_target_ = std::clamp(v_cmd, spec_.min_speed, spec_.max_speed);
  steer_target_ = std::clamp(steer_cmd, -spec_.max_steer, spec_.max_steer);
}

void AckermannVehicle::step(double dt) {
  if (!(dt > 0.0)) return;
  const double L = spec_.wheelbase;
  const double v0 = state_.v;

  // Speed toward its target: speeding up (|v| grows) is bounded by max_accel, slowing by max_decel.
  const double dv = v_target_ - v0;
  const bool speeding_up = (v0 > 0.0 || (v0 == 0.0 && dv > 0.0)) ? dv > 0.0 : dv < 0.0;
  const double dv_max = (speeding_up ? spec_.max_accel : spec_.max_decel) * dt;
  const double v1 = v0 + std::clamp(dv, -dv_max, dv_max);

  // Steering toward its target within the rate limit, then within the angle limit.
  const double ddelta_max = spec_.max_steer_rate * dt;
  const double delta1 = std::clamp(state_.steer + std::clamp(steer_target_ - state_.steer, -ddelta_max, ddelta_max),
                                   -spec_.max_steer, spec_.max_steer);

  // Exact arc of the rear-axle midpoint: constant acceleration over the step gives the distance
  // s = (v0 + v1)/2 · dt, the new steering holds the curvature κ = tan δ / L over it.
  const double s = 0.5 * (v0 + v1) * dt;
  const double kappa = std::tan(delta1) / L;
  const double dtheta = kappa * s;
  const double theta0 = state_.rear_axle.theta;
  // Chord of the arc: length s·sinc(Δθ/2) along the mid-step heading.
  const Vec2 chord = unit(theta0 + 0.5 * dtheta) * (s * sinc(0.5 * dtheta));
  state_.rear_axle.p += chord;
  state_.rear_axle.theta = wrap_angle(theta0 + dtheta);

  // Report the new state at the footprint centre.
  const double theta1 = state_.rear_axle.theta;
  state_.v = v1;
  state_.steer = delta1;
  state_.omega = v1 * kappa;
  state_.accel = (v1 - v0) / dt;
  state_.pose = {state_.rear_axle.p + unit(theta1) * (0.5 * L), theta1};
  // Rigid-body velocity of the centre: rear-axle velocity plus ω × (L/2 ahead).
  state_.velocity = unit(theta1) * v1 + perp(unit(theta1)) * (state_.omega * 0.5 * L);
}

OrientedBox AckermannVehicle::footprint() const {
  return {state_.pose.p, {spec_.length, spec_.width}, state_.pose.theta};
}

}  // namespace occnav
