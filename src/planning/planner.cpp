#include "occnav/planning/planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace occnav {

const char* to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::kConverged: return "converged";
    case PlanStatus::kMaxIterations: return "max_iterations";
    case PlanStatus::kFallback: return "fallback";
    case PlanStatus::kOpenLoop: return "open_loop";
  }
  return "unknown";
}

void Plan::clear() {
  v_cmd = omega_cmd = 0.0;
  status = PlanStatus::kOpenLoop;
  branches.clear();
  consensus_steps = 0;
  executed_branch = 0;
  risk_regions.clear();
  occluded_regions.clear();
  guidance_path.clear();
  guidance_point = {};
  telemetry = {};
}

Vec2 braking_command(const Observation& obs, double control_period) {
  const RobotSpec& r = *obs.robot;
  const double v = std::max(r.min_speed, obs.v - r.max_decel * control_period);
  const double w_max = r.max_yaw_rate(v);
  return {std::max(v, 0.0), std::clamp(obs.omega, -w_max, w_max)};
}

namespace {

void check_observation(const Observation& obs) {
  OCCNAV_DEMAND(obs.robot != nullptr);
  OCCNAV_DEMAND(obs.reference_path != nullptr);
  OCCNAV_DEMAND(is_finite(obs.pose.p) && std::isfinite(obs.pose.theta));
  OCCNAV_DEMAND(std::isfinite(obs.v) && std::isfinite(obs.omega));
  for (const auto& o : obs.obstacles) OCCNAV_DEMAND(is_finite(o.box.c) && std::isfinite(o.bound.r));
}

}  // namespace

const Plan& Planner::plan(const Observation& obs) {
  check_observation(obs);
  const auto t0 = std::chrono::steady_clock::now();
  plan_.clear();
  if (memory_.params().enabled) {
    if (obs.step == 0) memory_.clear();
    memory_.update(obs);
    do_plan(memory_.augment(obs, remembered_), plan_);
  } else {
    do_plan(obs, plan_);
  }
  // A control that is not finite never leaves the planner: brake instead and say so.
  if (!std::isfinite(plan_.v_cmd) || !std::isfinite(plan_.omega_cmd)) {
    const Vec2 brake = braking_command(obs, 0.1);
    plan_.v_cmd = brake.x;
    plan_.omega_cmd = brake.y;
    plan_.status = PlanStatus::kFallback;
    plan_.telemetry.fallback = true;
  }
  // Respect the car's input limits: speed range, and the yaw rate the steering allows.
  const RobotSpec& r = *obs.robot;
  plan_.v_cmd = std::clamp(plan_.v_cmd, r.min_speed, r.max_speed);
  const double w_max = std::max(r.max_yaw_rate(plan_.v_cmd), 1e-9);
  plan_.omega_cmd = std::clamp(plan_.omega_cmd, -w_max, w_max);
  const auto t1 = std::chrono::steady_clock::now();
  plan_.telemetry.plan_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  return plan_;
}

const Plan& Planner::plan_raw(const Observation& obs) {
  check_observation(obs);
  plan_.clear();
  do_plan(obs, plan_);
  return plan_;
}

void Planner::reset(std::uint64_t seed) {
  plan_.clear();
  memory_.clear();
  do_reset(seed);
}

}  // namespace occnav
