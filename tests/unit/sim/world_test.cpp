// World against geometry worked out by hand: when a car driven into a block first touches it,
// when a mover's trigger fires and where the mover is afterwards, closest ray hits, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "occnav/sim/vehicle.hpp"
#include "occnav/sim/world.hpp"
#include "support/scene_builder.hpp"

namespace occnav {
namespace {

constexpr double kDt = 0.01;  // physics step, s

// A scenario along +x with the car at the origin; obstacles added by the tests.
Scenario base_scenario() { return test::straight_road("test", 30.0); }

ObstacleSpec block(const char* name, Vec2 c, std::optional<LateralMotion> motion = std::nullopt) {
  return test::block_spec(name, c, motion);
}

// Drives the car along +x at constant speed `v` (pose set directly) until the first contact;
// returns its time, or NaN.
double first_contact_at_constant_speed(World& world, double v, double y, double t_max) {
  for (int k = 1; k * kDt <= t_max; ++k) {
    const double t = k * kDt;
    world.step(kDt, {{v * t, y}, 0.0}, {v, 0.0});
    if (!world.new_contacts().empty()) return world.new_contacts().front().t;
  }
  return std::nan("");
}

TEST(World, CarAtConstantSpeedHitsBlockWhenGeometrySaysSo) {
  Scenario s = base_scenario();
  s.obstacles.push_back(block("wall", {5.0, 0.0}));
  World world(s);
  // Front bumper at x + 0.4 meets the block face at 5 − 0.75: centre at x = 3.85, t = 3.85 s.
  const double t = first_contact_at_constant_speed(world, 1.0, 0.0, 6.0);
  EXPECT_GE(t, 3.85 - 1e-6);
  EXPECT_LE(t, 3.85 + kDt + 1e-6);
  ASSERT_EQ(world.new_contacts().size(), 1u);
  EXPECT_EQ(world.new_contacts()[0].obstacle, 0);
  EXPECT_EQ(world.touching(), std::vector<int>{0});
}

TEST(World, GrazingCornerCollidesAndOneCentimetreGapDoesNot) {
  // Car's left edge at y = 0.2. A block with its lower face at 0.15 overlaps it by 5 cm: contact
  // at the same x as head-on. One with its lower face at 0.21 leaves 1 cm: never (Box2D's default
  // polygon skins, 1 cm on each box, would report this one).
  {
    Scenario s = base_scenario();
    s.obstacles.push_back(block("overlap", {5.0, 0.9}));
    World world(s);
    const double t = first_contact_at_constant_speed(world, 1.0, 0.0, 6.0);
    EXPECT_GE(t, 3.85 - 1e-6);
    EXPECT_LE(t, 3.85 + kDt + 1e-6);
  }
  {
    Scenario s = base_scenario();
    s.obstacles.push_back(block("gap", {5.0, 0.96}));
    World world(s);
    EXPECT_TRUE(std::isnan(first_contact_at_constant_speed(world, 1.0, 0.0, 8.0)));
  }
}

TEST(World, VehicleDrivenIntoBlockCollidesAtPredictedTime) {
  Scenario s = base_scenario();
  s.obstacles.push_back(block("wall", {5.0, 0.0}));
  World world(s);
  AckermannVehicle car(s.robot);
  car.set_speed_steer(1.8, 0.0);
  // From rest at 2 m/s²: 1.8 m/s after 0.9 s and 0.81 m; then (3.85 − 0.81) / 1.8 s more.
  const double t_pred = 0.9 + (3.85 - 0.81) / 1.8;
  double t_hit = std::nan("");
  for (int k = 0; k < 400 && std::isnan(t_hit); ++k) {
    car.step(kDt);
    world.step(kDt, car.state().pose, car.state().velocity);
    if (!world.new_contacts().empty()) t_hit = world.new_contacts().front().t;
  }
  EXPECT_GE(t_hit, t_pred - 1e-6);
  EXPECT_LE(t_hit, t_pred + kDt + 1e-6);
}

TEST(World, MoverStartsAtTriggerDistanceMovesAtItsSpeedAndStopsAfterTravel) {
  Scenario s = base_scenario();
  s.obstacles.push_back(block("mover", {6.0, 2.0}, LateralMotion{2.0, 0.8, 1.5}));
  World world(s);
  // Box spans x ∈ [5.25, 6.75], y ∈ [1.25, 2.75]; the car's centre (x, 0) is 2 m from its corner
  // when 5.25 − x = √(4 − 1.25²).
  const double t_trigger_pred = 5.25 - std::sqrt(4.0 - 1.25 * 1.25);
  const double v = 1.0;
  double t_trigger = std::nan("");
  double prev_distance = 1e9;
  for (int k = 1; k <= 1000; ++k) {
    const double t = k * kDt;
    const Pose car{{v * t, 0.0}, 0.0};
    const double d_before = s.obstacles[0].box.distance_to(car.p);
    world.step(kDt, car, {v, 0.0});
    if (std::isnan(t_trigger) && world.obstacle_triggered(0)) {
      t_trigger = world.time();
      EXPECT_LE(d_before, 2.0);
      EXPECT_GT(prev_distance, 2.0);
      EXPECT_EQ(world.new_triggers(), std::vector<int>{0});
      EXPECT_DOUBLE_EQ(world.obstacle_trigger_time(0), t_trigger);
    }
    prev_distance = d_before;
    // Before the trigger it stays put; afterwards y = 2 + 0.8 (t − t_trig), capped at travel 1.5.
    const OrientedBox b = world.obstacle_box(0);
    EXPECT_DOUBLE_EQ(b.c.x, 6.0);
    if (std::isnan(t_trigger)) {
      EXPECT_DOUBLE_EQ(b.c.y, 2.0);
      EXPECT_EQ(world.obstacle_velocity(0), (Vec2{0.0, 0.0}));
    } else {
      const double moved = std::min(0.8 * (world.time() - t_trigger), 1.5);
      EXPECT_NEAR(b.c.y, 2.0 + moved, 1e-12);
      const bool moving = 0.8 * (world.time() - t_trigger) < 1.5;
      EXPECT_EQ(world.obstacle_velocity(0), (moving ? Vec2{0.0, 0.8} : Vec2{0.0, 0.0}));
    }
  }
  EXPECT_GE(t_trigger, t_trigger_pred - 1e-9);
  EXPECT_LE(t_trigger, t_trigger_pred + kDt + 1e-9);
  EXPECT_DOUBLE_EQ(world.obstacle_box(0).c.y, 3.5);

  // Box2D's body is where obstacle_box says: a ray up through x = 6 meets its lower face.
  const RayHit hit = world.ray_cast({6.0, 0.0}, {6.0, 10.0});
  EXPECT_EQ(hit.obstacle, 0);
  EXPECT_NEAR(hit.point.y, 3.5 - 0.75, 1e-5);
}

TEST(World, MoverFollowsLeftNormalOfThePathAndSignOfVelocity) {
  // Path along +y: its left normal is −x; a negative velocity moves along +x.
  Scenario s = base_scenario();
  s.reference_path = {{0.0, 0.0}, {0.0, 30.0}};
  s.obstacles.push_back(block("left", {0.0, 5.0}, LateralMotion{100.0, 1.0, 10.0}));
  s.obstacles.push_back(block("right", {3.0, 5.0}, LateralMotion{100.0, -0.5, 10.0}));
  World world(s);
  for (int k = 0; k < 100; ++k) world.step(kDt, {{-20.0, 0.0}, 0.0}, {});
  // Triggered in the first step (t = 0.01), so 0.99 s of motion.
  EXPECT_NEAR(world.obstacle_box(0).c.x, -0.99, 1e-12);
  EXPECT_NEAR(world.obstacle_box(1).c.x, 3.0 + 0.5 * 0.99, 1e-12);
  EXPECT_DOUBLE_EQ(world.obstacle_box(0).c.y, 5.0);
  EXPECT_EQ(world.obstacle_velocity(1), (Vec2{0.5, 0.0}));
}

TEST(World, MoverRunsIntoParkedCar) {
  // Kinematic against the car's dynamic sensor body. The mover's lower face starts at 2.25 and
  // the car's upper edge is at 0.2: contact after 2.05 m at 1 m/s, from its trigger at t = 0.01.
  Scenario s = base_scenario();
  s.obstacles.push_back(block("mover", {0.0, 3.0}, LateralMotion{5.0, -1.0, 5.0}));
  World world(s);
  double t_hit = std::nan("");
  for (int k = 0; k < 400 && std::isnan(t_hit); ++k) {
    world.step(kDt, {{0.0, 0.0}, 0.0}, {});
    if (!world.new_contacts().empty()) t_hit = world.new_contacts()[0].t;
  }
  EXPECT_GE(t_hit, 0.01 + 2.05 - 1e-6);
  EXPECT_LE(t_hit, 0.01 + 2.05 + kDt + 1e-6);
}

TEST(World, RayCastReturnsClosestHitWhateverTheOrder) {
  Scenario s = base_scenario();
  s.obstacles.push_back(block("far", {9.0, 0.0}));
  s.obstacles.push_back(block("near", {4.0, 0.0}));
  s.obstacles.push_back(block("farther", {14.0, 0.0}));
  World world(s);
  const RayHit hit = world.ray_cast({0.0, 0.0}, {20.0, 0.0});
  EXPECT_EQ(hit.obstacle, 1);
  EXPECT_NEAR(hit.fraction, 3.25 / 20.0, 1e-6);
  EXPECT_NEAR(hit.point.x, 3.25, 1e-5);
  // From the other side the order reverses.
  EXPECT_EQ(world.ray_cast({20.0, 0.0}, {0.0, 0.0}).obstacle, 2);
  // A miss reports nothing.
  const RayHit miss = world.ray_cast({0.0, 5.0}, {20.0, 5.0});
  EXPECT_EQ(miss.obstacle, -1);
  EXPECT_DOUBLE_EQ(miss.fraction, 1.0);
  // The car's own footprint does not block the ray (the car sits at the start pose).
  world.step(kDt, {{1.0, 0.0}, 0.0}, {});
  EXPECT_EQ(world.ray_cast({0.0, 0.0}, {20.0, 0.0}).obstacle, 1);
}

// One run: a car weaving through three blocks and a mover; everything observable, in order.
struct Trace {
  std::vector<double> values;
  std::vector<int> events;
  bool operator==(const Trace&) const = default;
};

Trace run_episode(World& world, const Scenario& s) {
  Trace tr;
  AckermannVehicle car(s.robot);
  for (int k = 0; k < 800; ++k) {
    car.set_speed_steer(1.8, 0.5 * std::sin(0.013 * k));
    car.step(kDt);
    world.step(kDt, car.state().pose, car.state().velocity);
    for (const ContactEvent& e : world.new_contacts()) {
      tr.events.push_back(e.obstacle);
      tr.values.push_back(e.t);
    }
    for (int i = 0; i < world.obstacle_count(); ++i) {
      const OrientedBox b = world.obstacle_box(i);
      tr.values.push_back(b.c.x);
      tr.values.push_back(b.c.y);
    }
    const RayHit h = world.ray_cast(car.state().pose.p, car.state().pose.p + unit(car.state().pose.theta) * 10.0);
    tr.events.push_back(h.obstacle);
    tr.values.push_back(h.fraction);
    tr.values.push_back(car.state().pose.p.x);
    tr.values.push_back(car.state().pose.p.y);
  }
  return tr;
}

TEST(World, SameInputsGiveBitIdenticalRunsAndResetRestoresTheStart) {
  Scenario s = base_scenario();
  s.obstacles.push_back(block("a", {4.0, 0.5}));
  s.obstacles.push_back(block("b", {7.0, -1.0}));
  s.obstacles.push_back(block("c", {10.0, 1.0}));
  s.obstacles.push_back(block("m", {8.0, 3.0}, LateralMotion{2.0, -0.8, 4.0}));
  World w1(s), w2(s);
  const Trace t1 = run_episode(w1, s);
  const Trace t2 = run_episode(w2, s);
  EXPECT_FALSE(t1.events.empty());
  EXPECT_TRUE(t1 == t2);

  w1.reset();
  EXPECT_DOUBLE_EQ(w1.time(), 0.0);
  EXPECT_FALSE(w1.obstacle_triggered(3));
  EXPECT_EQ(w1.obstacle_box(3).c, (Vec2{8.0, 3.0}));
  EXPECT_TRUE(w1.touching().empty());
  EXPECT_TRUE(run_episode(w1, s) == t1);
}

}  // namespace
}  // namespace occnav
