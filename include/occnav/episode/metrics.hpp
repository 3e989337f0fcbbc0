// The metrics of docs/DESIGN.md §4, one definition used everywhere (results, sweeps, tables, checks).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "occnav/episode/record.hpp"
#include "occnav/scenario/scenario.hpp"

namespace occnav {

struct EpisodeMetrics {
  bool collision = false;             // any contact of the car with an obstacle
  int collision_count = 0;            // distinct contacts that began
  double first_collision_t = -1.0;    // s, -1 without collision
  std::string first_collision_obstacle;
  double lat_vel_range = 0.0;         // max − min lateral velocity, m/s (paper's "Max Lat. Vel. Variance")
  double lat_vel_std = 0.0;           // standard deviation of lateral velocity, m/s
  double peak_lat_acc = 0.0;          // max |lateral acceleration|, m/s²
  double solve_ms_mean = 0.0, solve_ms_p50 = 0.0, solve_ms_p99 = 0.0, solve_ms_max = 0.0;
  double plan_ms_mean = 0.0, plan_ms_p50 = 0.0, plan_ms_p99 = 0.0, plan_ms_max = 0.0;
  bool success = false;               // reached the goal tolerance within the time limit, no collision
  bool goal_reached = false;          // reached the goal tolerance within the time limit
  double time_to_goal = -1.0;         // s, -1 when not reached
  double min_clearance = 0.0;         // smallest footprint-to-obstacle distance, m
  double path_length = 0.0;           // m
  double mean_speed = 0.0;            // path length / duration, m/s
  double duration = 0.0;              // simulated time, s
  double iterations_mean = 0.0;       // solver (ADMM) iterations per step
  double converged_fraction = 0.0;    // steps whose solve converged
  int fallback_count = 0;             // steps that used the fallback
  bool collision_mover = false;       // contact with an obstacle that has a motion (a mover)
  bool collision_static = false;      // contact with a static obstacle
  // A contact began while the command in force came from a failed solve: the last plan() at or
  // before it fell back (braking) or returned an unconverged plan (status max_iterations).
  bool collision_failed_solve = false;
  bool stalled = false;               // ended by the stall rule (stood still for the stall time)
  double stall_clearance = -1.0;      // footprint clearance when the stall rule fired, m; -1 without
  int steps = 0;                      // control steps
  // Encounters with the hidden movers (obstacles with a motion): did the claim get tested?
  int movers = 0;                     // obstacles with a motion in the scenario
  int movers_started = 0;             // of those, started (their trigger fired)
  int movers_met = 0;                 // started while still ahead of the robot along the path
  double seen_distance_mean = -1.0;   // footprint-to-box distance when a hidden mover was first seen, m; -1 if none
  double start_distance_mean = -1.0;  // footprint-to-box distance when a mover started, m; -1 if none
  // Peak body-frame lateral acceleration max |v·ω| over every physics step (EpisodeRecord), m/s²;
  // peak_lat_acc above is the paper-style path-frame figure differentiated at the control rate.
  double peak_lat_acc_body = 0.0;

  // (key, value) in a fixed order; booleans as 0/1. Keys are the ones docs/DESIGN.md §4 names.
  std::vector<std::pair<std::string, double>> numeric() const;
};

// Computes the metrics of a recorded episode against its scenario.
EpisodeMetrics compute_metrics(const EpisodeRecord& record, const Scenario& scenario);

// Percentile with linear interpolation between order statistics (p in [0, 100]); 0 for empty.
double percentile(std::vector<double> values, double p);

}  // namespace occnav
