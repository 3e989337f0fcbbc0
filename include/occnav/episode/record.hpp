// What an episode leaves behind: the trace (one row per control step), events, and, when asked,
// every step's plan and obstacle states so that a renderer can redraw any moment afterwards.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "occnav/core/geometry.hpp"
#include "occnav/planning/plan.hpp"

namespace occnav {

// One control step of the trace. "lat"/"lon" are relative to the reference path at the robot's
// projection (docs/DESIGN.md §4): lon along its tangent, lat along its left normal.
struct TraceRow {
  double t = 0.0;            // s
  Pose pose;                 // footprint centre
  double v = 0.0;            // speed, m/s
  double omega = 0.0;        // yaw rate, rad/s
  double steer = 0.0;        // steering angle, rad
  double v_lon = 0.0;        // m/s
  double v_lat = 0.0;        // m/s
  double a_lat = 0.0;        // lateral acceleration, m/s², v_lat differentiated at the control rate
  double v_cmd = 0.0;        // planner command, m/s
  double omega_cmd = 0.0;    // rad/s
  double plan_ms = 0.0;      // whole plan() call, ms
  double solve_ms = 0.0;     // optimiser part, ms
  int iterations = 0;
  bool converged = false;
  bool fallback = false;
  PlanStatus status = PlanStatus::kOpenLoop;
  double clearance = 0.0;    // distance from the footprint to the nearest obstacle box, m
  int visible_count = 0;
  // False for the last row of an episode: it records the final state (goal reached, time limit,
  // collision with stop_on_collision, error) without a plan() call, so its plan fields are empty
  // and it does not count as a control step. Its a_lat is 0 unless it falls on a control step.
  bool planned = true;
};

// kStalled: the episode ended early because the robot stood still (speed below
// EpisodeOptions::stall_speed) for EpisodeOptions::stall_time seconds (a deadlock, not a success).
enum class EventKind { kFirstSeen, kMoverStarted, kCollision, kClosestApproach, kGoalReached, kStalled };
// Every kind, in declaration order: readers parse with event_kind_from(), which walks this list,
// so a kind added here is accepted by every reader of result.json.
inline constexpr EventKind kEventKinds[] = {EventKind::kFirstSeen,       EventKind::kMoverStarted,
                                            EventKind::kCollision,       EventKind::kClosestApproach,
                                            EventKind::kGoalReached,     EventKind::kStalled};
const char* to_string(EventKind k);
// The kind written as `name` by to_string(); nullopt for a name no writer emits.
std::optional<EventKind> event_kind_from(std::string_view name);

struct EpisodeEvent {
  double t = 0.0;
  EventKind kind = EventKind::kCollision;
  int obstacle = -1;         // index into the scenario's obstacles, -1 when none
  std::string detail;
  // Encounter geometry, set for first_seen and mover_started (NaN otherwise): the distance from
  // the robot's footprint to the obstacle at the event (World::obstacle_distance), m, and the obstacle's lead along the
  // reference path (its box centre's path coordinate minus the robot's, m; > 0: still ahead).
  double distance = std::numeric_limits<double>::quiet_NaN();
  double lead = std::numeric_limits<double>::quiet_NaN();
};

// State of the world at one control step, for replay and rendering.
struct RecordedObstacle {
  OrientedBox box;
  bool visible = false;
  bool moving = false;
};
struct RecordedStep {
  double t = 0.0;
  Pose pose;
  double v = 0.0;
  double steer = 0.0;
  Vec2 velocity;                           // world velocity of the footprint centre
  std::vector<RecordedObstacle> obstacles;
  Plan plan;                               // the plan computed at this step
};

struct EpisodeRecord {
  std::vector<TraceRow> trace;
  std::vector<EpisodeEvent> events;
  // Largest body-frame lateral acceleration |v·ω| of the car over every physics step, m/s²
  // (v the rear-axle speed, ω the yaw rate: the rear axle does not slip sideways, so this is the
  // acceleration normal to its path, independent of the control rate and of the reference path).
  double peak_body_lat_acc = 0.0;
  std::vector<RecordedStep> steps;   // filled when EpisodeOptions::record_steps is set
};

}  // namespace occnav
