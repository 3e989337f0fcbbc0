// Pieces shared by the planners built on the branch solver (cmpc family, control-tree): the
// parameters they declare alike and the options read from them, turning an Observation into the
// common parts of a solver::ProblemSpec, copying a solution into the Plan
// record, the executed first input, and the braking fallback. Each planner keeps its own branch
// construction; only the mathematics that is the same lives here.
#pragma once

#include <cstdint>

#include <string>
#include <vector>

#include "occnav/planning/footprint.hpp"
#include "occnav/planning/guidance.hpp"
#include "occnav/planning/observation.hpp"
#include "occnav/planning/occlusion.hpp"
#include "occnav/planning/params.hpp"
#include "occnav/planning/plan.hpp"
#include "occnav/solver/consensus_solver.hpp"

namespace occnav::branch {

// ---- Parameters both planners declare (name, default, range and help text written once). Each
// planner places them in its own declared list, so the order of that list (printed by `occnav
// planners`, part of a sweep case's id) is its own. ----

// N, planning horizon; `help` is the planner's text.
ParamDecl horizon_param(const std::string& help);
// Planning time step; `help` is the planner's text.
ParamDecl dt_param(const std::string& help);
// v_ref, then the weights of eq. (cost): w_acc, w_vel, w_guide.
std::vector<ParamDecl> cost_params();
// rho_input, the penalty of the input limits.
ParamDecl rho_input_param();
// warm_start_shift.
ParamDecl warm_start_shift_param();
// safety_margin, footprint, plan_point (default `plan_point`), obstacle_range, guidance_samples
// (`guidance_note`, e.g. " (as cmpc)", ends its help).
std::vector<ParamDecl> scope_params(const std::string& guidance_note = "", const std::string& plan_point = "rear_axle");

// The values of the parameters above, read once.
struct SharedOptions {
  int horizon = 24;             // horizon_steps
  double dt = 0.25;             // dt, s
  double v_ref_param = -1.0;    // v_ref, m/s (< 0: the observation's)
  solver::CostWeights weights;  // w_acc, w_vel, w_guide
  double rho_input = 1.0;       // rho_input
  int warm_start_shift = -1;    // warm_start_shift (< 0: one control period)
  double safety_margin = 0.1;   // safety_margin, m
  double obstacle_range = 15.0; // obstacle_range, m
  int guidance_samples = 200;   // guidance_samples
  FootprintModel footprint = FootprintModel::kCapsule;  // footprint
  // plan_point: the point whose motion the solver's unicycle (eq. ctrl system detail) describes.
  // The car's rear-axle midpoint moves exactly so (v along the heading, θ' = v·tan δ / wheelbase);
  // its footprint centre, the observed pose, also slides sideways at θ'·wheelbase/2 (about 10° of
  // slip at a quarter of full lock), so a plan for the centre cuts the inside of every turn. true:
  // the rear axle (the solver's state is the pose half a wheelbase behind the centre and the
  // keep-out shape sits that far ahead of it); false: the centre (paper).
  bool plan_rear_axle = true;

  // Stages the previous solution is shifted for a control period of `control_period` s: the
  // warm_start_shift parameter, or (−1) control_period / dt, a fractional number of stages.
  double shift_for(double control_period) const;
  // The guidance planner's settings: guidance_samples, margin = safety_margin, T_h = N·dt, the
  // footprint.
  GuidanceParams guidance() const;
  // The robot's shape in the keep-out constraints (planning/footprint.hpp), placed at the planned
  // point: offset = plan_offset(robot).
  BodyShape body(const RobotSpec& robot) const {
    BodyShape b = body_shape(robot, footprint);
    b.offset = plan_offset(robot);
    return b;
  }
  // How far the footprint centre lies ahead of the planned point, m: wheelbase/2 or 0.
  double plan_offset(const RobotSpec& robot) const { return plan_rear_axle ? 0.5 * robot.wheelbase : 0.0; }
};
SharedOptions read_shared_options(const ParamSet& p);

// Identity of a solver circle across plan() calls (solver::MovingCircle::id, the warm start of its
// multipliers): the kind of circle, the obstacle it comes from (VisibleObstacle::id, or a
// hypothesis index) and the piece of it (cover circle, or region piece, line and index). −1
// when obstacle < 0 (no identity). obstacle < 2³¹, piece < 2²⁴.
enum class CircleKind : std::int64_t { kVisible = 0, kRisk = 1, kHypothesis = 2, kBlind = 3 };
inline std::int64_t circle_id(CircleKind kind, int obstacle, std::int64_t piece) {
  if (obstacle < 0) return -1;
  return (static_cast<std::int64_t>(kind) << 56) | (static_cast<std::int64_t>(obstacle) << 24) | (piece & 0xFFFFFF);
}

// Measured state s(0), previous input u(−1), reference speed (`v_ref_param` < 0 takes the
// observation's) and input limits (speed range, curvature tan(δ_max)/L, acceleration) of `p`.
// The terminal target of C_guide (eq. cost). The guidance point is the point of the guidance path
// at arc length `reach` = v_ref·T_h, clamped to the goal. When the goal is nearer than that, the
// target continues past the goal along the path's last direction by the remaining reach (`reach`
// is computed from the approach speed, approach_speed), so the robot crosses the goal (a target on
// the goal slows every straight approach and makes the plan loop around it); the episode ends when
// the goal is reached.
Vec2 terminal_target(const GuidancePlanner& guidance, const GuidanceResult& result, double reach);

// `plan_offset` (SharedOptions::plan_offset): s(0) is the observed pose moved that far back along
// its heading (the rear axle), 0: the observed pose (the footprint centre).
void set_measured_state(const Observation& obs, double v_ref_param, solver::ProblemSpec& p, double plan_offset = 0.0);

// The nominal reference speed: `v_ref_param`, or the observation's when it is < 0 (before the
// goal approach lowers it; set_measured_state writes the lowered one into the problem).
inline double nominal_v_ref(const Observation& obs, double v_ref_param) {
  return v_ref_param < 0.0 ? obs.v_ref : v_ref_param;
}

// The speed reference near the goal: min(v_ref, √(2·a·d), √(a/κ)) with a = max_decel / 2, d the
// distance to the goal less half the goal tolerance (so the car can stop within the tolerance at
// any v_ref) and κ = 2·sin(α)/‖goal − p‖ the curvature of the arc tangent to the heading that
// meets the goal (so it can turn onto a goal that lies to the side instead of circling it), and at
// most max(2·‖goal − p‖ / T_h + v_ref·cos²α, 0.3 m/s) (cos α ≥ 0) so the horizon's travel fits
// the way to a goal off the heading; far from a goal
// ahead, v_ref. set_measured_state applies it to p.v_ref (T_h = p.horizon · p.dt).
double approach_speed(const Observation& obs, double v_ref, double horizon_time);

// Indices into obs.obstacles of the visible obstacles whose bounding circle comes within `range`
// of the robot's centre, nearest first (ties keep the observation's order). `order` is cleared.
void obstacles_in_range(const Observation& obs, double range, std::vector<int>& order);

// Makes `c` (its radius that of the obstacle or risk region alone) a keep-out constraint of the
// robot's `body` (eqs. Gobs, Grisk with the footprint of planning/footprint.hpp): the radius (and
// r_start) grows by the body's radius + `margin`, body_half_length is the body's.
void fit_to_body(const BodyShape& body, double margin, solver::MovingCircle& c);

// Appends the cover circles (box_cover, occlusion.hpp) of the obstacles of `order` to `b` as keep-out circles
// moving at their obstacle's observed velocity (constant-velocity prediction, eq. Gobs), fitted
// to `body` (fit_to_body); of an elongated box only the circles within `range` of the robot;
// nearest surface first, at most `room` circles. Returns the first failed BranchSpec::add_obstacle
// (ok() when all fit). With `stop_times` (one per obstacle of obs.obstacles, prediction.hpp's
// stop_time), each mover's circles stand still from its stop time on.
solver::InputCheck add_visible_obstacles(const Observation& obs, const std::vector<int>& order, const BodyShape& body,
                                         double margin, int room, double range, solver::BranchSpec& b,
                                         const std::vector<double>* stop_times = nullptr);

// Copies branch `z`'s predicted states s(0..N) and inputs u(0..N−1) into `t` (label and
// probability are left to the caller).
// States are moved `plan_offset` ahead along their heading, so the plan record holds the footprint
// centre's path whatever point was planned.
void copy_trajectory(const solver::ConsensusSolver& solver, int z, int horizon, PlannedTrajectory& t,
                     double plan_offset = 0.0);

// Appends the record of `r` (skipped when the robot is inside the occluder's circle: no cone).
void record_occluded_region(const OccludedRegion& r, const Observation& obs, Plan& out);

// Solve time, iterations, residuals, violation and convergence of `rep`.
void copy_telemetry(const solver::SolveReport& rep, PlanTelemetry& tel);

// Σ_z w_z·u_z(0) / Σ_z w_z with w_z = BranchSpec::consensus_weight: the first input of the
// consensus segment (the branches agree on it to the ADMM tolerance when N_c > 0).
solver::Input weighted_first_input(const solver::ConsensusSolver& solver, const solver::ProblemSpec& p);

// The braking fallback: speed reduced by the car's deceleration limit over one control period,
// keeping the curvature ω/v of the last good plan's input at the current time (straight when
// there is none), status kFallback, counted.
class BrakingFallback {
 public:
  void reset();
  // Remembers branch `z`'s inputs of a good plan computed at time `t` with step `dt`.
  void remember(const solver::ConsensusSolver& solver, int z, int horizon, double t, double dt);
  // Writes the braking command into `out` and counts it.
  void apply(const Observation& obs, Plan& out);
  int count() const { return count_; }

 private:
  std::vector<Vec2> inputs_;  // (v m/s, ω rad/s) per step of the last good plan
  double t_ = -1.0;           // its time, s (< 0: none)
  double dt_ = 0.25;          // its step, s
  int count_ = 0;
};

}  // namespace occnav::branch
