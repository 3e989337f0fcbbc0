// Format 2 timing (issue 17): a mover's speed profile / pause and the robot's start speed, in the
// World and the vehicle, against positions computed by hand from the warped time
// τ(t) = ∫₀ᵗ scale(u) du.
#include <gtest/gtest.h>

#include <cmath>

#include "occnav/scenario/loader.hpp"
#include "occnav/sim/vehicle.hpp"
#include "occnav/sim/world.hpp"

namespace occnav {
namespace {

Scenario scene(const std::string& obstacles, const std::string& start = "{x: 0, y: 0}") {
  return load_scenario_text("format: 2\nname: t\nrobot:\n  start: " + start +
                                "\n  goal: {x: 30, y: 0}\nobstacles:\n" + obstacles,
                            "t.yaml");
}

const Pose kFar{{-50.0, -50.0}, 0.0};  // a car pose that reaches no distance trigger

// Steps the world to time t (10 ms steps from its current time).
void run_to(World& w, double t) {
  while (w.time() < t - 1e-9) w.step(0.01, kFar, {});
}

TEST(SpeedProfile, PauseHoldsAVelocityMoverThenResumes) {
  // 1 m/s along +x from (10, 5), triggered at t = 0, paused from 1 s to 3 s after the trigger.
  const Scenario s = scene(
      "  - name: m\n    center: [10, 5]\n    shape: {kind: circle, radius: 0.3}\n"
      "    motion: {kind: velocity, velocity: [1, 0], pause: {at: 1, duration: 2}}\n"
      "    trigger: {kind: time, time: 0}\n");
  World w(s);
  run_to(w, 0.01);
  const double t0 = w.obstacle_trigger_time(0);
  ASSERT_NEAR(t0, 0.01, 1e-12);
  // By hand: x = 10 + τ, τ = t' for t' ≤ 1, 1 for 1 ≤ t' ≤ 3, t' − 2 after (t' = t − t0).
  for (const double tp : {0.5, 1.0, 2.0, 2.99, 3.5, 5.0}) {
    run_to(w, t0 + tp);
    const double t_now = w.time() - t0;
    const double tau = t_now <= 1.0 ? t_now : (t_now <= 3.0 ? 1.0 : t_now - 2.0);
    EXPECT_NEAR(w.obstacle_pose(0).p.x, 10.0 + tau, 1e-9) << tp;
    EXPECT_NEAR(w.obstacle_pose(0).p.y, 5.0, 1e-12);
    const bool paused = t_now >= 1.0 && t_now < 3.0;
    const Vec2 expected = paused ? Vec2{} : Vec2{1.0, 0.0};  // what planners observe
    EXPECT_EQ(w.obstacle_velocity(0), expected) << tp;
  }
}

TEST(SpeedProfile, ProfileScalesALateralMoverUntilItsTravel) {
  // Lateral (left normal of the +x route: +y) at 0.8 m/s for 4 m, scale 2 for 1 s, 0.5 for 1 s,
  // then 1: τ(1) = 2, τ(2) = 2.5, τ(t) = 2.5 + (t − 2); y = 2 + 0.8·τ, at most 4 m of travel.
  const Scenario s = scene(
      "  - name: m\n    center: [10, 2]\n"
      "    motion: {kind: lateral, velocity: 0.8, travel: 4, profile: {times: [0, 1, 2], scale: [2, 0.5, 1]}}\n"
      "    trigger: {kind: time, time: 0}\n");
  World w(s);
  run_to(w, 0.01);
  const double t0 = w.obstacle_trigger_time(0);
  const auto tau = [](double t) { return t <= 1.0 ? 2.0 * t : (t <= 2.0 ? 2.0 + 0.5 * (t - 1.0) : 2.5 + (t - 2.0)); };
  for (const double tp : {0.5, 1.0, 1.5, 2.0, 2.5, 2.9, 3.5, 6.0}) {
    run_to(w, t0 + tp);
    const double t_now = w.time() - t0;
    EXPECT_NEAR(w.obstacle_pose(0).p.y, 2.0 + std::min(0.8 * tau(t_now), 4.0), 1e-9) << tp;
    EXPECT_NEAR(w.obstacle_pose(0).p.x, 10.0, 1e-12);
  }
  // Velocities: 1.6 m/s in the first second, 0.4 in the second, then 0.8 until the 4 m are
  // covered (τ = 5, t = 4.5 s), then 0.
  World v(s);
  run_to(v, t0 + 0.5);
  EXPECT_NEAR(v.obstacle_velocity(0).y, 1.6, 1e-12);
  run_to(v, t0 + 1.5);
  EXPECT_NEAR(v.obstacle_velocity(0).y, 0.4, 1e-12);
  run_to(v, t0 + 3.0);
  EXPECT_NEAR(v.obstacle_velocity(0).y, 0.8, 1e-12);
  run_to(v, t0 + 5.0);
  EXPECT_EQ(v.obstacle_velocity(0), (Vec2{}));
}

TEST(SpeedProfile, TrajectoryAtHalfSpeed) {
  // (20, 5) → (20, 1) in 2 s, run at scale 0.5: it gets there at 4 s; at 2 s it is half-way.
  const Scenario s = scene(
      "  - name: m\n    shape: {kind: box, size: [0.5, 0.5]}\n"
      "    motion: {kind: trajectory, times: [0, 2], points: [[20, 5], [20, 1]], profile: {times: [0], scale: [0.5]}}\n"
      "    trigger: {kind: time, time: 0}\n");
  World w(s);
  run_to(w, 0.01);
  const double t0 = w.obstacle_trigger_time(0);
  run_to(w, t0 + 2.0);
  EXPECT_NEAR(w.obstacle_pose(0).p.y, 5.0 - 4.0 * (0.5 * (w.time() - t0)) / 2.0, 1e-9);
  EXPECT_NEAR(w.obstacle_velocity(0).y, -1.0, 1e-12);  // the segment's −2 m/s at half speed
  run_to(w, t0 + 4.5);
  EXPECT_NEAR(w.obstacle_pose(0).p.y, 1.0, 1e-12);
  EXPECT_EQ(w.obstacle_velocity(0), (Vec2{}));
}

TEST(SpeedProfile, WarpByHand) {
  SpeedProfile p{{0.0, 1.0, 3.0}, {1.0, 0.0, 2.0}};
  EXPECT_DOUBLE_EQ(p.warp(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(p.warp(0.5), 0.5);
  EXPECT_DOUBLE_EQ(p.warp(2.0), 1.0);
  EXPECT_DOUBLE_EQ(p.warp(4.0), 1.0 + 2.0);
  EXPECT_DOUBLE_EQ(p.scale_at(0.0), 1.0);
  EXPECT_DOUBLE_EQ(p.scale_at(1.0), 0.0);
  EXPECT_DOUBLE_EQ(p.scale_at(10.0), 2.0);
}

TEST(StartSpeed, TheCarStartsRollingAlongItsHeading) {
  const Scenario s = scene("  - {name: b, center: [10, 5]}\n", "{x: 0, y: 0, theta_deg: 90, speed: 1.2}");
  EXPECT_DOUBLE_EQ(s.robot.start_speed, 1.2);
  AckermannVehicle car(s.robot);
  EXPECT_DOUBLE_EQ(car.state().v, 1.2);
  EXPECT_NEAR(car.state().velocity.x, 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(car.state().velocity.y, 1.2);
  // Held at 1.2 m/s with straight wheels for 1 s: 1.2 m up the +y heading, by hand.
  car.set_speed_steer(1.2, 0.0);
  for (int k = 0; k < 100; ++k) car.step(0.01);
  EXPECT_NEAR(car.state().pose.p.x, 0.0, 1e-12);
  EXPECT_NEAR(car.state().pose.p.y, 1.2, 1e-12);
  // Written back and read again, the start speed and a profile survive.
  const Scenario with_profile = scene(
      "  - name: m\n    center: [10, 5]\n    motion: {kind: velocity, velocity: [1, 0], pause: {at: 1, duration: 2}}\n"
      "    trigger: {kind: time, time: 0}\n",
      "{x: 0, y: 0, theta_deg: 90, speed: 1.2}");
  const Scenario again = load_scenario_text(scenario_to_yaml(with_profile), "again.yaml");
  EXPECT_DOUBLE_EQ(again.robot.start_speed, 1.2);
  ASSERT_TRUE(again.obstacles[0].profile.has_value());
  EXPECT_EQ(again.obstacles[0].profile->times, (std::vector<double>{0.0, 1.0, 3.0}));
  EXPECT_EQ(again.obstacles[0].profile->scale, (std::vector<double>{1.0, 0.0, 1.0}));
  // Format 1 scenes start at rest as before.
  const Scenario f1 = load_scenario_file(std::string(OCCNAV_SOURCE_DIR) + "/scenarios/corridor.yaml");
  EXPECT_EQ(f1.robot.start_speed, 0.0);
  EXPECT_EQ(AckermannVehicle(f1.robot).state().v, 0.0);
}

}  // namespace
}  // namespace occnav
