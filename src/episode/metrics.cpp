#include "occnav/episode/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace occnav {

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  // Rank on the 0-based order statistics, then linear interpolation between its neighbours.
  const double rank = std::clamp(p, 0.0, 100.0) / 100.0 * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(rank));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  const double frac = rank - static_cast<double>(lo);
  return values[lo] + (values[hi] - values[lo]) * frac;
}

namespace {

double mean_of(const std::vector<double>& v) {
  if (v.empty()) return 0.0;
  double sum = 0.0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

double max_of(const std::vector<double>& v) {
  return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
}

}  // namespace

EpisodeMetrics compute_metrics(const EpisodeRecord& record, const Scenario& scenario) {
  EpisodeMetrics m;
  const auto& trace = record.trace;

  // Collisions and the goal come from the events, which carry physics-rate times.
  for (const auto& e : record.events) {
    if (e.kind == EventKind::kCollision) {
      if (!m.collision) {
        m.collision = true;
        m.first_collision_t = e.t;
        if (e.obstacle >= 0 && e.obstacle < static_cast<int>(scenario.obstacles.size()))
          m.first_collision_obstacle = scenario.obstacles[e.obstacle].name;
      }
      ++m.collision_count;
      if (e.obstacle >= 0 && e.obstacle < static_cast<int>(scenario.obstacles.size())) {
        if (scenario.obstacles[e.obstacle].is_mover()) m.collision_mover = true;
        else m.collision_static = true;
      }
    } else if (e.kind == EventKind::kStalled) {
      m.stalled = true;
    } else if (e.kind == EventKind::kGoalReached && !m.goal_reached) {
      m.goal_reached = true;
      m.time_to_goal = e.t;
    }
  }
  m.success = m.goal_reached && !m.collision;
  m.peak_lat_acc_body = record.peak_body_lat_acc;

  // Encounters: a mover is met when it started while still ahead of the robot (lead > 0).
  for (const auto& o : scenario.obstacles) m.movers += o.is_mover() ? 1 : 0;
  double seen_sum = 0.0, start_sum = 0.0;
  int seen_n = 0;
  for (const auto& e : record.events) {
    if (e.obstacle < 0 || e.obstacle >= static_cast<int>(scenario.obstacles.size())) continue;
    if (!scenario.obstacles[e.obstacle].is_mover() || !std::isfinite(e.distance)) continue;
    if (e.kind == EventKind::kMoverStarted) {
      ++m.movers_started;
      m.movers_met += e.lead > 0.0 ? 1 : 0;
      start_sum += e.distance;
    } else if (e.kind == EventKind::kFirstSeen) {
      ++seen_n;
      seen_sum += e.distance;
    }
  }
  if (m.movers_started > 0) m.start_distance_mean = start_sum / m.movers_started;
  if (seen_n > 0) m.seen_distance_mean = seen_sum / seen_n;
  if (trace.empty()) return m;

  // Collisions during a failed solve: the control step in force at the contact's time.
  for (const auto& e : record.events) {
    if (e.kind != EventKind::kCollision) continue;
    const TraceRow* in_force = nullptr;
    for (const auto& r : trace) {
      if (r.t > e.t) break;
      if (r.planned) in_force = &r;
    }
    if (in_force != nullptr && (in_force->fallback || in_force->status == PlanStatus::kMaxIterations))
      m.collision_failed_solve = true;
  }

  // Lateral motion over every row (the final state included): range, population std, peak |a|.
  double v_lat_min = trace.front().v_lat, v_lat_max = trace.front().v_lat;
  double sum = 0.0;
  for (const auto& r : trace) {
    v_lat_min = std::min(v_lat_min, r.v_lat);
    v_lat_max = std::max(v_lat_max, r.v_lat);
    sum += r.v_lat;
    m.peak_lat_acc = std::max(m.peak_lat_acc, std::abs(r.a_lat));
  }
  const double n = static_cast<double>(trace.size());
  const double v_lat_mean = sum / n;
  double sq = 0.0;
  for (const auto& r : trace) sq += (r.v_lat - v_lat_mean) * (r.v_lat - v_lat_mean);
  m.lat_vel_range = v_lat_max - v_lat_min;
  m.lat_vel_std = std::sqrt(sq / n);

  // Planner timing and solver telemetry over the control steps (rows with a plan() call).
  std::vector<double> solve_ms, plan_ms;
  double iterations = 0.0;
  int converged = 0;
  for (const auto& r : trace) {
    if (!r.planned) continue;
    solve_ms.push_back(r.solve_ms);
    plan_ms.push_back(r.plan_ms);
    iterations += r.iterations;
    converged += r.converged ? 1 : 0;
    m.fallback_count += r.fallback ? 1 : 0;
  }
  m.steps = static_cast<int>(solve_ms.size());
  m.solve_ms_mean = mean_of(solve_ms);
  m.solve_ms_p50 = percentile(solve_ms, 50.0);
  m.solve_ms_p99 = percentile(solve_ms, 99.0);
  m.solve_ms_max = max_of(solve_ms);
  m.plan_ms_mean = mean_of(plan_ms);
  m.plan_ms_p50 = percentile(plan_ms, 50.0);
  m.plan_ms_p99 = percentile(plan_ms, 99.0);
  m.plan_ms_max = max_of(plan_ms);
  if (m.steps > 0) {
    m.iterations_mean = iterations / m.steps;
    m.converged_fraction = static_cast<double>(converged) / m.steps;
  }

  // Geometry: clearance (0 once anything touched), path length along the sampled poses, speed.
  m.min_clearance = std::numeric_limits<double>::infinity();
  for (const auto& r : trace) m.min_clearance = std::min(m.min_clearance, r.clearance);
  if (m.collision) m.min_clearance = 0.0;
  // The final row is the state the stall rule fired on (the episode stops there).
  if (m.stalled) m.stall_clearance = std::isfinite(trace.back().clearance) ? trace.back().clearance : 1e9;
  for (std::size_t i = 1; i < trace.size(); ++i) m.path_length += distance(trace[i - 1].pose.p, trace[i].pose.p);
  m.duration = trace.back().t - trace.front().t;
  m.mean_speed = m.duration > 0.0 ? m.path_length / m.duration : 0.0;
  return m;
}

std::vector<std::pair<std::string, double>> EpisodeMetrics::numeric() const {
  return {
      {"collision", collision ? 1.0 : 0.0},
      {"collision_count", static_cast<double>(collision_count)},
      {"first_collision_t", first_collision_t},
      {"lat_vel_range", lat_vel_range},
      {"lat_vel_std", lat_vel_std},
      {"peak_lat_acc", peak_lat_acc},
      {"solve_ms_mean", solve_ms_mean},
      {"solve_ms_p50", solve_ms_p50},
      {"solve_ms_p99", solve_ms_p99},
      {"solve_ms_max", solve_ms_max},
      {"plan_ms_mean", plan_ms_mean},
      {"plan_ms_p50", plan_ms_p50},
      {"plan_ms_p99", plan_ms_p99},
      {"plan_ms_max", plan_ms_max},
      {"success", success ? 1.0 : 0.0},
      {"goal_reached", goal_reached ? 1.0 : 0.0},
      {"time_to_goal", time_to_goal},
      {"min_clearance", min_clearance},
      {"path_length", path_length},
      {"mean_speed", mean_speed},
      {"duration", duration},
      {"iterations_mean", iterations_mean},
      {"converged_fraction", converged_fraction},
      {"fallback_count", static_cast<double>(fallback_count)},
      {"steps", static_cast<double>(steps)},
      {"collision_mover", collision_mover ? 1.0 : 0.0},
      {"collision_static", collision_static ? 1.0 : 0.0},
      {"stalled", stalled ? 1.0 : 0.0},
      {"stall_clearance", stall_clearance},
      {"movers", static_cast<double>(movers)},
      {"movers_started", static_cast<double>(movers_started)},
      {"movers_met", static_cast<double>(movers_met)},
      {"seen_distance_mean", seen_distance_mean},
      {"start_distance_mean", start_distance_mean},
      {"peak_lat_acc_body", peak_lat_acc_body},
      {"collision_failed_solve", collision_failed_solve ? 1.0 : 0.0},
  };
}

}  // namespace occnav
