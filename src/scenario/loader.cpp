// Scenario YAML: reading (strict, through yaml_reader) and writing (scenario_to_yaml).
// The key names are documented, key by key, in scenarios/paper.yaml.
#include "occnav/scenario/loader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "occnav/scenario/yaml_reader.hpp"
#include "scenario_checks.hpp"
#include "scenario_reader.hpp"

namespace occnav {

namespace scenario_detail {

Scenario ScenarioReader::read(const YamlValue& root) {
  Scenario s;
  root.expect_map();
  const bool has_format = root.find("format").has_value();
  if (auto f = root.find("format")) {
    remember(*f);
    s.format = static_cast<int>(f->as_int(1, 2));
  }
  if (!has_format)  // format 1 as it always was (the same messages)
    root.check_keys({"name", "seed", "robot", "sensor", "reference_path", "default_obstacle_size", "obstacles",
                     "sim", "planners"});
  else if (s.format == 1)
    root.check_keys({"format", "name", "seed", "robot", "sensor", "reference_path", "default_obstacle_size",
                     "obstacles", "sim", "planners"});
  else
    root.check_keys({"format", "name", "seed", "robot", "sensor", "reference_path", "default_obstacle_size",
                     "obstacles", "triggers", "sim", "planners", "expect"});
  s.name = name(root.require("name"));
  if (auto v = root.find("seed")) {
    remember(*v);
    s.seed = v->as_uint64();
  }

  read_robot(root.require("robot"), s.robot, s.format);

  if (auto sensor = root.find("sensor")) {
    sensor->expect_map();
    if (s.format == 1) sensor->check_keys({"range", "fov_deg"});
    else sensor->check_keys({"range", "fov_deg", "visibility"});
    number(*sensor, "range", s.sensor.range);
    angle(*sensor, "fov_deg", s.sensor.fov);
    if (auto vis = sensor->find("visibility")) {
      remember(*vis);
      const std::string rule = vis->as_string(64);
      if (rule == "centre" || rule == "center") s.sensor.visibility = VisibilityRule::kCentre;
      else if (rule == "boundary") s.sensor.visibility = VisibilityRule::kBoundary;
      else vis->fail("expected \"centre\" or \"boundary\", got " + vis->text());
    }
  }

  if (auto path = root.find("reference_path")) {
    remember(*path);
    path->expect_sequence();
    if (path->size() < 2 || path->size() > scenario_detail::kMaxPathPoints)
      path->fail("needs 2 to " + std::to_string(scenario_detail::kMaxPathPoints) + " points [x, y], got " +
                 std::to_string(path->size()) + ": " + path->text());
    for (const YamlValue& p : path->elements()) s.reference_path.push_back(pair(p));
  } else {
    s.reference_path = {s.robot.start.p, s.robot.goal};
  }

  if (auto size = root.find("default_obstacle_size")) s.default_obstacle_size = pair(*size);
  if (s.format == 2) {
    // Shared triggers first: obstacles refer to them by name.
    if (auto triggers = root.find("triggers")) read_triggers_v2(*triggers, s);
    if (auto obstacles = root.find("obstacles")) read_obstacles_v2(*obstacles, s);
    if (auto expect = root.find("expect")) read_expect_v2(*expect, s);
  } else if (auto obstacles = root.find("obstacles")) {
    read_obstacles(*obstacles, s);
  }

  if (auto sim = root.find("sim")) {
    sim->expect_map();
    sim->check_keys({"physics_rate", "control_rate", "time_limit", "stop_on_collision"});
    number(*sim, "physics_rate", s.sim.physics_rate);
    number(*sim, "control_rate", s.sim.control_rate);
    number(*sim, "time_limit", s.sim.time_limit);
    flag(*sim, "stop_on_collision", s.sim.stop_on_collision);
  }

  if (auto planners = root.find("planners")) read_planners(*planners, s);
  return s;
}

void ScenarioReader::read_robot(const YamlValue& robot, RobotSpec& r, int format) {
  robot.expect_map();
  robot.check_keys({"length", "width", "wheelbase", "max_steer_deg", "max_steer_rate_deg", "max_speed",
                    "min_speed", "max_accel", "max_decel", "v_ref", "start", "goal", "goal_tolerance"});
  number(robot, "length", r.length);
  number(robot, "width", r.width);
  number(robot, "wheelbase", r.wheelbase);
  angle(robot, "max_steer_deg", r.max_steer);
  angle(robot, "max_steer_rate_deg", r.max_steer_rate);
  number(robot, "max_speed", r.max_speed);
  number(robot, "min_speed", r.min_speed);
  number(robot, "max_accel", r.max_accel);
  number(robot, "max_decel", r.max_decel);
  number(robot, "v_ref", r.v_ref);
  number(robot, "goal_tolerance", r.goal_tolerance);

  const YamlValue start = robot.require("start");
  remember(start);
  start.expect_map();
  if (format == 2) start.check_keys({"x", "y", "theta_deg", "speed"});
  else start.check_keys({"x", "y", "theta_deg"});
  r.start.p = {number(start.require("x")), number(start.require("y"))};
  r.start.theta = 0.0;
  angle(start, "theta_deg", r.start.theta);
  number(start, "speed", r.start_speed);

  const YamlValue goal = robot.require("goal");
  remember(goal);
  if (format == 2) {
    read_goal_v2(goal, r);
    return;
  }
  goal.expect_map();
  goal.check_keys({"x", "y"});
  r.goal = {number(goal.require("x")), number(goal.require("y"))};
}

void ScenarioReader::read_obstacles(const YamlValue& list, Scenario& s) {
  remember(list);
  list.expect_sequence();
  // Count first: never build more than the limit allows.
  if (list.size() > scenario_detail::kMaxObstacles)
    list.fail("too many obstacles: " + std::to_string(list.size()) + ", the limit is " +
              std::to_string(scenario_detail::kMaxObstacles));
  for (const YamlValue& item : list.elements()) {
    remember(item);
    item.expect_map();
    item.check_keys({"name", "center", "size", "yaw_deg", "motion"});
    ObstacleSpec o;
    o.where = item.where();
    o.name = name(item.require("name"));
    o.box.c = pair(item.require("center"));
    o.box.size = s.default_obstacle_size;
    if (auto size = item.find("size")) o.box.size = pair(*size);
    angle(item, "yaw_deg", o.box.yaw);
    if (auto motion = item.find("motion")) {
      remember(*motion);
      motion->expect_map();
      motion->check_keys({"trigger_distance", "velocity", "travel"});
      LateralMotion m;
      number(*motion, "trigger_distance", m.trigger_distance);
      number(*motion, "velocity", m.velocity);
      number(*motion, "travel", m.travel);
      o.motion = m;
    }
    s.obstacles.push_back(std::move(o));
  }
}

ParamValue ScenarioReader::param_value(const YamlValue& v) {
  remember(v);
  if (v.is_sequence()) return v.as_double_list({}, scenario_detail::kMaxParamList);
  if (v.is_scalar()) {
    if (v.is_plain_scalar()) {
      // A plain .nan / .inf is a broken number, not a string.
      std::string lower = v.node().Scalar();
      for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
      if (!lower.empty() && (lower[0] == '+' || lower[0] == '-')) lower.erase(0, 1);
      if (lower == ".nan" || lower == "nan" || lower == ".inf" || lower == "inf" || lower == "infinity")
        return v.as_double();
      const std::string kind = v.kind_name();
      if (kind == "a number") return v.as_double();
      if (kind == "a bool") return v.as_bool() ? 1.0 : 0.0;
    }
    return v.as_string(scenario_detail::kMaxParamString, true);
  }
  v.fail("expected a number, a list of numbers, true/false or a string, got " + v.kind_and_text());
}

void ScenarioReader::read_planners(const YamlValue& planners, Scenario& s) {
  remember(planners);
  for (const auto& [planner, params] : planners.entries()) {
    if (!scenario_detail::valid_planner_name(planner))
      params.fail("invalid planner name '" + planner + "': use \"*\" or letters, digits, '_' and '-'");
    params.expect_map();
    auto& overrides = s.planner_params[planner];
    for (const auto& [key, value] : params.entries()) {
      if (!scenario_detail::valid_param_key(key))
        value.fail("invalid parameter key '" + key + "': use letters, digits, '_', '-' and '.'");
      overrides.push_back({key, param_value(value), value.where()});
    }
  }
}

}  // namespace scenario_detail

namespace {

using scenario_detail::kRadPerDeg;
using scenario_detail::OriginMap;
using scenario_detail::ScenarioReader;

// ---- writing ----

// YAML double-quoted string (names and strings are free of control characters once validated).
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}

std::string num(double v) { return format_number(v); }

// An angle in degrees whose text the loader turns back into exactly `rad`: the nearest degree
// values are tried and the shortest text that converts back exactly is used.
std::string degrees(double rad) {
  const double d0 = rad / kRadPerDeg;
  std::string best;
  double cand = d0;
  for (int k = 0; k < 4; ++k) cand = std::nextafter(cand, -INFINITY);
  for (int k = 0; k <= 8; ++k, cand = std::nextafter(cand, INFINITY)) {
    if (cand * kRadPerDeg != rad) continue;
    const std::string t = format_number(cand);
    if (best.empty() || t.size() < best.size()) best = t;
  }
  return best.empty() ? format_number(d0) : best;
}

std::string vec(Vec2 v) {
  std::string out = "[";
  out += num(v.x);
  out += ", ";
  out += num(v.y);
  out += "]";
  return out;
}

std::string points_yaml(const std::vector<Vec2>& pts) {
  std::string out = "[";
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (i > 0) out += ", ";
    out += vec(pts[i]);
  }
  return out + "]";
}

std::string trigger_v2(const TriggerSpec& t) {
  using K = TriggerSpec::Kind;
  switch (t.kind) {
    case K::kDistance: return "{kind: distance, distance: " + num(t.distance) + "}";
    case K::kPoint: return "{kind: point, point: " + vec(t.point) + ", distance: " + num(t.distance) + "}";
    case K::kTime: return "{kind: time, time: " + num(t.time) + "}";
    case K::kVisible: return "{kind: visible}";
    case K::kRegion:
      return "{kind: region, center: " + vec(t.region.c) + ", size: " + vec(t.region.size) + ", yaw_deg: " +
             degrees(t.region.yaw) + "}";
  }
  return "{}";
}

void write_goal_v2(std::ostringstream& y, const RobotSpec& r) {
  y << "  goal: {";
  const GoalRegion* g = r.goal_region ? &*r.goal_region : nullptr;
  if (g == nullptr || (!g->is_polygon && g->box.size.x == 0.0 && g->box.size.y == 0.0)) {
    y << "x: " << num(r.goal.x) << ", y: " << num(r.goal.y);
  } else if (g->is_polygon) {
    y << "polygon: " << points_yaml(g->polygon);
  } else {
    y << "box: {center: " << vec(g->box.c) << ", size: " << vec(g->box.size) << ", yaw_deg: " << degrees(g->box.yaw) << "}";
  }
  if (g != nullptr && !std::isnan(g->heading))
    y << ", heading_deg: " << degrees(g->heading) << ", heading_tolerance_deg: " << degrees(g->heading_tolerance);
  y << "}\n";
}

void write_obstacle_v2(std::ostringstream& y, const Scenario& s, const ObstacleSpec& o) {
  using SK = ShapeSpec::Kind;
  y << "  - name: " << quoted(o.name) << "\n";
  const bool trajectory = o.path && o.path->kind == PathMotion::Kind::kTrajectory;
  if (!trajectory) y << "    center: " << vec(o.box.c) << "\n";
  if (!(trajectory && !o.path->headings.empty())) y << "    yaw_deg: " << degrees(o.box.yaw) << "\n";
  switch (o.shape.kind) {
    case SK::kBox: y << "    shape: {kind: box, size: " << vec(o.box.size) << "}\n"; break;
    case SK::kCircle: y << "    shape: {kind: circle, radius: " << num(o.shape.radius) << "}\n"; break;
    case SK::kPolygon: y << "    shape: {kind: polygon, vertices: " << points_yaml(o.shape.points) << "}\n"; break;
    case SK::kWall:
      y << "    shape: {kind: wall, thickness: " << num(o.shape.thickness) << ", points: " << points_yaml(o.shape.points)
        << "}\n";
      break;
  }
  std::string profile;  // ", profile: {...}" of the motion, or ""
  if (o.profile) {
    profile = ", profile: {times: [";
    for (std::size_t k = 0; k < o.profile->times.size(); ++k) profile += (k ? ", " : "") + num(o.profile->times[k]);
    profile += "], scale: [";
    for (std::size_t k = 0; k < o.profile->scale.size(); ++k) profile += (k ? ", " : "") + num(o.profile->scale[k]);
    profile += "]}";
  }
  if (o.motion) {
    y << "    motion: {kind: lateral, velocity: " << num(o.motion->velocity) << ", travel: " << num(o.motion->travel)
      << profile << "}\n";
  } else if (o.path && o.path->kind == PathMotion::Kind::kVelocity) {
    y << "    motion: {kind: velocity, velocity: " << vec(o.path->velocity);
    if (!std::isinf(o.path->duration)) y << ", duration: " << num(o.path->duration);
    y << profile << "}\n";
  } else if (trajectory) {
    const PathMotion& m = *o.path;
    y << "    motion:\n      kind: trajectory\n      times: [";
    for (std::size_t k = 0; k < m.times.size(); ++k) y << (k ? ", " : "") << num(m.times[k]);
    y << "]\n      points: " << points_yaml(m.points) << "\n";
    if (!m.headings.empty()) {
      y << "      heading_deg: [";
      for (std::size_t k = 0; k < m.headings.size(); ++k) y << (k ? ", " : "") << degrees(m.headings[k]);
      y << "]\n";
    }
    if (!profile.empty()) y << "      " << profile.substr(2) << "\n";
  }
  if (o.shared_trigger >= 0) y << "    trigger: " << quoted(s.triggers[static_cast<std::size_t>(o.shared_trigger)].name) << "\n";
  else if (o.trigger) y << "    trigger: " << trigger_v2(*o.trigger) << "\n";
}

}  // namespace

Scenario load_scenario_text(const std::string& yaml_text, const std::string& file_name) {
  const YamlDocument doc = parse_yaml_text(yaml_text, file_name);
  OriginMap origins;
  Scenario s;
  try {
    scenario_detail::ScenarioReader reader(origins);
    s = reader.read(doc.root());
  } catch (const YAML::Exception& e) {
    // Not expected (the reader checks types before use); reported as bad input all the same.
    SourceLocation where;
    where.file = file_name;
    if (e.mark.line >= 0) {
      where.line = e.mark.line + 1;
      where.column = e.mark.column + 1;
    }
    throw InputError(where, "YAML error: " + e.msg);
  }
  s.source_file = file_name;
  scenario_detail::check_scenario(s, &origins);
  return s;
}

Scenario load_scenario_file(const std::string& path) {
  return load_scenario_text(read_input_file(path), path);
}

std::string scenario_to_yaml(const Scenario& s) {
  std::ostringstream y;
  const RobotSpec& r = s.robot;
  y << "# Scenario written by occnav (scenario_to_yaml); keys are documented in scenarios/paper.yaml.\n";
  if (s.format == 2) y << "format: 2\n";
  y << "name: " << quoted(s.name) << "\n";
  y << "seed: " << s.seed << "\n";
  y << "robot:\n";
  y << "  length: " << num(r.length) << "\n";
  y << "  width: " << num(r.width) << "\n";
  y << "  wheelbase: " << num(r.wheelbase) << "\n";
  y << "  max_steer_deg: " << degrees(r.max_steer) << "\n";
  y << "  max_steer_rate_deg: " << degrees(r.max_steer_rate) << "\n";
  y << "  max_speed: " << num(r.max_speed) << "\n";
  y << "  min_speed: " << num(r.min_speed) << "\n";
  y << "  max_accel: " << num(r.max_accel) << "\n";
  y << "  max_decel: " << num(r.max_decel) << "\n";
  y << "  v_ref: " << num(r.v_ref) << "\n";
  y << "  start: {x: " << num(r.start.p.x) << ", y: " << num(r.start.p.y) << ", theta_deg: "
    << degrees(r.start.theta);
  if (s.format == 2 && r.start_speed != 0.0) y << ", speed: " << num(r.start_speed);
  y << "}\n";
  if (s.format == 2) write_goal_v2(y, r);
  else y << "  goal: {x: " << num(r.goal.x) << ", y: " << num(r.goal.y) << "}\n";
  y << "  goal_tolerance: " << num(r.goal_tolerance) << "\n";
  y << "sensor:\n";
  y << "  range: " << num(s.sensor.range) << "\n";
  y << "  fov_deg: " << degrees(s.sensor.fov) << "\n";
  if (s.format == 2)
    y << "  visibility: " << (s.sensor.visibility == VisibilityRule::kBoundary ? "boundary" : "centre") << "\n";
  y << "reference_path:\n";
  for (const Vec2& p : s.reference_path) y << "  - " << vec(p) << "\n";
  if (s.reference_path.empty()) y << "  []\n";
  y << "default_obstacle_size: " << vec(s.default_obstacle_size) << "\n";
  if (s.obstacles.empty()) y << "obstacles: []\n";
  else y << "obstacles:\n";
  if (s.format == 2) {
    for (const ObstacleSpec& o : s.obstacles) write_obstacle_v2(y, s, o);
    if (!s.triggers.empty()) {
      y << "triggers:\n";
      for (const NamedTrigger& t : s.triggers) y << "  " << quoted(t.name) << ": " << trigger_v2(t.trigger) << "\n";
    }
    if (s.expect.collision || s.expect.success) {
      y << "expect: {";
      if (s.expect.collision) y << "collision: " << (*s.expect.collision ? "true" : "false");
      if (s.expect.collision && s.expect.success) y << ", ";
      if (s.expect.success) y << "success: " << (*s.expect.success ? "true" : "false");
      y << "}\n";
    }
  }
  for (const ObstacleSpec& o : s.obstacles) {
    if (s.format == 2) break;
    y << "  - {name: " << quoted(o.name) << ", center: " << vec(o.box.c) << ", size: " << vec(o.box.size)
      << ", yaw_deg: " << degrees(o.box.yaw);
    if (o.motion)
      y << ", motion: {trigger_distance: " << num(o.motion->trigger_distance)
        << ", velocity: " << num(o.motion->velocity) << ", travel: " << num(o.motion->travel) << "}";
    y << "}\n";
  }
  y << "sim:\n";
  y << "  physics_rate: " << num(s.sim.physics_rate) << "\n";
  y << "  control_rate: " << num(s.sim.control_rate) << "\n";
  y << "  time_limit: " << num(s.sim.time_limit) << "\n";
  y << "  stop_on_collision: " << (s.sim.stop_on_collision ? "true" : "false") << "\n";
  if (s.planner_params.empty()) y << "planners: {}\n";
  else y << "planners:\n";
  for (const auto& [planner, overrides] : s.planner_params) {
    if (overrides.empty()) {
      y << "  " << quoted(planner) << ": {}\n";
      continue;
    }
    y << "  " << quoted(planner) << ":\n";
    for (const ParamOverride& o : overrides) {
      y << "    " << quoted(o.key) << ": ";
      if (const double* d = std::get_if<double>(&o.value)) {
        y << num(*d);
      } else if (const auto* list = std::get_if<std::vector<double>>(&o.value)) {
        y << "[";
        for (std::size_t i = 0; i < list->size(); ++i) y << (i ? ", " : "") << num((*list)[i]);
        y << "]";
      } else {
        y << quoted(std::get<std::string>(o.value));
      }
      y << "\n";
    }
  }
  return y.str();
}

}  // namespace occnav
