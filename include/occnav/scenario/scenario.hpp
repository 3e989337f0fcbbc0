// The scenario: everything an episode needs to know about the world, the robot and the run,
// loaded once from YAML, validated, and immutable afterwards (the "model" of MuJoCo's
// model/data split). Units are SI: metres, seconds, radians, m/s, m/s².
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "occnav/core/error.hpp"
#include "occnav/core/geometry.hpp"

namespace occnav {

// Format 2 goal region: a box or a convex polygon (world frame) containing the car's centre,
// and optionally a heading within `heading_tolerance` of `heading` (both rad; NaN: any heading).
struct GoalRegion {
  bool is_polygon = false;
  OrientedBox box;                 // when !is_polygon
  std::vector<Vec2> polygon;       // when is_polygon: convex, counter-clockwise
  double radius = 0.0;             // a point goal with a heading: box.size is 0, the circle of this radius
  double heading = std::numeric_limits<double>::quiet_NaN();
  double heading_tolerance = std::numeric_limits<double>::quiet_NaN();
  bool contains(const Pose& pose) const;
  Vec2 centre() const;
};

// The simulated car: kinematic Ackermann (bicycle) model with limits. The planning model is the
// unicycle of eq. (ctrl system detail); the car turns its (v, ω) into a steering angle.
struct RobotSpec {
  double length = 0.8;            // footprint along the heading, m (paper: 800 mm)
  double width = 0.4;             // footprint across, m (paper: 400 mm)
  double wheelbase = 0.5;         // rear to front axle, m
  double max_steer = 0.6;         // steering-angle limit |δ|, rad
  double max_steer_rate = 2.0;    // steering-rate limit |dδ/dt|, rad/s
  double max_speed = 2.5;         // forward speed limit, m/s
  double min_speed = 0.0;         // reverse not used by default, m/s
  double max_accel = 2.0;         // acceleration limit, m/s²
  double max_decel = 4.0;         // braking limit (positive number), m/s²
  double v_ref = 1.8;             // reference speed, m/s (paper: 1.8)
  Pose start;                     // start pose (at rest unless start_speed)
  double start_speed = 0.0;       // format 2 `start.speed`: initial speed along the start heading, m/s
  Vec2 goal;                      // goal position, m (the planners' target; a region's centre)
  double goal_tolerance = 0.5;    // success radius around the goal, m (point goals)
  // Format 2: a goal region the car's centre must reach (replaces the tolerance circle), with an
  // optional heading condition.
  std::optional<GoalRegion> goal_region;

  // Radius of the circle around the car's centre that contains its footprint, m.
  double bounding_radius() const { return 0.5 * std::hypot(length, width); }
  // Largest yaw rate the steering limit allows at speed v: |ω| ≤ v·tan(δ_max)/L, rad/s.
  double max_yaw_rate(double v) const { return std::abs(v) * std::tan(max_steer) / wheelbase; }
};

// Range-and-angle sensor; visibility follows Assumption 1 (an obstacle is seen when its centre
// is in the field of view and the ray to the centre hits it first).
// What "seen" means for an obstacle (format 2 `sensor.visibility`): the ray to its reference
// point (box, circle: centre; polygon: vertex mean; wall: midpoint of its longest segment) hits
// it first (kCentre, Assumption 1), or the ray to any of its sampled boundary points does
// (kBoundary; see shape.hpp for the samples).
enum class VisibilityRule { kCentre, kBoundary };

struct SensorSpec {
  double range = 12.0;            // m
  double fov = 2.0 * kPi / 3.0;   // full field-of-view angle, rad (centred on the heading)
  VisibilityRule visibility = VisibilityRule::kCentre;
};

// Optional lateral motion of an obstacle: it starts moving when the robot's centre comes within
// `trigger_distance` of the obstacle's box, at `velocity` along the lateral axis (the left normal
// of the reference path at the obstacle's projection; negative moves right), and stops after
// `travel` metres.
struct LateralMotion {
  double trigger_distance = 2.0;  // m (paper: 2 m)
  double velocity = 0.8;          // signed lateral speed, m/s (paper: 0.6–1.0)
  double travel = 4.0;            // distance before it stops, m
};

// Format 2 shapes. Coordinates are in the obstacle's own frame: origin at `ObstacleSpec::box.c`,
// rotated by `box.yaw` (a mover's frame follows its motion).
struct ShapeSpec {
  enum class Kind { kBox, kCircle, kPolygon, kWall };
  Kind kind = Kind::kBox;          // kBox: `ObstacleSpec::box` itself (format 1)
  double radius = 0.0;             // kCircle, m
  std::vector<Vec2> points;        // kPolygon: convex, counter-clockwise; kWall: polyline, m
  double thickness = 0.0;          // kWall: full thickness of every segment, m
};

// When a format 2 mover starts (format 1 movers: LateralMotion::trigger_distance).
struct TriggerSpec {
  enum class Kind { kDistance, kPoint, kTime, kVisible, kRegion };
  Kind kind = Kind::kDistance;
  double distance = 2.0;           // kDistance: robot centre to the obstacle's shape; kPoint: to `point`, m
  Vec2 point;                      // kPoint
  double time = 0.0;               // kTime: simulation time, s
  OrientedBox region;              // kRegion: the robot's centre enters it
};

// A trigger several movers share (format 2 `triggers:`); distance and visibility conditions hold
// when they hold for any of the movers that use it.
struct NamedTrigger {
  std::string name;
  TriggerSpec trigger;
  SourceLocation where;
};

// Format 2 motions besides the lateral one. Times count from the trigger.
struct PathMotion {
  enum class Kind { kVelocity, kTrajectory };
  Kind kind = Kind::kVelocity;
  Vec2 velocity;                                               // kVelocity, m/s
  double duration = std::numeric_limits<double>::infinity();   // kVelocity: then it stops, s
  std::vector<double> times;       // kTrajectory: strictly increasing, times[0] = 0, s
  std::vector<Vec2> points;        // kTrajectory: origin positions (world), points[0] = start
  std::vector<double> headings;    // kTrajectory: yaw at each point, rad (empty: yaw unchanged)
};

// Format 2 `motion.profile` (or `motion.pause`): the motion's speed times scale[k] from times[k]
// (s after the trigger; times[0] = 0, strictly increasing) until the next time, the last scale
// held for good; a pause is a scale of 0. The mover follows its motion at the warped time
// τ(t) = ∫₀ᵗ scale(u) du, so every motion kind keeps its path and only its timing changes.
struct SpeedProfile {
  std::vector<double> times;
  std::vector<double> scale;
  // τ(t) for t ≥ 0 (t < 0: 0), and the scale in force at t.
  double warp(double t) const;
  double scale_at(double t) const;
};

struct ObstacleSpec {
  std::string name;
  OrientedBox box;                       // centre, full size, yaw (non-box shapes: origin, bounds' size, yaw)
  std::optional<LateralMotion> motion;   // absent: static (unless `path`)
  SourceLocation where;                  // for messages that name the obstacle's entry
  // ---- format 2 ----
  ShapeSpec shape;
  std::optional<PathMotion> path;        // constant velocity or trajectory
  std::optional<TriggerSpec> trigger;    // own trigger (replaces motion->trigger_distance)
  int shared_trigger = -1;               // index into Scenario::triggers, or -1
  std::optional<SpeedProfile> profile;   // timing of the motion (any kind)

  bool is_mover() const { return motion.has_value() || path.has_value(); }
};

// Format 2 `expect:`: the outcome a scene declares, for gates (absent: not declared).
struct ExpectSpec {
  std::optional<bool> collision;
  std::optional<bool> success;
};

struct SimSpec {
  double physics_rate = 100.0;    // vehicle integration and Box2D step, Hz
  double control_rate = 10.0;     // planner calls, Hz (must divide physics_rate)
  double time_limit = 40.0;       // s
  bool stop_on_collision = false; // default: go on, as the paper reports metrics after contact
};

// A planner parameter value as written in a file or on the command line.
using ParamValue = std::variant<double, std::vector<double>, std::string>;

struct ParamOverride {
  std::string key;
  ParamValue value;
  SourceLocation where;
};

struct Scenario {
  std::string name;
  std::string source_file;                 // the YAML it came from ("" when generated)
  RobotSpec robot;
  SensorSpec sensor;
  std::vector<Vec2> reference_path;        // polyline, at least two points (default start→goal)
  std::vector<ObstacleSpec> obstacles;
  // Size of obstacles the file gives without one, and of the obstacle planners hypothesise
  // behind an occluder, m (paper: 1.5 m blocks).
  Vec2 default_obstacle_size{1.5, 1.5};
  SimSpec sim;
  std::uint64_t seed = 1;
  // Planner parameter overrides, per planner name ("*" applies to every planner that has the key).
  std::map<std::string, std::vector<ParamOverride>> planner_params;
  // ---- format 2 ----
  int format = 1;
  std::vector<NamedTrigger> triggers;
  ExpectSpec expect;
};

// Lateral axis of the reference path at the projection of `p`: left unit normal (paper: +y).
Vec2 path_left_normal(const std::vector<Vec2>& path, Vec2 p);
// Projection of `p` on the polyline: arc length s (m) and signed lateral offset d (m, + left).
struct PathProjection {
  double s = 0.0;
  double d = 0.0;
  Vec2 tangent{1.0, 0.0};
};
PathProjection project_on_path(const std::vector<Vec2>& path, Vec2 p);

}  // namespace occnav
