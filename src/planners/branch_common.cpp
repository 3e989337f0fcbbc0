#include "occnav/planners/branch_common.hpp"

#include <algorithm>
#include <limits>
#include <cmath>

namespace occnav::branch {

namespace {
constexpr double kApproachFloor = 0.3;  // m/s: the approach keeps moving until the goal is reached
}  // namespace

ParamDecl horizon_param(const std::string& help) {
  return {"horizon_steps", ParamKind::kInteger, 24.0, "steps", 2, solver::kMaxHorizon, {}, help};
}

ParamDecl dt_param(const std::string& help) { return {"dt", ParamKind::kNumber, 0.25, "s", 0.01, 2.0, {}, help}; }

std::vector<ParamDecl> cost_params() {
  using K = ParamKind;
  const double big = 1e6;
  return {
      {"v_ref", K::kNumber, -1.0, "m/s", -1.0, 20.0, {}, "reference speed; -1 takes the scenario's (paper: 1.8)"},
      {"w_acc", K::kNumber, 1.8, "", 0.0, big, {}, "weight of C_acc (paper: 1.8)"},
      {"w_vel", K::kNumber, 5.0, "", 0.0, big, {}, "weight of C_vel (paper: 5.0)"},
      {"w_guide", K::kNumber, 3.5, "", 0.0, big, {}, "weight of C_guide (paper: 3.5)"},
  };
}

ParamDecl rho_input_param() {
  return {"rho_input", ParamKind::kNumber, 1.0, "", 1e-6, 1e6, {}, "penalty of the input limits"};
}

ParamDecl warm_start_shift_param() {
  return {"warm_start_shift", ParamKind::kInteger, -1.0, "steps", -1, solver::kMaxHorizon, {},
          "steps the previous solution is shifted; -1: control period / dt (fractional: interpolated)"};
}

std::vector<ParamDecl> scope_params(const std::string& guidance_note, const std::string& plan_point) {
  using K = ParamKind;
  return {
      {"safety_margin", K::kNumber, 0.1, "m", 0.0, 5.0, {}, "added to every keep-out radius beyond the robot's own"},
      {"footprint", K::kChoice, std::string("capsule"), "", 0, 0, {"capsule", "circle"},
       "the robot in the keep-out constraints: capsule (axis segment of its length swept by half its width) or "
       "circle (its bounding circle, paper)"},
      {"plan_point", K::kChoice, plan_point, "", 0, 0, {"rear_axle", "centre"},
       "the point the solver's unicycle model moves: the car's rear axle (it moves exactly so) or its footprint "
       "centre (paper; it also slides sideways in turns, so plans cut the inside of turns)"},
      {"obstacle_range", K::kNumber, 15.0, "m", 0.1, 1000.0, {}, "visible obstacles farther than this from the robot are left out"},
      {"guidance_samples", K::kInteger, 200.0, "", 0, 2000, {}, "visibility-PRM sample draws per step" + guidance_note},
  };
}

SharedOptions read_shared_options(const ParamSet& p) {
  SharedOptions o;
  o.horizon = p.integer("horizon_steps");
  o.dt = p.number("dt");
  o.v_ref_param = p.number("v_ref");
  o.weights = {p.number("w_acc"), p.number("w_vel"), p.number("w_guide")};
  o.rho_input = p.number("rho_input");
  o.warm_start_shift = p.integer("warm_start_shift");
  o.safety_margin = p.number("safety_margin");
  o.obstacle_range = p.number("obstacle_range");
  o.guidance_samples = p.integer("guidance_samples");
  footprint_from_string(p.choice("footprint"), o.footprint);  // one of the declared choices
  o.plan_rear_axle = p.choice("plan_point") == "rear_axle";
  return o;
}

double SharedOptions::shift_for(double control_period) const {
  return warm_start_shift >= 0 ? static_cast<double>(warm_start_shift) : control_period / dt;
}

GuidanceParams SharedOptions::guidance() const {
  GuidanceParams gp;
  gp.samples = guidance_samples;
  gp.margin = safety_margin;
  gp.footprint = footprint;
  gp.horizon_time = horizon * dt;
  return gp;
}

Vec2 terminal_target(const GuidancePlanner& guidance, const GuidanceResult& result, double reach) {
  const std::vector<Vec2>& path = guidance.path();
  const double remaining = reach - result.path_length;
  if (path.size() < 2 || remaining <= 0.0) return result.point;
  const Vec2 last = path.back() - path[path.size() - 2];
  const double len = norm(last);
  if (len <= 1e-9) return result.point;
  return path.back() + last * (remaining / len);
}

double approach_speed(const Observation& obs, double v_ref, double horizon_time) {
  const RobotSpec& robot = *obs.robot;
  // Braking at half the car's deceleration limit from v to 0 takes v² / (2·a): the speed that
  // still stops at half the tolerance inside the goal circle.
  const double dist = distance(obs.pose.p, obs.goal);
  const double d = std::max(dist - 0.5 * robot.goal_tolerance, 0.0);
  const double a = 0.5 * robot.max_decel;
  double v = std::min(v_ref, std::sqrt(2.0 * a * d));
  // Turning onto the goal: the circle tangent to the heading through the goal has curvature
  // κ = 2·sin(α)/dist (α the goal's bearing); at lateral acceleration a it allows √(a/κ).
  double ahead = 1.0;  // cos α
  if (dist > 1e-9) {
    const Vec2 to_goal = rotate(obs.goal - obs.pose.p, -obs.pose.theta);
    const double kappa = 2.0 * std::abs(to_goal.y) / (dist * dist);
    if (kappa > 1e-9) v = std::min(v, std::sqrt(a / kappa));
    ahead = to_goal.x / dist;
  }
  // A horizon that ends on a goal off the heading: a constant speed reference over a travel
  // longer than the way to the goal makes the plan loop around it, so the reference is at most
  // the distance over half the horizon, plus v_ref·cos²α for a goal ahead (no cap straight ahead).
  if (horizon_time > 0.0) {
    const double c = std::max(ahead, 0.0);
    v = std::min(v, std::max(2.0 * dist / horizon_time + v_ref * c * c, kApproachFloor));
  }
  return std::min(v, v_ref);
}

void set_measured_state(const Observation& obs, double v_ref_param, solver::ProblemSpec& p, double plan_offset) {
  const RobotSpec& robot = *obs.robot;
  const Vec2 at = obs.pose.p - Vec2{std::cos(obs.pose.theta), std::sin(obs.pose.theta)} * plan_offset;
  p.s0 = solver::State(at.x, at.y, obs.pose.theta);
  p.u_prev = solver::Input(obs.v, obs.omega);
  p.v_ref = approach_speed(obs, nominal_v_ref(obs, v_ref_param), p.horizon * p.dt);
  p.limits.v_min = std::max(0.0, robot.min_speed);
  p.limits.v_max = robot.max_speed;
  p.limits.kappa_max = std::tan(robot.max_steer) / robot.wheelbase;
  p.limits.a_max = robot.max_accel;
}

void obstacles_in_range(const Observation& obs, double range, std::vector<int>& order) {
  order.clear();
  for (int i = 0; i < static_cast<int>(obs.obstacles.size()); ++i) {
    const auto& o = obs.obstacles[i];
    if (distance(o.bound.c, obs.pose.p) - o.bound.r <= range) order.push_back(i);
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return distance(obs.obstacles[a].bound.c, obs.pose.p) - obs.obstacles[a].bound.r <
           distance(obs.obstacles[b].bound.c, obs.pose.p) - obs.obstacles[b].bound.r;
  });
}

void fit_to_body(const BodyShape& body, double margin, solver::MovingCircle& c) {
  const double inflate = body.radius + margin;
  c.r += inflate;
  if (c.growth > 0.0) c.r_start += inflate;
  c.body_half_length = body.half_length;
  c.body_offset = body.offset;
}

solver::InputCheck add_visible_obstacles(const Observation& obs, const std::vector<int>& order, const BodyShape& body,
                                         double margin, int room, double range, solver::BranchSpec& b,
                                         const std::vector<double>* stop_times) {
  // Every obstacle's cover circles within range, nearest surface first (ties keep `order`).
  struct Piece {
    Circle c;
    Vec2 vel;
    double stop;  // stop time, s
    double dist;
    std::int64_t id;  // circle_id of the obstacle's cover circle
  };
  // Scratch kept per thread (branches may be filled in parallel): no allocation once grown.
  thread_local std::vector<Piece> pieces;
  thread_local std::vector<Circle> cover;
  pieces.clear();
  cover.clear();
  for (int idx : order) {
    const auto& o = obs.obstacles[idx];
    obstacle_cover(o, cover);
    const double stop = stop_times != nullptr ? (*stop_times)[static_cast<std::size_t>(idx)]
                                              : std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < cover.size(); ++i) {
      const Circle& c = cover[i];
      const double d = distance(c.c, obs.pose.p) - c.r;
      if (cover.size() == 1 || d <= range)
        pieces.push_back({c, o.velocity, stop, d, circle_id(CircleKind::kVisible, o.id, static_cast<std::int64_t>(i))});
    }
  }
  std::stable_sort(pieces.begin(), pieces.end(), [](const Piece& p, const Piece& q) { return p.dist < q.dist; });
  for (int i = 0; i < static_cast<int>(pieces.size()) && i < room; ++i) {
    solver::MovingCircle c;
    c.c0 = Eigen::Vector2d(pieces[i].c.c.x, pieces[i].c.c.y);
    c.vel = Eigen::Vector2d(pieces[i].vel.x, pieces[i].vel.y);
    c.stop_time = pieces[i].stop;
    c.r = pieces[i].c.r;
    fit_to_body(body, margin, c);
    c.id = pieces[i].id;
    if (const solver::InputCheck added = b.add_obstacle(c); !added.ok()) return added;
  }
  return {};
}

void copy_trajectory(const solver::ConsensusSolver& solver, int z, int horizon, PlannedTrajectory& t,
                     double plan_offset) {
  t.states.resize(horizon + 1);
  t.inputs.resize(horizon);
  for (int k = 0; k <= horizon; ++k) {
    const solver::State s = solver.state(z, k);
    t.states[k] = {{s(0) + plan_offset * std::cos(s(2)), s(1) + plan_offset * std::sin(s(2))}, s(2)};
  }
  for (int k = 0; k < horizon; ++k) {
    const solver::Input u = solver.input(z, k);
    t.inputs[k] = {u(0), u(1)};
  }
}

void record_occluded_region(const OccludedRegion& r, const Observation& obs, Plan& out) {
  if (r.lines.robot_inside) return;
  out.occluded_regions.push_back({r.apex, r.world_angle(1), r.world_angle(0), r.occluder, obs.sensor.range});
}

void copy_telemetry(const solver::SolveReport& rep, PlanTelemetry& tel) {
  tel.solve_ms = rep.solve_time_s * 1e3;
  tel.iterations = rep.iterations;
  tel.primal_residual = rep.primal_residual;
  tel.dual_residual = rep.dual_residual;
  tel.max_violation = rep.max_violation;
  tel.converged = rep.converged;
}

solver::Input weighted_first_input(const solver::ConsensusSolver& solver, const solver::ProblemSpec& p) {
  solver::Input u0 = solver::Input::Zero();
  double w_sum = 0.0;
  for (int z = 0; z < p.n_branches; ++z) {
    const double w = p.branches[z].consensus_weight;
    u0 += w * solver.input(z, 0);
    w_sum += w;
  }
  return u0 / w_sum;
}

void BrakingFallback::reset() {
  inputs_.clear();
  t_ = -1.0;
  count_ = 0;
}

void BrakingFallback::remember(const solver::ConsensusSolver& solver, int z, int horizon, double t, double dt) {
  inputs_.resize(horizon);
  for (int k = 0; k < horizon; ++k) {
    const solver::Input u = solver.input(z, k);
    inputs_[k] = {u(0), u(1)};
  }
  t_ = t;
  dt_ = dt;
}

void BrakingFallback::apply(const Observation& obs, Plan& out) {
  // Brake at the deceleration limit along the last good plan's yaw-rate profile.
  const RobotSpec& r = *obs.robot;
  const double v = std::max(0.0, obs.v - r.max_decel * obs.control_period);
  double omega = 0.0;
  if (!inputs_.empty() && t_ >= 0.0) {
    const int k = static_cast<int>(std::floor((obs.t - t_) / dt_));
    if (k >= 0 && k < static_cast<int>(inputs_.size())) {
      // Keep the planned path curvature ω/v at the lower speed.
      const Vec2 u = inputs_[k];
      omega = u.x > 1e-6 ? u.y / u.x * v : 0.0;
    }
  }
  out.v_cmd = v;
  out.omega_cmd = omega;
  out.status = PlanStatus::kFallback;
  out.telemetry.fallback = true;
  ++count_;
}

}  // namespace occnav::branch
