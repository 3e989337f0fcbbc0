// Metrics on hand-made traces whose answers are worked out by hand in the comments.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "occnav/episode/metrics.hpp"

namespace occnav {
namespace {

Scenario two_obstacles() {
  Scenario s;
  s.name = "hand";
  ObstacleSpec a, b;
  a.name = "alpha";
  b.name = "bravo";
  s.obstacles = {a, b};
  return s;
}

TraceRow row(double t, double x, double y, double v_lat = 0.0, double a_lat = 0.0) {
  TraceRow r;
  r.t = t;
  r.pose.p = {x, y};
  r.v_lat = v_lat;
  r.a_lat = a_lat;
  r.clearance = 10.0;
  return r;
}

TEST(Percentile, LinearInterpolationBetweenOrderStatistics) {
  EXPECT_DOUBLE_EQ(percentile({}, 50.0), 0.0);
  EXPECT_DOUBLE_EQ(percentile({7.0}, 99.0), 7.0);
  // Sorted {1, 2, 3, 4}: rank 0.5·3 = 1.5 → halfway between 2 and 3.
  EXPECT_DOUBLE_EQ(percentile({4.0, 1.0, 3.0, 2.0}, 50.0), 2.5);
  EXPECT_DOUBLE_EQ(percentile({4.0, 1.0, 3.0, 2.0}, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(percentile({4.0, 1.0, 3.0, 2.0}, 100.0), 4.0);
  // 1..100: rank 0.99·99 = 98.01 → 99 + 0.01·(100 − 99) = 99.01.
  std::vector<double> v;
  for (int i = 100; i >= 1; --i) v.push_back(i);
  EXPECT_NEAR(percentile(v, 99.0), 99.01, 1e-12);
  // {10, 20}: p25 → rank 0.25 → 12.5.
  EXPECT_DOUBLE_EQ(percentile({20.0, 10.0}, 25.0), 12.5);
}

TEST(Metrics, LateralVelocityRangeStdAndPeakAcceleration) {
  EpisodeRecord rec;
  // v_lat = {0, 1, −0.5, 2, 0.5}: range 2.5; mean 0.6, squared deviations 0.36 + 0.16 + 1.21 +
  // 1.96 + 0.01 = 3.7, population std sqrt(3.7 / 5). |a_lat| peaks at 7.
  const double v_lat[] = {0.0, 1.0, -0.5, 2.0, 0.5};
  const double a_lat[] = {0.0, 3.0, -7.0, 2.0, 0.0};
  for (int i = 0; i < 5; ++i) rec.trace.push_back(row(0.1 * i, 0.0, 0.0, v_lat[i], a_lat[i]));
  const EpisodeMetrics m = compute_metrics(rec, two_obstacles());
  EXPECT_DOUBLE_EQ(m.lat_vel_range, 2.5);
  EXPECT_NEAR(m.lat_vel_std, std::sqrt(3.7 / 5.0), 1e-12);
  EXPECT_DOUBLE_EQ(m.peak_lat_acc, 7.0);
}

TEST(Metrics, PathLengthDurationAndMeanSpeed) {
  EpisodeRecord rec;
  // (0,0) → (3,4) → (3,10): 5 + 6 = 11 m over 2 s.
  rec.trace = {row(0.0, 0, 0), row(1.0, 3, 4), row(2.0, 3, 10)};
  const EpisodeMetrics m = compute_metrics(rec, two_obstacles());
  EXPECT_DOUBLE_EQ(m.path_length, 11.0);
  EXPECT_DOUBLE_EQ(m.duration, 2.0);
  EXPECT_DOUBLE_EQ(m.mean_speed, 5.5);
  EXPECT_FALSE(m.success);
  EXPECT_DOUBLE_EQ(m.time_to_goal, -1.0);
  EXPECT_FALSE(m.collision);
  EXPECT_DOUBLE_EQ(m.first_collision_t, -1.0);
}

TEST(Metrics, TimingAndTelemetryCountControlStepsOnly) {
  EpisodeRecord rec;
  // Ten planned steps with solve_ms 1..10 (mean 5.5, median 5.5, p99 at rank 8.91 → 9.91,
  // max 10), then the final unplanned row whose times must not count.
  for (int i = 1; i <= 10; ++i) {
    TraceRow r = row(0.1 * i, 0, 0);
    r.solve_ms = i;
    r.plan_ms = 2.0 * i;
    r.iterations = i;
    r.converged = i % 2 == 0;
    r.fallback = i == 3;
    rec.trace.push_back(r);
  }
  TraceRow last = row(1.1, 0, 0);
  last.planned = false;
  last.solve_ms = last.plan_ms = 1000.0;
  rec.trace.push_back(last);
  const EpisodeMetrics m = compute_metrics(rec, two_obstacles());
  EXPECT_EQ(m.steps, 10);
  EXPECT_DOUBLE_EQ(m.solve_ms_mean, 5.5);
  EXPECT_DOUBLE_EQ(m.solve_ms_p50, 5.5);
  EXPECT_NEAR(m.solve_ms_p99, 9.91, 1e-12);
  EXPECT_DOUBLE_EQ(m.solve_ms_max, 10.0);
  EXPECT_DOUBLE_EQ(m.plan_ms_mean, 11.0);
  EXPECT_DOUBLE_EQ(m.plan_ms_max, 20.0);
  EXPECT_DOUBLE_EQ(m.iterations_mean, 5.5);
  EXPECT_DOUBLE_EQ(m.converged_fraction, 0.5);
  EXPECT_EQ(m.fallback_count, 1);
}

TEST(Metrics, EventsGiveCollisionSuccessAndTimeToGoal) {
  EpisodeRecord rec;
  rec.trace = {row(0.0, 0, 0), row(0.1, 0.1, 0)};
  rec.trace[1].clearance = 0.3;
  rec.events = {{1.25, EventKind::kCollision, 1, ""},
                {2.0, EventKind::kCollision, 0, ""},
                {7.5, EventKind::kGoalReached, -1, ""}};
  const EpisodeMetrics m = compute_metrics(rec, two_obstacles());
  EXPECT_TRUE(m.collision);
  EXPECT_EQ(m.collision_count, 2);
  EXPECT_DOUBLE_EQ(m.first_collision_t, 1.25);
  EXPECT_EQ(m.first_collision_obstacle, "bravo");
  EXPECT_TRUE(m.goal_reached);
  EXPECT_FALSE(m.success);  // success is the goal without a collision
  EXPECT_DOUBLE_EQ(m.time_to_goal, 7.5);
  EXPECT_DOUBLE_EQ(m.min_clearance, 0.0);  // a contact is clearance 0
}

TEST(Metrics, CollisionDuringAFailedSolveIsTheControlStepInForce) {
  // Control steps at 0, 0.1, 0.2 s (the middle one a fallback), an unplanned final row at 0.25 s.
  const auto trace = [] {
    std::vector<TraceRow> t = {row(0.0, 0, 0), row(0.1, 0, 0), row(0.2, 0, 0), row(0.25, 0, 0)};
    t[0].status = PlanStatus::kConverged;
    t[1].status = PlanStatus::kFallback;
    t[1].fallback = true;
    t[2].status = PlanStatus::kConverged;
    t[3].planned = false;
    return t;
  };
  EpisodeRecord rec;
  rec.trace = trace();
  // A contact at 0.15 s: the fallback of 0.1 s is in force.
  rec.events = {{0.15, EventKind::kCollision, 0, ""}};
  EXPECT_TRUE(compute_metrics(rec, two_obstacles()).collision_failed_solve);
  // At 0.05 s and 0.22 s the converged plans of 0 s and 0.2 s are (the final row plans nothing).
  rec.events = {{0.05, EventKind::kCollision, 0, ""}, {0.22, EventKind::kCollision, 1, ""}};
  EXPECT_FALSE(compute_metrics(rec, two_obstacles()).collision_failed_solve);
  // An unconverged plan executed as is counts too; an open-loop one (the tracker) does not.
  rec.trace[2].status = PlanStatus::kMaxIterations;
  EXPECT_TRUE(compute_metrics(rec, two_obstacles()).collision_failed_solve);
  rec.trace[2].status = PlanStatus::kOpenLoop;
  EXPECT_FALSE(compute_metrics(rec, two_obstacles()).collision_failed_solve);
}

TEST(Metrics, MinClearanceIsSmallestRowClearance) {
  EpisodeRecord rec;
  rec.trace = {row(0.0, 0, 0), row(0.1, 0, 0), row(0.2, 0, 0)};
  rec.trace[1].clearance = 0.42;
  EXPECT_DOUBLE_EQ(compute_metrics(rec, two_obstacles()).min_clearance, 0.42);
}

TEST(Metrics, EmptyTraceIsAllZero) {
  const EpisodeMetrics m = compute_metrics({}, two_obstacles());
  EXPECT_EQ(m.steps, 0);
  EXPECT_DOUBLE_EQ(m.lat_vel_range, 0.0);
  EXPECT_DOUBLE_EQ(m.path_length, 0.0);
}

TEST(Metrics, NumericKeysInFixedOrder) {
  const std::vector<std::string> expected = {
      "collision", "collision_count", "first_collision_t", "lat_vel_range", "lat_vel_std", "peak_lat_acc",
      "solve_ms_mean", "solve_ms_p50", "solve_ms_p99", "solve_ms_max", "plan_ms_mean", "plan_ms_p50",
      "plan_ms_p99", "plan_ms_max", "success", "goal_reached", "time_to_goal", "min_clearance", "path_length", "mean_speed",
      "duration", "iterations_mean", "converged_fraction", "fallback_count", "steps",
      "collision_mover", "collision_static", "stalled", "stall_clearance", "movers", "movers_started",
      "movers_met", "seen_distance_mean", "start_distance_mean", "peak_lat_acc_body", "collision_failed_solve"};
  EpisodeMetrics m;
  m.collision = true;
  m.steps = 12;
  const auto kv = m.numeric();
  ASSERT_EQ(kv.size(), expected.size());
  for (std::size_t i = 0; i < kv.size(); ++i) EXPECT_EQ(kv[i].first, expected[i]);
  EXPECT_EQ(kv[0].second, 1.0);
  EXPECT_EQ(kv[24].second, 12.0);  // steps
  EXPECT_EQ(kv[28].second, -1.0);  // stall_clearance when not stalled
}

}  // namespace
}  // namespace occnav
