// The rules of a valid Scenario (ranges, limits, cross-field checks), in one place.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "occnav/scenario/loader.hpp"
#include "occnav/scenario/shape.hpp"
#include "occnav/scenario/yaml_reader.hpp"
#include "scenario_checks.hpp"

namespace occnav {

namespace scenario_detail {

namespace {

constexpr double kDegPerRad = 180.0 / kPi;

bool name_char(char c, bool allow_dot) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-' || (allow_dot && c == '.');
}

// Reports rule violations at the right place with the offending value.
class Checker {
 public:
  Checker(const Scenario& s, const OriginMap* origins) : s_(s), origins_(origins) {}

  // Location of `key`: its origin when loaded from a file, otherwise the scenario's file and,
  // for keys under obstacles[i], that obstacle's entry.
  SourceLocation at(const std::string& key) const {
    if (origins_ != nullptr) {
      if (auto it = origins_->find(key); it != origins_->end()) return it->second.where;
    }
    SourceLocation where;
    where.file = s_.source_file;
    if (key.rfind("obstacles[", 0) == 0) {
      const std::size_t close = key.find(']');
      const std::size_t i = std::stoul(key.substr(10, close - 10));
      if (i < s_.obstacles.size() && s_.obstacles[i].where.line > 0) where = s_.obstacles[i].where;
    }
    where.key_path = key;
    return where;
  }
  // The value of `key` as written in the file, or `fallback` (the model's value).
  std::string shown(const std::string& key, const std::string& fallback) const {
    if (origins_ != nullptr) {
      if (auto it = origins_->find(key); it != origins_->end()) return it->second.text;
    }
    return fallback;
  }
  [[noreturn]] void fail(const std::string& key, const std::string& message) const {
    throw InputError(at(key), message);
  }

  // A finite value in `range` (model units equal file units).
  void number(const std::string& key, double value, const NumberRange& range) const {
    if (!std::isfinite(value)) fail(key, "expected a finite number, got " + shown(key, format_number(value)));
    if (!range.contains(value)) fail(key, "must be " + range.describe() + ", got " + shown(key, format_number(value)));
  }
  // An angle held in radians, written in degrees under `key` (which ends in _deg); `range` is in
  // degrees and is compared in radians (the same conversion as the loader's, so a bound written
  // in the file is accepted exactly).
  void angle(const std::string& key, double value_rad, NumberRange range_deg) const {
    const std::string value_text = shown(key, format_number(value_rad * kDegPerRad));
    if (!std::isfinite(value_rad)) fail(key, "expected a finite number, got " + value_text);
    NumberRange range_rad = range_deg;
    range_rad.lo = range_deg.lo * kRadPerDeg;
    range_rad.hi = range_deg.hi * kRadPerDeg;
    if (!range_rad.contains(value_rad)) fail(key, "must be " + range_deg.describe() + ", got " + value_text);
  }
  void point(const std::string& key, Vec2 p) const {
    const NumberRange r = NumberRange::magnitude(kMaxCoordinate, "m");
    number(key + "[0]", p.x, r);
    number(key + "[1]", p.y, r);
  }
  void size(const std::string& key, Vec2 sz) const {
    const NumberRange r = NumberRange::positive(kMaxSize, "m");
    number(key + "[0]", sz.x, r);
    number(key + "[1]", sz.y, r);
  }
  void name(const std::string& key, const std::string& value, const char* what) const {
    if (value.empty()) fail(key, std::string(what) + " must not be empty, got \"\"");
    if (value.size() > kMaxNameLength)
      fail(key, std::string(what) + " is longer than " + std::to_string(kMaxNameLength) + " bytes");
    for (unsigned char ch : value)
      if (ch < 0x20 || ch == 0x7f) fail(key, std::string(what) + " contains a control character");
  }

 private:
  const Scenario& s_;
  const OriginMap* origins_;
};

std::string describe_pose(const Pose& p) {
  return "(x " + format_number(p.p.x) + ", y " + format_number(p.p.y) + ", theta " +
         format_number(p.theta * kDegPerRad) + " deg)";
}

std::string line_note(const SourceLocation& where) {
  return where.line > 0 ? ", line " + std::to_string(where.line) : std::string();
}

void check_trigger(const Checker& c, const std::string& key, const TriggerSpec& t) {
  using K = TriggerSpec::Kind;
  if (t.kind == K::kDistance || t.kind == K::kPoint) c.number(key + ".distance", t.distance, NumberRange::non_negative(kMaxSize, "m"));
  if (t.kind == K::kPoint) c.point(key + ".point", t.point);
  if (t.kind == K::kTime) c.number(key + ".time", t.time, NumberRange::non_negative(kMaxTimeLimit, "s"));
  if (t.kind == K::kRegion) {
    c.point(key + ".center", t.region.c);
    c.size(key + ".size", t.region.size);
    c.angle(key + ".yaw_deg", t.region.yaw, NumberRange::closed(-360.0, 360.0, "deg"));
  }
}

void check_convex(const Checker& c, const std::string& key, const std::vector<Vec2>& v) {
  for (std::size_t k = 0; k < v.size(); ++k) c.point(key + "[" + std::to_string(k) + "]", v[k]);
  if (!polygon_is_convex_ccw(v))
    c.fail(key, "must be a convex polygon, counter-clockwise, without repeated or collinear vertices, got " +
                    c.shown(key, std::to_string(v.size()) + " vertices"));
}

// Format 2 parts of an obstacle: shape, path motion.
void check_format2_obstacle(const Checker& c, const std::string& key, const ObstacleSpec& o) {
  using SK = ShapeSpec::Kind;
  const ShapeSpec& sh = o.shape;
  if (sh.kind == SK::kCircle) c.number(key + ".shape.radius", sh.radius, NumberRange::positive(kMaxSize, "m"));
  if (sh.kind == SK::kPolygon) check_convex(c, key + ".shape.vertices", sh.points);
  if (sh.kind == SK::kWall) {
    c.number(key + ".shape.thickness", sh.thickness, NumberRange::positive(kMaxSize, "m"));
    for (std::size_t k = 0; k < sh.points.size(); ++k) {
      const std::string pk = key + ".shape.points[" + std::to_string(k) + "]";
      c.point(pk, sh.points[k]);
      if (k > 0 && sh.points[k] == sh.points[k - 1]) c.fail(pk, "repeats the previous point (a segment of zero length), got " + c.shown(pk, "it"));
    }
  }
  if (o.profile) {
    const SpeedProfile& p = *o.profile;
    const std::string pk = key + ".motion.profile";
    for (std::size_t k = 0; k < p.times.size(); ++k) {
      c.number(pk + ".times[" + std::to_string(k) + "]", p.times[k], NumberRange::non_negative(kMaxTimeLimit, "s"));
      c.number(pk + ".scale[" + std::to_string(k) + "]", p.scale[k],
               NumberRange::closed(0.0, kMaxProfileScale, "(a factor on the motion's speed)"));
    }
    if (p.times.front() != 0.0)
      c.fail(pk + ".times", "must start at 0 (times count from the trigger), got " +
                                c.shown(pk + ".times", format_number(p.times.front())));
    for (std::size_t k = 1; k < p.times.size(); ++k)
      if (!(p.times[k] > p.times[k - 1])) c.fail(pk + ".times", "must increase strictly, got " + c.shown(pk + ".times", "them"));
    // The fastest moment stays within the obstacle speed limit.
    const double peak = *std::max_element(p.scale.begin(), p.scale.end());
    double speed = 0.0;
    if (o.motion) speed = std::abs(o.motion->velocity);
    else if (o.path && o.path->kind == PathMotion::Kind::kVelocity) speed = norm(o.path->velocity);
    else if (o.path)
      for (std::size_t k = 1; k < o.path->times.size(); ++k)
        speed = std::max(speed, distance(o.path->points[k], o.path->points[k - 1]) / (o.path->times[k] - o.path->times[k - 1]));
    if (speed * peak > kMaxObstacleSpeed)
      c.fail(pk + ".scale", "makes the mover " + format_number(speed * peak) + " m/s fast, above the limit of " +
                                format_number(kMaxObstacleSpeed) + " m/s, got " + c.shown(pk + ".scale", "it"));
  }
  if (!o.path) return;
  const PathMotion& m = *o.path;
  if (m.kind == PathMotion::Kind::kVelocity) {
    c.point(key + ".motion.velocity", m.velocity);
    if (norm(m.velocity) > kMaxObstacleSpeed)
      c.fail(key + ".motion.velocity", "speed " + format_number(norm(m.velocity)) + " m/s is above the limit of " +
                                           format_number(kMaxObstacleSpeed) + " m/s, got " + c.shown(key + ".motion.velocity", "it"));
    if (!std::isinf(m.duration)) c.number(key + ".motion.duration", m.duration, NumberRange::positive(kMaxTimeLimit, "s"));
    return;
  }
  const std::string tk = key + ".motion.times";
  for (std::size_t k = 0; k < m.times.size(); ++k) {
    c.number(tk + "[" + std::to_string(k) + "]", m.times[k], NumberRange::non_negative(kMaxTimeLimit, "s"));
    c.point(key + ".motion.points[" + std::to_string(k) + "]", m.points[k]);
  }
  if (m.times.front() != 0.0) c.fail(tk, "must start at 0 (times count from the trigger), got " + c.shown(tk, format_number(m.times.front())));
  for (std::size_t k = 1; k < m.times.size(); ++k) {
    if (!(m.times[k] > m.times[k - 1])) c.fail(tk, "must increase strictly, got " + c.shown(tk, "them"));
    const double v = distance(m.points[k], m.points[k - 1]) / (m.times[k] - m.times[k - 1]);
    if (v > kMaxObstacleSpeed)
      c.fail(key + ".motion.points[" + std::to_string(k) + "]",
             "the segment from point " + std::to_string(k - 1) + " needs " + format_number(v) + " m/s, above the limit of " +
                 format_number(kMaxObstacleSpeed) + " m/s");
  }
  for (std::size_t k = 0; k < m.headings.size(); ++k)
    c.angle(key + ".motion.heading_deg[" + std::to_string(k) + "]", m.headings[k], NumberRange::closed(-3600.0, 3600.0, "deg"));
}

}  // namespace

bool valid_planner_name(const std::string& name) {
  if (name == "*") return true;
  if (name.empty() || name.size() > kMaxNameLength) return false;
  for (char c : name)
    if (!name_char(c, false)) return false;
  return true;
}

bool valid_param_key(const std::string& key) {
  if (key.empty() || key.size() > kMaxNameLength) return false;
  for (char c : key)
    if (!name_char(c, true)) return false;
  return true;
}

void check_scenario(const Scenario& s, const OriginMap* origins) {
  const Checker c(s, origins);
  c.name("name", s.name, "scenario name");

  // ---- robot ----
  const RobotSpec& r = s.robot;
  c.number("robot.length", r.length, NumberRange::positive(kMaxSize, "m"));
  c.number("robot.width", r.width, NumberRange::positive(kMaxSize, "m"));
  c.number("robot.wheelbase", r.wheelbase, NumberRange::positive(r.length, "m (at most the robot's length)"));
  c.angle("robot.max_steer_deg", r.max_steer, NumberRange{0.0, 89.0, true, false, "deg"});
  c.angle("robot.max_steer_rate_deg", r.max_steer_rate, NumberRange{0.0, 3600.0, true, false, "deg/s"});
  c.number("robot.max_speed", r.max_speed, NumberRange::positive(kMaxSpeed, "m/s"));
  c.number("robot.min_speed", r.min_speed,
           NumberRange{-kMaxSpeed, r.max_speed, false, true, "m/s (below max_speed)"});
  c.number("robot.max_accel", r.max_accel, NumberRange::positive(kMaxAccel, "m/s^2"));
  c.number("robot.max_decel", r.max_decel, NumberRange::positive(kMaxAccel, "m/s^2"));
  c.number("robot.v_ref", r.v_ref, NumberRange::positive(r.max_speed, "m/s (at most max_speed)"));
  c.number("robot.goal_tolerance", r.goal_tolerance, NumberRange::positive(kMaxSize, "m"));
  if (r.start_speed != 0.0)
    c.number("robot.start.speed", r.start_speed,
             NumberRange::closed(std::min(0.0, r.min_speed), r.max_speed, "m/s (from min_speed to max_speed)"));
  const NumberRange coord = NumberRange::magnitude(kMaxCoordinate, "m");
  c.number("robot.start.x", r.start.p.x, coord);
  c.number("robot.start.y", r.start.p.y, coord);
  c.angle("robot.start.theta_deg", r.start.theta, NumberRange::closed(-360.0, 360.0, "deg"));
  c.number("robot.goal.x", r.goal.x, coord);
  c.number("robot.goal.y", r.goal.y, coord);
  if (distance(r.start.p, r.goal) <= r.goal_tolerance)
    c.fail("robot.goal", "goal (" + format_number(r.goal.x) + ", " + format_number(r.goal.y) +
                             ") is within goal_tolerance " + format_number(r.goal_tolerance) +
                             " m of the start: the episode would end before it begins");

  // ---- sensor ----
  c.number("sensor.range", s.sensor.range, NumberRange::positive(kMaxSize, "m"));
  c.angle("sensor.fov_deg", s.sensor.fov, NumberRange{0.0, 360.0, true, false, "deg"});

  // ---- reference path ----
  if (s.reference_path.size() < 2 || s.reference_path.size() > kMaxPathPoints)
    c.fail("reference_path", "needs 2 to " + std::to_string(kMaxPathPoints) + " points, got " +
                                 std::to_string(s.reference_path.size()));
  double path_length = 0.0;
  for (std::size_t i = 0; i < s.reference_path.size(); ++i) {
    c.point("reference_path[" + std::to_string(i) + "]", s.reference_path[i]);
    if (i > 0) path_length += distance(s.reference_path[i - 1], s.reference_path[i]);
  }
  if (!(path_length > 0.0))
    c.fail("reference_path", "has zero length (all points coincide): " +
                                 c.shown("reference_path", format_number(s.reference_path[0].x) + ", " +
                                                               format_number(s.reference_path[0].y)));

  // ---- obstacles ----
  c.size("default_obstacle_size", s.default_obstacle_size);
  if (s.obstacles.size() > kMaxObstacles)
    c.fail("obstacles", "too many obstacles: " + std::to_string(s.obstacles.size()) + ", the limit is " +
                            std::to_string(kMaxObstacles));
  std::map<std::string, std::size_t> first_index;  // name → index of its first use
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const ObstacleSpec& o = s.obstacles[i];
    const std::string key = "obstacles[" + std::to_string(i) + "]";
    c.name(key + ".name", o.name, "obstacle name");
    if (auto [it, fresh] = first_index.emplace(o.name, i); !fresh) {
      const std::string first_key = "obstacles[" + std::to_string(it->second) + "]";
      c.fail(key + ".name", "duplicate obstacle name '" + o.name + "' (first used by " + first_key +
                                line_note(c.at(first_key)) + ")");
    }
    c.point(key + ".center", o.box.c);
    if (s.format == 2) check_format2_obstacle(c, key, o);
    c.size(key + ".size", o.box.size);
    if (o.trigger) check_trigger(c, key + ".trigger", *o.trigger);
    if (o.shared_trigger >= static_cast<int>(s.triggers.size())) c.fail(key + ".trigger", "refers to a trigger that does not exist");
    c.angle(key + ".yaw_deg", o.box.yaw, NumberRange::closed(-360.0, 360.0, "deg"));
    if (o.motion) {
      c.number(key + ".motion.trigger_distance", o.motion->trigger_distance,
               NumberRange::non_negative(kMaxSize, "m"));
      c.number(key + ".motion.velocity", o.motion->velocity,
               NumberRange::magnitude(kMaxObstacleSpeed, "m/s"));
      if (o.motion->velocity == 0.0)
        c.fail(key + ".motion.velocity", "must be non-zero for a moving obstacle (omit 'motion' for a static one), got " +
                                            c.shown(key + ".motion.velocity", "0"));
      c.number(key + ".motion.travel", o.motion->travel, NumberRange::positive(kMaxSize, "m"));
    }
  }

  // Start footprint and goal point must be free.
  const OrientedBox footprint{r.start.p, {r.length, r.width}, r.start.theta};
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const ObstacleSpec& o = s.obstacles[i];
    const std::string key = "obstacles[" + std::to_string(i) + "]";
    std::vector<ShapePiece> pieces;
    if (o.shape.kind != ShapeSpec::Kind::kBox) shape_pieces(o, obstacle_origin(o), pieces);
    const bool plain = o.shape.kind == ShapeSpec::Kind::kBox;
    if (plain ? boxes_overlap(footprint, o.box) : pieces_overlap_box(pieces, footprint))
      c.fail("robot.start", "the robot's start footprint " + describe_pose(r.start) + ", " +
                                format_number(r.length) + " x " + format_number(r.width) +
                                " m, overlaps obstacle '" + o.name + "' (" + key + line_note(c.at(key)) + ")");
    if (plain ? o.box.contains(r.goal) : pieces_contain(pieces, r.goal))
      c.fail("robot.goal", "goal (" + format_number(r.goal.x) + ", " + format_number(r.goal.y) +
                               ") is inside obstacle '" + o.name + "' (" + key + line_note(c.at(key)) + ")");
  }

  // ---- format 2: shared triggers, goal region ----
  for (std::size_t k = 0; k < s.triggers.size(); ++k) {
    const std::string key = "triggers." + s.triggers[k].name;
    c.name(key, s.triggers[k].name, "trigger name");
    check_trigger(c, key, s.triggers[k].trigger);
  }
  if (r.goal_region) {
    const GoalRegion& g = *r.goal_region;
    if (g.is_polygon) {
      check_convex(c, "robot.goal.polygon", g.polygon);
    } else if (g.box.size.x != 0.0 || g.box.size.y != 0.0) {
      c.point("robot.goal.box.center", g.box.c);
      c.size("robot.goal.box.size", g.box.size);
    }
    if (!std::isnan(g.heading)) {
      c.angle("robot.goal.heading_deg", g.heading, NumberRange::closed(-360.0, 360.0, "deg"));
      c.angle("robot.goal.heading_tolerance_deg", g.heading_tolerance, NumberRange{0.0, 180.0, true, false, "deg"});
    }
  }

  // ---- simulation ----
  c.number("sim.physics_rate", s.sim.physics_rate, NumberRange::positive(kMaxPhysicsRate, "Hz"));
  c.number("sim.control_rate", s.sim.control_rate,
           NumberRange::positive(s.sim.physics_rate, "Hz (at most physics_rate)"));
  const double ratio = s.sim.physics_rate / s.sim.control_rate;
  char ratio_text[32];
  std::snprintf(ratio_text, sizeof ratio_text, "%.6g", ratio);
  if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio)
    c.fail("sim.control_rate", "physics_rate " + format_number(s.sim.physics_rate) +
                                   " Hz must be an integer multiple of control_rate, got " +
                                   c.shown("sim.control_rate", format_number(s.sim.control_rate)) +
                                   " Hz (ratio " + ratio_text + ")");
  c.number("sim.time_limit", s.sim.time_limit, NumberRange::positive(kMaxTimeLimit, "s"));
  // Episode length: steps, and the obstacle snapshots a recorded run keeps.
  const double physics_steps = s.sim.time_limit * s.sim.physics_rate;
  const double control_steps = s.sim.time_limit * s.sim.control_rate;
  if (physics_steps > kMaxPhysicsSteps)
    c.fail("sim.time_limit", "time_limit " + format_number(s.sim.time_limit) + " s at physics_rate " +
                                 format_number(s.sim.physics_rate) + " Hz is " + format_number(physics_steps) +
                                 " physics steps; the limit is " + format_number(kMaxPhysicsSteps) +
                                 " (lower the time limit or the rate)");
  if (control_steps > kMaxControlSteps)
    c.fail("sim.time_limit", "time_limit " + format_number(s.sim.time_limit) + " s at control_rate " +
                                 format_number(s.sim.control_rate) + " Hz is " + format_number(control_steps) +
                                 " control steps; the limit is " + format_number(kMaxControlSteps) +
                                 " (lower the time limit or the rate)");
  const double snapshots = control_steps * static_cast<double>(s.obstacles.size());
  if (snapshots > kMaxObstacleSnapshots)
    c.fail("sim.time_limit", format_number(control_steps) + " control steps x " +
                                 std::to_string(s.obstacles.size()) + " obstacles = " + format_number(snapshots) +
                                 " obstacle snapshots; the limit is " + format_number(kMaxObstacleSnapshots) +
                                 " (fewer obstacles, a shorter time limit or a lower control rate)");

  // ---- planner parameter overrides ----
  for (const auto& [planner, overrides] : s.planner_params) {
    const std::string pkey = "planners." + planner;
    if (!valid_planner_name(planner))
      c.fail(pkey, "invalid planner name '" + planner + "': use \"*\" or letters, digits, '_' and '-'");
    for (const ParamOverride& o : overrides) {
      const std::string key = pkey + "." + o.key;
      auto fail_here = [&](const std::string& message) {
        SourceLocation where = o.where.line > 0 ? o.where : c.at(key);
        where.key_path = key;
        throw InputError(where, message);
      };
      if (!valid_param_key(o.key))
        fail_here("invalid parameter key '" + o.key + "': use letters, digits, '_', '-' and '.'");
      if (const double* d = std::get_if<double>(&o.value)) {
        if (!std::isfinite(*d)) fail_here("expected a finite number, got " + format_number(*d));
      } else if (const auto* list = std::get_if<std::vector<double>>(&o.value)) {
        if (list->size() > kMaxParamList)
          fail_here("list of " + std::to_string(list->size()) + " numbers is longer than the limit of " +
                    std::to_string(kMaxParamList));
        for (double v : *list)
          if (!std::isfinite(v)) fail_here("expected finite numbers, got " + format_number(v));
      } else {
        const std::string& str = std::get<std::string>(o.value);
        if (str.size() > kMaxParamString)
          fail_here("string is longer than the limit of " + std::to_string(kMaxParamString) + " bytes");
        for (unsigned char ch : str)
          if (ch < 0x20 || ch == 0x7f) fail_here("string contains a control character");
      }
    }
  }
}

}  // namespace scenario_detail

void validate_scenario(const Scenario& s) { scenario_detail::check_scenario(s, nullptr); }

}  // namespace occnav
