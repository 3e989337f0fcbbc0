// What a planner returns: the control to apply, its predicted trajectories, a status and the
// solver's telemetry. Outcomes are data: a failed solve is a status, not an exception.
#pragma once

#include <string>
#include <vector>

#include "occnav/core/geometry.hpp"

namespace occnav {

enum class PlanStatus {
  kConverged,      // the optimiser met its termination criteria
  kMaxIterations,  // stopped at the iteration limit, plan used as is (the CMPC family: only within
                   // feasibility_tol; control-tree under its original failure rule: regardless)
  kFallback,       // failed (NaN, or no convergence with constraints violated): safe fallback used
  kOpenLoop,       // no optimiser (e.g. the tracker)
};
const char* to_string(PlanStatus s);

// One predicted branch: states s(0..N) and inputs u(0..N-1) = (v, ω).
struct PlannedTrajectory {
  std::vector<Pose> states;
  std::vector<Vec2> inputs;  // (v m/s, ω rad/s) per step
  std::string label;         // e.g. "v_obs=0.5"
  double probability = 1.0;  // belief weight where the planner has one (control-tree)
};

// A risk-region circle of one branch (eqs. centers, risk_radius), for the recorder and renderer.
struct RiskRegionRecord {
  int branch = 0;
  Circle circle;
};

// An occluded region (eq. occluded region): apex at the robot, two tangent directions, and the
// occluder's bounding circle; for the recorder and renderer.
struct OccludedRegionRecord {
  Vec2 apex;
  double angle_lo = 0.0;  // world angle of one tangent line, rad
  double angle_hi = 0.0;  // world angle of the other, rad
  Circle occluder;
  double range = 0.0;     // how far the shaded cone extends, m
};

struct PlanTelemetry {
  double solve_ms = 0.0;          // optimiser time, ms
  double plan_ms = 0.0;           // whole plan() call, ms (filled by Planner::plan)
  int iterations = 0;             // ADMM (outer) iterations
  double primal_residual = 0.0;   // consensus residual max_z ||s_z − s̃||
  double dual_residual = 0.0;     // ||s̃ − s̃_prev||
  double max_violation = 0.0;     // largest constraint violation of the executed branch
  bool converged = false;
  bool fallback = false;
};

struct Plan {
  double v_cmd = 0.0;      // commanded forward speed, m/s
  double omega_cmd = 0.0;  // commanded yaw rate, rad/s
  PlanStatus status = PlanStatus::kOpenLoop;
  std::vector<PlannedTrajectory> branches;
  int consensus_steps = 0;            // N_c of the branches above
  int executed_branch = 0;            // whose first input was applied
  std::vector<RiskRegionRecord> risk_regions;
  std::vector<OccludedRegionRecord> occluded_regions;
  std::vector<Vec2> guidance_path;    // visibility-PRM path to the goal
  Vec2 guidance_point;                // terminal target of C_guide
  PlanTelemetry telemetry;

  // Empties the containers but keeps their capacity (no allocation when reused).
  void clear();
};

}  // namespace occnav
