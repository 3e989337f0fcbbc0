// Vehicle model against hand-derived values: the bicycle circle L / tan δ, straight-line distance
// under constant acceleration, saturation and rate limits, the v ≈ 0 steering guard.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "occnav/sim/vehicle.hpp"

namespace occnav {
namespace {

constexpr double kDt = 0.01;  // physics step, s

RobotSpec default_robot() {
  RobotSpec r;  // L = 0.5, δmax = 0.6, rate 2 rad/s, speed [0, 2.5], accel 2, decel 4
  r.start = {{0.0, 0.0}, 0.0};
  return r;
}

void run(AckermannVehicle& car, double seconds) {
  const int n = static_cast<int>(std::lround(seconds / kDt));
  for (int i = 0; i < n; ++i) car.step(kDt);
}

// Least-squares circle through points (Kåsa fit on centred data): returns the radius.
double fit_radius(const std::vector<Vec2>& pts) {
  Vec2 mean;
  for (const Vec2& p : pts) mean += p;
  mean = mean / static_cast<double>(pts.size());
  // Minimise Σ (u² + v² + D u + E v + F)²: normal equations A [D E F]ᵀ = b.
  double a[3][3] = {}, b[3] = {};
  for (const Vec2& p : pts) {
    const double u = p.x - mean.x, v = p.y - mean.y, z = u * u + v * v;
    const double row[3] = {u, v, 1.0};
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) a[i][j] += row[i] * row[j];
      b[i] -= row[i] * z;
    }
  }
  auto det3 = [](const double m[3][3]) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  const double det = det3(a);
  double x[3];
  for (int k = 0; k < 3; ++k) {  // Cramer's rule
    double m[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m[i][j] = (j == k) ? b[i] : a[i][j];
    x[k] = det3(m) / det;
  }
  return std::sqrt(0.25 * (x[0] * x[0] + x[1] * x[1]) - x[2]);
}

TEST(Vehicle, ConstantSteeringDrivesCircleOfRadiusLOverTanDelta) {
  const RobotSpec spec = default_robot();
  AckermannVehicle car(spec);
  const double delta = 0.3, v = 1.0;
  car.set_speed_steer(v, delta);
  run(car, 1.0);  // steering settles after 0.15 s, speed after 0.5 s
  ASSERT_DOUBLE_EQ(car.state().steer, delta);
  ASSERT_DOUBLE_EQ(car.state().v, v);

  // Two full laps of positions at steady state.
  std::vector<Vec2> rear, centre;
  for (int i = 0; i < 2000; ++i) {
    car.step(kDt);
    rear.push_back(car.state().rear_axle.p);
    centre.push_back(car.state().pose.p);
  }
  const double radius = spec.wheelbase / std::tan(delta);  // bicycle model, rear axle
  EXPECT_NEAR(fit_radius(rear), radius, 1e-9);
  // The footprint centre, L/2 ahead on the same rigid body, turns on √(R² + (L/2)²).
  EXPECT_NEAR(fit_radius(centre), std::hypot(radius, 0.5 * spec.wheelbase), 1e-9);
  // Yaw rate v·tan δ / L.
  EXPECT_NEAR(car.state().omega, v * std::tan(delta) / spec.wheelbase, 1e-12);
}

TEST(Vehicle, UnicycleCommandMapsToSteeringAngle) {
  const RobotSpec spec = default_robot();
  AckermannVehicle car(spec);
  // ω = v·tan δ / L with δ = 0.25 at v = 1.2.
  const double v = 1.2, delta = 0.25, omega = v * std::tan(delta) / spec.wheelbase;
  EXPECT_NEAR(car.steer_for(v, omega), delta, 1e-12);
  car.set_command(v, omega);
  run(car, 1.0);
  EXPECT_NEAR(car.state().steer, delta, 1e-12);
  EXPECT_NEAR(car.state().omega, omega, 1e-12);
}

TEST(Vehicle, StraightLineDistanceUnderAccelerationLimit) {
  AckermannVehicle car(default_robot());
  car.set_speed_steer(1.0, 0.0);
  run(car, 2.0);
  // 0.5 s at 2 m/s² reaches 1 m/s over 0.25 m, then 1.5 s at 1 m/s: 1.75 m.
  EXPECT_NEAR(car.state().pose.p.x, 1.75, 1e-12);
  EXPECT_NEAR(car.state().pose.p.y, 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(car.state().pose.theta, 0.0);
}

TEST(Vehicle, ReportedPoseIsHalfAWheelbaseAheadOfTheRearAxle) {
  const RobotSpec spec = default_robot();
  AckermannVehicle car(spec);
  car.reset({{1.0, 2.0}, 0.7});
  EXPECT_NEAR(car.state().rear_axle.p.x, 1.0 - 0.25 * std::cos(0.7), 1e-15);
  EXPECT_NEAR(car.state().rear_axle.p.y, 2.0 - 0.25 * std::sin(0.7), 1e-15);
  car.set_speed_steer(1.5, -0.4);
  run(car, 1.3);
  const VehicleState s = car.state();  // a copy: the next step changes the state
  const Vec2 expect = s.rear_axle.p + unit(s.rear_axle.theta) * (0.5 * spec.wheelbase);
  EXPECT_NEAR(s.pose.p.x, expect.x, 1e-15);
  EXPECT_NEAR(s.pose.p.y, expect.y, 1e-15);
  // The centre's reported velocity matches a central difference of its positions.
  const Vec2 p0 = s.pose.p;
  car.step(kDt);
  const Vec2 p1 = car.state().pose.p;
  const Vec2 fd = (p1 - p0) / kDt;
  EXPECT_NEAR(fd.x, 0.5 * (s.velocity.x + car.state().velocity.x), 1e-4);
  EXPECT_NEAR(fd.y, 0.5 * (s.velocity.y + car.state().velocity.y), 1e-4);
  EXPECT_NEAR(norm(car.state().velocity), std::hypot(1.5, car.state().omega * 0.25), 1e-12);
}

TEST(Vehicle, SpeedAndSteeringSaturate) {
  const RobotSpec spec = default_robot();
  AckermannVehicle car(spec);
  car.set_speed_steer(10.0, 5.0);
  run(car, 3.0);
  EXPECT_DOUBLE_EQ(car.state().v, spec.max_speed);
  EXPECT_DOUBLE_EQ(car.state().steer, spec.max_steer);
  // A yaw rate beyond what the steering allows saturates at δmax.
  car.set_command(1.0, 100.0);
  run(car, 2.0);
  EXPECT_DOUBLE_EQ(car.state().steer, spec.max_steer);
  car.set_command(1.0, -100.0);
  run(car, 2.0);
  EXPECT_DOUBLE_EQ(car.state().steer, -spec.max_steer);
  // Reverse below min_speed = 0 is clamped: the car stops and stays.
  car.set_speed_steer(-1.0, 0.0);
  run(car, 2.0);
  EXPECT_DOUBLE_EQ(car.state().v, 0.0);
}

TEST(Vehicle, AccelerationDecelerationAndSteeringRateLimitsHold) {
  const RobotSpec spec = default_robot();
  AckermannVehicle car(spec);
  car.set_speed_steer(2.5, 0.6);
  // Each 0.01 s step: +0.02 m/s (2 m/s²) and +0.02 rad (2 rad/s).
  for (int i = 1; i <= 10; ++i) {
    car.step(kDt);
    EXPECT_NEAR(car.state().v, 0.02 * i, 1e-12);
    EXPECT_NEAR(car.state().steer, 0.02 * i, 1e-12);
    EXPECT_NEAR(car.state().accel, 2.0, 1e-9);
  }
  run(car, 0.2);  // steering reaches 0.6 at 0.3 s and stops there
  EXPECT_DOUBLE_EQ(car.state().steer, 0.6);
  EXPECT_NEAR(car.state().v, 0.6, 1e-12);
  run(car, 1.0);  // speed reaches 2.5 at 1.25 s
  EXPECT_DOUBLE_EQ(car.state().v, 2.5);

  // Braking at 4 m/s²: 2.5 → 1.5 in 0.25 s; steering back −2 rad/s: 0.6 → 0.1.
  car.set_speed_steer(0.0, -0.6);
  run(car, 0.25);
  EXPECT_NEAR(car.state().v, 1.5, 1e-12);
  EXPECT_NEAR(car.state().steer, 0.1, 1e-12);
  EXPECT_NEAR(car.state().accel, -4.0, 1e-9);
  run(car, 0.5);
  EXPECT_DOUBLE_EQ(car.state().v, 0.0);
  EXPECT_DOUBLE_EQ(car.state().steer, -0.6);
}

TEST(Vehicle, SteeringIsHeldWhenCommandedSpeedIsZero) {
  AckermannVehicle car(default_robot());
  car.set_speed_steer(0.0, 0.4);
  run(car, 0.5);
  ASSERT_DOUBLE_EQ(car.state().steer, 0.4);
  EXPECT_EQ(car.state().pose, (Pose{{0.0, 0.0}, 0.0}));  // steering at rest does not move it
  // ω/v is undefined at v = 0: the angle stays where it is, whatever ω says.
  EXPECT_DOUBLE_EQ(car.steer_for(0.0, 3.0), 0.4);
  car.set_command(0.0, -3.0);
  run(car, 0.5);
  EXPECT_DOUBLE_EQ(car.state().steer, 0.4);
  EXPECT_TRUE(std::isfinite(car.state().omega));
}

}  // namespace
}  // namespace occnav
