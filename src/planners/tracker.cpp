#include "occnav/planners/tracker.hpp"

#include <algorithm>
#include <cmath>

namespace occnav {

namespace {

// Point at arc length `s` along the polyline (clamped to its ends, extended past the last one).
Vec2 point_at(const std::vector<Vec2>& path, double s) {
  double acc = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double len = distance(path[i], path[i + 1]);
    if (len <= 0.0) continue;
    if (s <= acc + len || i + 2 == path.size())
      return path[i] + (path[i + 1] - path[i]) * ((s - acc) / len);
    acc += len;
  }
  return path.back();
}

}  // namespace

PlannerInfo tracker_info() {
  PlannerInfo info;
  info.name = "tracker";
  info.paper_name = "Reference tracker (sanity baseline)";
  info.description = "pure pursuit along the reference path at the reference speed; ignores obstacles";
  info.declare = [] {
    return std::vector<ParamDecl>{
        {"lookahead", ParamKind::kNumber, 1.5, "m", 0.1, 50.0, {}, "pure-pursuit look-ahead distance"},
        {"v_ref", ParamKind::kNumber, -1.0, "m/s", -1.0, 20.0, {}, "speed; -1 takes the scenario's v_ref"},
        {"goal_slowdown", ParamKind::kNumber, 2.0, "m", 0.0, 100.0, {},
         "distance to the goal over which the speed ramps down to 0"},
    };
  };
  info.make = [](ParamSet p) { return std::make_unique<TrackerPlanner>(std::move(p)); };
  return info;
}

void TrackerPlanner::do_plan(const Observation& obs, Plan& out) {
  const auto& path = *obs.reference_path;
  const double lookahead = params_.number("lookahead");
  double v = params_.number("v_ref") < 0.0 ? obs.v_ref : params_.number("v_ref");
  // Slow down linearly near the goal so the tracker stops there.
  const double to_goal = distance(obs.pose.p, obs.goal);
  const double ramp = params_.number("goal_slowdown");
  if (ramp > 0.0) v *= std::clamp(to_goal / ramp, 0.0, 1.0);
  // Pure pursuit: curvature κ = 2 sin(α) / l_d toward the look-ahead point; ω = v κ.
  const PathProjection proj = project_on_path(path, obs.pose.p);
  const Vec2 target = point_at(path, proj.s + lookahead);
  const Vec2 rel = to_body(obs.pose, target);
  const double ld = std::max(norm(rel), 1e-6);
  const double alpha = std::atan2(rel.y, rel.x);
  const double kappa = 2.0 * std::sin(alpha) / ld;
  out.v_cmd = v;
  out.omega_cmd = v * kappa;
  out.status = PlanStatus::kOpenLoop;
  out.guidance_point = target;
}

}  // namespace occnav
