// The episode loop on scenarios built in code: the tracker reaches a free goal, collides with a
// block on its path when the geometry says, runs are deterministic, and results survive I/O.
#include <gtest/gtest.h>

#include <cmath>

#include "occnav/episode/episode.hpp"
#include "occnav/episode/result_io.hpp"
#include "occnav/planners/registry.hpp"

namespace occnav {
namespace {

// Straight route along +x from (0, 0) to (goal_x, 0), no obstacles.
Scenario straight(double goal_x = 20.0) {
  Scenario s;
  s.name = "straight";
  s.robot.start = {{0.0, 0.0}, 0.0};
  s.robot.goal = {goal_x, 0.0};
  s.reference_path = {{0.0, 0.0}, {goal_x, 0.0}};
  s.sim.time_limit = 30.0;
  return s;
}

ObstacleSpec block(const std::string& name, Vec2 c, double size = 1.5) {
  ObstacleSpec o;
  o.name = name;
  o.box = {c, {size, size}, 0.0};
  return o;
}

// A static occluder with a lateral mover hidden behind it (seen along the same bearing).
Scenario occluded() {
  Scenario s = straight(20.0);
  s.name = "occluded";
  s.obstacles.push_back(block("occluder", {6.0, 1.6}));
  ObstacleSpec mover = block("mover", {9.0, 2.4});
  mover.motion = LateralMotion{2.0, -0.8, 4.0};
  s.obstacles.push_back(mover);
  s.obstacles.push_back(block("far", {14.0, -2.5}));
  return s;
}

TEST(Episode, TrackerReachesAFreeGoal) {
  const Scenario s = straight(20.0);
  const EpisodeResult r = run_episode(s, {});
  EXPECT_EQ(r.status, "ok");
  EXPECT_TRUE(r.metrics.success);
  EXPECT_FALSE(r.metrics.collision);
  // It cannot arrive before a car at v_ref all the way would (19.5 m at 1.8 m/s) and, slowing
  // down only over the last 2 m, not much later.
  EXPECT_GT(r.metrics.time_to_goal, 19.5 / 1.8);
  EXPECT_LT(r.metrics.time_to_goal, 19.5 / 1.8 + 3.0);
  // The episode stops when the goal is reached; the last row is the final state.
  EXPECT_NEAR(r.metrics.duration, r.metrics.time_to_goal, 1e-9);
  EXPECT_FALSE(r.record.trace.back().planned);
  EXPECT_LE(distance(r.record.trace.back().pose.p, s.robot.goal), s.robot.goal_tolerance + 1e-9);
  // Straight driving: no lateral motion, path length ≈ distance covered.
  EXPECT_LT(r.metrics.lat_vel_range, 1e-9);
  EXPECT_NEAR(r.metrics.path_length, r.record.trace.back().pose.p.x, 1e-6);
  EXPECT_TRUE(std::isinf(r.metrics.min_clearance));
  // One row per control step (10 Hz) from t = 0.
  for (std::size_t i = 0; i + 1 < r.record.trace.size(); ++i) {
    EXPECT_NEAR(r.record.trace[i].t, 0.1 * static_cast<double>(i), 1e-9);
    EXPECT_TRUE(r.record.trace[i].planned);
  }
  ASSERT_FALSE(r.record.events.empty());
  EXPECT_EQ(r.record.events.back().kind, EventKind::kGoalReached);
}

TEST(Episode, TrackerHitsABlockOnItsPathWhenTheGeometryPredicts) {
  Scenario s = straight(20.0);
  s.obstacles.push_back(block("wall", {10.0, 0.0}));
  // From rest at max_accel to v_ref, then v_ref: the front bumper (x + L/2) meets the block's
  // near face (10 − 0.75) when the centre has covered gap = 10 − 0.75 − 0.4 m.
  const double a = s.robot.max_accel, v = s.robot.v_ref;
  const double gap = 10.0 - 0.75 - 0.5 * s.robot.length;
  const double t_hit = v / a + (gap - v * v / (2.0 * a)) / v;
  const EpisodeResult r = run_episode(s, {});
  EXPECT_TRUE(r.metrics.collision);
  EXPECT_EQ(r.metrics.first_collision_obstacle, "wall");
  EXPECT_NEAR(r.metrics.first_collision_t, t_hit, 0.05);
  EXPECT_DOUBLE_EQ(r.metrics.min_clearance, 0.0);
  // Default: the episode goes on after the contact (the tracker is blind and drives through).
  EXPECT_GT(r.metrics.duration, t_hit + 1.0);

  // With stop_on_collision the episode ends at the contact.
  s.sim.stop_on_collision = true;
  const EpisodeResult stopped = run_episode(s, {});
  EXPECT_TRUE(stopped.metrics.collision);
  EXPECT_FALSE(stopped.metrics.success);
  EXPECT_NEAR(stopped.metrics.duration, stopped.metrics.first_collision_t, 1e-9);
}

TEST(Episode, LateralIsRelativeToThePathNotTheWorld) {
  // The same straight drive rotated to run along +y: lateral velocity stays 0, v_lon reaches v_ref.
  Scenario s;
  s.robot.start = {{0.0, 0.0}, kPi / 2.0};
  s.robot.goal = {0.0, 15.0};
  s.reference_path = {{0.0, 0.0}, {0.0, 15.0}};
  const EpisodeResult r = run_episode(s, {});
  EXPECT_TRUE(r.metrics.success);
  EXPECT_LT(r.metrics.lat_vel_range, 1e-9);
  double v_lon_max = 0.0;
  for (const auto& row : r.record.trace) v_lon_max = std::max(v_lon_max, row.v_lon);
  EXPECT_NEAR(v_lon_max, s.robot.v_ref, 1e-9);
}

TEST(Episode, TimeLimitEndsTheEpisode) {
  Scenario s = straight(100.0);
  s.sim.time_limit = 2.0;
  const EpisodeResult r = run_episode(s, {});
  EXPECT_FALSE(r.metrics.success);
  EXPECT_NEAR(r.metrics.duration, 2.0, 1e-9);
  ASSERT_EQ(r.record.trace.size(), 21u);  // t = 0, 0.1, ..., 2.0
  EXPECT_EQ(r.metrics.steps, 20);
  EXPECT_FALSE(r.record.trace.back().planned);
}

TEST(Episode, EventsForAHiddenMover) {
  const EpisodeResult r = run_episode(occluded(), {});
  EXPECT_EQ(r.status, "ok");
  bool started = false, closest = false;
  double t_prev = -1.0;
  for (const auto& e : r.record.events) {
    EXPECT_GE(e.t, t_prev);  // time order
    t_prev = e.t;
    started = started || (e.kind == EventKind::kMoverStarted && e.obstacle == 1);
    closest = closest || e.kind == EventKind::kClosestApproach;
    if (e.kind == EventKind::kFirstSeen) {
      EXPECT_NE(e.obstacle, 0);  // the occluder is visible from the start
    }
  }
  EXPECT_TRUE(started);
  EXPECT_TRUE(closest);
}

void expect_same_rows(const TraceRow& a, const TraceRow& b) {
  EXPECT_EQ(a.t, b.t);
  EXPECT_EQ(a.pose, b.pose);
  EXPECT_EQ(a.v, b.v);
  EXPECT_EQ(a.omega, b.omega);
  EXPECT_EQ(a.steer, b.steer);
  EXPECT_EQ(a.v_lon, b.v_lon);
  EXPECT_EQ(a.v_lat, b.v_lat);
  EXPECT_EQ(a.a_lat, b.a_lat);
  EXPECT_EQ(a.v_cmd, b.v_cmd);
  EXPECT_EQ(a.omega_cmd, b.omega_cmd);
  // plan_ms and solve_ms are measured wall times: the only fields allowed to differ.
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.converged, b.converged);
  EXPECT_EQ(a.fallback, b.fallback);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.clearance, b.clearance);
  EXPECT_EQ(a.visible_count, b.visible_count);
  EXPECT_EQ(a.planned, b.planned);
}

TEST(Episode, SameCaseTwiceGivesIdenticalTraces) {
  EpisodeOptions o;
  o.record_steps = true;
  o.seed = 7;
  const Scenario s = occluded();
  const EpisodeResult a = run_episode(s, o);
  const EpisodeResult b = run_episode(s, o);
  ASSERT_EQ(a.record.trace.size(), b.record.trace.size());
  for (std::size_t i = 0; i < a.record.trace.size(); ++i) expect_same_rows(a.record.trace[i], b.record.trace[i]);
  ASSERT_EQ(a.record.events.size(), b.record.events.size());
  for (std::size_t i = 0; i < a.record.events.size(); ++i) {
    EXPECT_EQ(a.record.events[i].t, b.record.events[i].t);
    EXPECT_EQ(a.record.events[i].kind, b.record.events[i].kind);
    EXPECT_EQ(a.record.events[i].obstacle, b.record.events[i].obstacle);
    EXPECT_EQ(a.record.events[i].detail, b.record.events[i].detail);
  }
  ASSERT_EQ(a.record.steps.size(), b.record.steps.size());
  for (std::size_t i = 0; i < a.record.steps.size(); ++i) {
    const auto &x = a.record.steps[i], &y = b.record.steps[i];
    EXPECT_EQ(x.pose, y.pose);
    ASSERT_EQ(x.obstacles.size(), y.obstacles.size());
    for (std::size_t k = 0; k < x.obstacles.size(); ++k) {
      EXPECT_EQ(x.obstacles[k].box.c, y.obstacles[k].box.c);
      EXPECT_EQ(x.obstacles[k].visible, y.obstacles[k].visible);
    }
    EXPECT_EQ(x.plan.v_cmd, y.plan.v_cmd);
  }
  // Timing-free metrics agree too.
  const auto ma = a.metrics.numeric(), mb = b.metrics.numeric();
  for (std::size_t i = 0; i < ma.size(); ++i)
    if (ma[i].first.find("_ms_") == std::string::npos) {
      EXPECT_EQ(ma[i].second, mb[i].second) << ma[i].first;
    }
}

TEST(Episode, EveryRegisteredPlannerIsDeterministic) {
  // A short stretch of the occluded scene, twice per planner: identical traces (timings aside).
  Scenario s = occluded();
  s.sim.time_limit = 2.0;
  for (const auto& info : planner_registry()) {
    SCOPED_TRACE(info.name);
    EpisodeOptions o;
    o.planner = info.name;
    const EpisodeResult a = run_episode(s, o);
    const EpisodeResult b = run_episode(s, o);
    EXPECT_EQ(a.status, b.status);
    ASSERT_EQ(a.record.trace.size(), b.record.trace.size());
    for (std::size_t i = 0; i < a.record.trace.size(); ++i) expect_same_rows(a.record.trace[i], b.record.trace[i]);
  }
}

TEST(Episode, RecordsOneStepPerPlanAndTheyRoundTripThroughJson) {
  EpisodeOptions o;
  o.record_steps = true;
  int callbacks = 0;
  o.on_step = [&](const RecordedStep&) { ++callbacks; };
  const EpisodeResult r = run_episode(occluded(), o);
  EXPECT_EQ(static_cast<int>(r.record.steps.size()), r.metrics.steps);
  EXPECT_EQ(callbacks, r.metrics.steps);
  const std::vector<RecordedStep> back = steps_from_json(nlohmann::json::parse(steps_to_json(r.record).dump()));
  ASSERT_EQ(back.size(), r.record.steps.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(back[i].t, r.record.steps[i].t);
    EXPECT_EQ(back[i].pose, r.record.steps[i].pose);
    ASSERT_EQ(back[i].obstacles.size(), 3u);
    EXPECT_EQ(back[i].obstacles[1].box.c, r.record.steps[i].obstacles[1].box.c);
    EXPECT_EQ(back[i].obstacles[1].moving, r.record.steps[i].obstacles[1].moving);
    EXPECT_EQ(back[i].plan.omega_cmd, r.record.steps[i].plan.omega_cmd);
    EXPECT_EQ(back[i].plan.guidance_point, r.record.steps[i].plan.guidance_point);
  }
}

TEST(Episode, ResultJsonHasMetricsConfigurationAndBuild) {
  EpisodeOptions o;
  o.overrides = {{"lookahead", "2.5"}};
  const Scenario s = occluded();
  const EpisodeResult r = run_episode(s, o);
  const nlohmann::json j = result_to_json(r, s);
  EXPECT_EQ(j.at("status"), "ok");
  for (const auto& [key, value] : r.metrics.numeric()) EXPECT_TRUE(j.at("metrics").contains(key)) << key;
  EXPECT_EQ(j.at("planner").at("params").at("lookahead"), 2.5);
  EXPECT_EQ(j.at("planner").at("overrides").at("cli").at("lookahead"), "2.5");
  EXPECT_EQ(j.at("scenario").at("seed"), s.seed);
  EXPECT_TRUE(j.at("build").contains("git_commit"));
  EXPECT_FALSE(j.at("build").at("cpu_model").get<std::string>().empty());
  const std::string csv = trace_to_csv(r.record);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "t,x,y,theta,v,omega,steer,v_lon,v_lat,a_lat,v_cmd,omega_cmd,plan_ms,solve_ms,iterations,converged,"
            "fallback,status,clearance,visible_count,planned");
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), r.record.trace.size() + 1);
}

TEST(Episode, BadConfigurationThrowsInputError) {
  const Scenario s = straight();
  EpisodeOptions o;
  o.planner = "no-such-planner";
  EXPECT_THROW(run_episode(s, o), InputError);
  o.planner = "tracker";
  o.overrides = {{"no_such_key", "1"}};
  EXPECT_THROW(run_episode(s, o), InputError);
  o.overrides = {{"lookahead", "-3"}};
  EXPECT_THROW(run_episode(s, o), InputError);
}

TEST(Episode, WallClockLimitIsAnErrorStatusNotAnException) {
  EpisodeOptions o;
  o.wall_clock_limit_s = 1e-12;
  const EpisodeResult r = run_episode(straight(), o);
  EXPECT_EQ(r.status, "error: wall-clock limit");
  EXPECT_FALSE(r.metrics.success);
}

}  // namespace
}  // namespace occnav
