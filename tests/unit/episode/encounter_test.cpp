// Encounter metrics and the body-frame lateral acceleration, checked against the geometry that
// defines them: a mover starts when the footprint comes within its trigger distance, and a car
// holding radius R at speed v has lateral acceleration v²/R.
#include <gtest/gtest.h>

#include <cmath>

#include "occnav/episode/episode.hpp"
#include "occnav/episode/metrics.hpp"

namespace occnav {
namespace {

constexpr double kPi = 3.14159265358979323846;

Scenario straight_with_mover(double trigger) {
  Scenario s;
  s.name = "mover";
  s.robot.start = {{0.0, 0.0}, 0.0};
  s.robot.goal = {20.0, 0.0};
  s.reference_path = {{0.0, 0.0}, {20.0, 0.0}};
  s.sim.time_limit = 30.0;
  ObstacleSpec m;
  m.name = "mover";
  m.box = {{10.0, 3.0}, {1.0, 1.0}, 0.0};
  m.motion = LateralMotion{trigger, 0.8, 1.0};  // moves 1 m toward y = 2, never onto the route
  s.obstacles.push_back(m);
  return s;
}

TEST(Encounter, MoverStartsAtItsTriggerDistanceAheadOfTheRobot) {
  const double trigger = 3.0;
  const Scenario s = straight_with_mover(trigger);
  const EpisodeResult r = run_episode(s, {});  // the tracker drives the straight route
  ASSERT_EQ(r.status, "ok");
  const EpisodeMetrics& m = r.metrics;
  EXPECT_EQ(m.movers, 1);
  EXPECT_EQ(m.movers_started, 1);
  EXPECT_EQ(m.movers_met, 1);
  // The trigger fires on the first physics step on which the robot's centre is within `trigger`
  // of the box. The box's near face is 2.5 m off the route (|y| = 3 − 0.5) and its left face at
  // x = 9.5, so the centre is then at x0 = 9.5 − sqrt(trigger² − 2.5²) or at most one physics
  // step (v_ref / physics_rate) further: the lead (box centre 10 minus the robot's x) lies in
  // [10 − x0 − step, 10 − x0].
  const double step = s.robot.v_ref / s.sim.physics_rate;
  const double x0 = 9.5 - std::sqrt(trigger * trigger - 2.5 * 2.5);
  const EpisodeEvent* started = nullptr;
  for (const auto& e : r.record.events)
    if (e.kind == EventKind::kMoverStarted) started = &e;
  ASSERT_NE(started, nullptr);
  EXPECT_LE(started->lead, 10.0 - x0 + 1e-9);
  EXPECT_GE(started->lead, 10.0 - x0 - step - 1e-9);
  // The recorded distance is the footprint's (0.8 m × 0.4 m, centred on the robot): from its
  // front-left corner (x + 0.4, 0.2) to the box's corner (9.5, 2.5).
  const double x = 10.0 - started->lead;
  EXPECT_NEAR(started->distance, std::hypot(9.5 - (x + 0.4), 2.5 - 0.2), 1e-6);
  EXPECT_DOUBLE_EQ(m.start_distance_mean, started->distance);
  // The success flag requires no collision; this run has none.
  EXPECT_TRUE(m.goal_reached);
  EXPECT_TRUE(m.success);
}

TEST(Encounter, AMoverThatNeverStartsIsNotMet) {
  const Scenario s = straight_with_mover(0.5);  // the route passes 2.3 m from its box
  const EpisodeResult r = run_episode(s, {});
  EXPECT_EQ(r.metrics.movers, 1);
  EXPECT_EQ(r.metrics.movers_started, 0);
  EXPECT_EQ(r.metrics.movers_met, 0);
  EXPECT_EQ(r.metrics.start_distance_mean, -1.0);
}

TEST(BodyLateralAcceleration, TrackerOnAnArcGivesVSquaredOverR) {
  for (const double radius : {6.0, 12.0}) {
    Scenario s;
    s.name = "arc";
    // A quarter circle of radius R, centre (0, R), left turn from the origin heading +x, sampled
    // every degree: the path-frame a_lat spikes at each vertex, the body-frame figure must not.
    for (int k = 0; k <= 90; ++k) {
      const double phi = k * kPi / 180.0;
      s.reference_path.push_back({radius * std::sin(phi), radius - radius * std::cos(phi)});
    }
    s.robot.start = {{0.0, 0.0}, 0.0};
    s.robot.goal = s.reference_path.back();
    s.sim.time_limit = 40.0;
    const EpisodeResult r = run_episode(s, {});
    ASSERT_EQ(r.status, "ok");
    ASSERT_TRUE(r.metrics.goal_reached);
    const double v = s.robot.v_ref;
    EXPECT_NEAR(r.metrics.peak_lat_acc_body, v * v / radius, 0.1 * v * v / radius) << "R = " << radius;
  }
}

// Hand-built records: success needs the goal and no collision; encounter means over movers only.
TEST(Encounter, MetricsFromEvents) {
  Scenario s;
  s.reference_path = {{0.0, 0.0}, {10.0, 0.0}};
  ObstacleSpec fixed, m1, m2;
  fixed.name = "block";
  m1.name = "m1";
  m1.motion = LateralMotion{};
  m2.name = "m2";
  m2.motion = LateralMotion{};
  s.obstacles = {fixed, m1, m2};
  EpisodeRecord rec;
  rec.trace.resize(2);
  rec.trace[1].t = 1.0;
  EpisodeEvent seen{0.2, EventKind::kFirstSeen, 1, ""};
  seen.distance = 4.0;
  seen.lead = 5.0;
  EpisodeEvent seen_block{0.2, EventKind::kFirstSeen, 0, ""};
  seen_block.distance = 1.0;
  seen_block.lead = 1.0;
  EpisodeEvent start1{0.5, EventKind::kMoverStarted, 1, ""};
  start1.distance = 2.0;
  start1.lead = 1.5;
  EpisodeEvent start2{0.6, EventKind::kMoverStarted, 2, ""};
  start2.distance = 1.0;
  start2.lead = -0.5;  // already passed when it started
  EpisodeEvent hit{0.8, EventKind::kCollision, 2, ""};
  EpisodeEvent goal{0.9, EventKind::kGoalReached, -1, ""};
  rec.events = {seen, seen_block, start1, start2, hit, goal};
  rec.peak_body_lat_acc = 0.7;
  const EpisodeMetrics m = compute_metrics(rec, s);
  EXPECT_EQ(m.movers, 2);
  EXPECT_EQ(m.movers_started, 2);
  EXPECT_EQ(m.movers_met, 1);
  EXPECT_DOUBLE_EQ(m.start_distance_mean, 1.5);
  EXPECT_DOUBLE_EQ(m.seen_distance_mean, 4.0);
  EXPECT_DOUBLE_EQ(m.peak_lat_acc_body, 0.7);
  EXPECT_TRUE(m.goal_reached);
  EXPECT_TRUE(m.collision);
  EXPECT_FALSE(m.success);
}

}  // namespace
}  // namespace occnav
