// Format 2 of the scenario file: shapes, motions, triggers, goal regions and `expect:`. Types are
// checked here; ranges and cross-field rules in validate.cpp, as for format 1.
#include <algorithm>

#include "occnav/scenario/shape.hpp"
#include "scenario_reader.hpp"

namespace occnav::scenario_detail {

namespace {

std::string kind_of(ScenarioReader& r, const YamlValue& map) {
  const YamlValue k = map.require("kind");
  return r.name(k);
}

}  // namespace

std::vector<Vec2> ScenarioReader::points(const YamlValue& v, std::size_t min_count) {
  remember(v);
  v.expect_sequence();
  if (v.size() < min_count || v.size() > kMaxPathPoints)
    v.fail("needs " + std::to_string(min_count) + " to " + std::to_string(kMaxPathPoints) + " points [x, y], got " +
           std::to_string(v.size()) + ": " + v.text());
  std::vector<Vec2> out;
  for (const YamlValue& p : v.elements()) out.push_back(pair(p));
  return out;
}

OrientedBox ScenarioReader::region_v2(const YamlValue& v) {
  remember(v);
  v.expect_map();
  v.check_keys({"center", "size", "yaw_deg"});
  OrientedBox b;
  b.c = pair(v.require("center"));
  b.size = pair(v.require("size"));
  angle(v, "yaw_deg", b.yaw);
  return b;
}

void ScenarioReader::read_goal_v2(const YamlValue& goal, RobotSpec& r) {
  goal.expect_map();
  goal.check_keys({"x", "y", "box", "polygon", "heading_deg", "heading_tolerance_deg"});
  const bool point = goal.find("x") || goal.find("y");
  const int forms = (point ? 1 : 0) + (goal.find("box") ? 1 : 0) + (goal.find("polygon") ? 1 : 0);
  if (forms != 1)
    goal.fail("give exactly one of x and y (a point), box or polygon, got " + goal.kind_and_text());
  GoalRegion region;
  if (auto h = goal.find("heading_deg")) region.heading = number(*h) * kRadPerDeg;
  if (auto h = goal.find("heading_tolerance_deg")) region.heading_tolerance = number(*h) * kRadPerDeg;
  if (std::isnan(region.heading) != std::isnan(region.heading_tolerance))
    goal.fail("heading_deg and heading_tolerance_deg go together, got " + goal.kind_and_text());
  if (point) {
    r.goal = {number(goal.require("x")), number(goal.require("y"))};
    if (!std::isnan(region.heading)) {
      // A point with a heading: the tolerance circle as a region.
      region.is_polygon = false;
      region.box = {r.goal, {0.0, 0.0}, 0.0};
      region.radius = r.goal_tolerance;
      r.goal_region = region;
    }
    return;
  }
  if (auto box = goal.find("box")) {
    region.box = region_v2(*box);
  } else {
    region.is_polygon = true;
    region.polygon = points(*goal.find("polygon"), 3);
    if (polygon_signed_area(region.polygon) < 0.0) std::reverse(region.polygon.begin(), region.polygon.end());
  }
  r.goal_region = region;
  r.goal = region.centre();
}

TriggerSpec ScenarioReader::trigger_v2(const YamlValue& v) {
  remember(v);
  v.expect_map();
  TriggerSpec t;
  const std::string kind = kind_of(*this, v);
  using K = TriggerSpec::Kind;
  if (kind == "distance") {
    v.check_keys({"kind", "distance"});
    t.kind = K::kDistance;
    number(v, "distance", t.distance);
  } else if (kind == "point") {
    v.check_keys({"kind", "point", "distance"});
    t.kind = K::kPoint;
    t.point = pair(v.require("point"));
    number(v, "distance", t.distance);
  } else if (kind == "time") {
    v.check_keys({"kind", "time"});
    t.kind = K::kTime;
    t.time = number(v.require("time"));
  } else if (kind == "visible") {
    v.check_keys({"kind"});
    t.kind = K::kVisible;
  } else if (kind == "region") {
    v.check_keys({"kind", "center", "size", "yaw_deg"});
    t.kind = K::kRegion;
    t.region.c = pair(v.require("center"));
    t.region.size = pair(v.require("size"));
    angle(v, "yaw_deg", t.region.yaw);
  } else {
    v.require("kind").fail("unknown trigger kind '" + kind + "': use distance, point, time, visible or region");
  }
  return t;
}

void ScenarioReader::read_triggers_v2(const YamlValue& map, Scenario& s) {
  remember(map);
  map.expect_map();
  for (const auto& [name, value] : map.entries()) {
    NamedTrigger t;
    t.name = name;
    t.where = value.where();
    t.trigger = trigger_v2(value);
    s.triggers.push_back(std::move(t));
  }
}

void ScenarioReader::read_expect_v2(const YamlValue& map, Scenario& s) {
  remember(map);
  map.expect_map();
  map.check_keys({"collision", "success"});
  bool b = false;
  if (auto v = map.find("collision")) {
    flag(map, "collision", b);
    s.expect.collision = b;
  }
  if (auto v = map.find("success")) {
    flag(map, "success", b);
    s.expect.success = b;
  }
}

void ScenarioReader::read_obstacles_v2(const YamlValue& list, Scenario& s) {
  remember(list);
  list.expect_sequence();
  if (list.size() > kMaxObstacles)
    list.fail("too many obstacles: " + std::to_string(list.size()) + ", the limit is " + std::to_string(kMaxObstacles));
  using SK = ShapeSpec::Kind;
  for (const YamlValue& item : list.elements()) {
    remember(item);
    item.expect_map();
    item.check_keys({"name", "center", "size", "yaw_deg", "shape", "motion", "trigger"});
    ObstacleSpec o;
    o.where = item.where();
    o.name = name(item.require("name"));
    o.box.size = s.default_obstacle_size;
    angle(item, "yaw_deg", o.box.yaw);

    // ---- shape (coordinates in the obstacle's frame) ----
    if (auto shape = item.find("shape")) {
      remember(*shape);
      shape->expect_map();
      const std::string kind = kind_of(*this, *shape);
      if (kind == "box") {
        shape->check_keys({"kind", "size"});
        if (item.find("size")) item.require("size").fail("give the size once: in shape.size or in size, not both");
        o.box.size = pair(shape->require("size"));
      } else if (kind == "circle") {
        shape->check_keys({"kind", "radius"});
        o.shape.kind = SK::kCircle;
        o.shape.radius = number(shape->require("radius"));
      } else if (kind == "polygon") {
        shape->check_keys({"kind", "vertices"});
        o.shape.kind = SK::kPolygon;
        o.shape.points = points(shape->require("vertices"), 3);
        if (polygon_signed_area(o.shape.points) < 0.0) std::reverse(o.shape.points.begin(), o.shape.points.end());
      } else if (kind == "wall") {
        shape->check_keys({"kind", "points", "thickness"});
        o.shape.kind = SK::kWall;
        o.shape.points = points(shape->require("points"), 2);
        o.shape.thickness = number(shape->require("thickness"));
      } else {
        shape->require("kind").fail("unknown shape kind '" + kind + "': use box, circle, polygon or wall");
      }
      if (o.shape.kind != SK::kBox && item.find("size"))
        item.require("size").fail("'size' is for boxes; a " + kind + " takes its extent from shape");
    }
    if (auto size = item.find("size")) o.box.size = pair(*size);

    // ---- motion ----
    bool has_center = false;
    if (auto c = item.find("center")) {
      o.box.c = pair(*c);
      has_center = true;
    }
    if (auto motion = item.find("motion")) {
      remember(*motion);
      motion->expect_map();
      const std::string kind = kind_of(*this, *motion);
      if (kind == "lateral") {
        motion->check_keys({"kind", "velocity", "travel", "profile", "pause"});
        LateralMotion m;
        number(*motion, "velocity", m.velocity);
        number(*motion, "travel", m.travel);
        o.motion = m;
      } else if (kind == "velocity") {
        motion->check_keys({"kind", "velocity", "duration", "profile", "pause"});
        PathMotion m;
        m.kind = PathMotion::Kind::kVelocity;
        m.velocity = pair(motion->require("velocity"));
        number(*motion, "duration", m.duration);
        o.path = m;
      } else if (kind == "trajectory") {
        motion->check_keys({"kind", "times", "points", "heading_deg", "profile", "pause"});
        PathMotion m;
        m.kind = PathMotion::Kind::kTrajectory;
        const YamlValue times = motion->require("times");
        remember(times);
        m.times = times.as_double_list({}, kMaxPathPoints);
        m.points = points(motion->require("points"), 2);
        if (m.points.size() != m.times.size())
          motion->require("points").fail("needs one point per time (" + std::to_string(m.times.size()) + "), got " +
                                         std::to_string(m.points.size()));
        if (auto h = motion->find("heading_deg")) {
          remember(*h);
          for (double d : h->as_double_list({}, kMaxPathPoints)) m.headings.push_back(d * kRadPerDeg);
          if (m.headings.size() != m.times.size())
            h->fail("needs one heading per time (" + std::to_string(m.times.size()) + "), got " +
                    std::to_string(m.headings.size()));
          if (item.find("yaw_deg")) item.require("yaw_deg").fail("a trajectory with heading_deg sets the yaw; omit yaw_deg");
          o.box.yaw = m.headings.front();
        }
        // The obstacle starts at the first waypoint.
        if (has_center && !(o.box.c == m.points.front()))
          item.require("center").fail("a trajectory mover starts at its first point " + format_number(m.points[0].x) +
                                      ", " + format_number(m.points[0].y) + "; omit center or make it equal, got " +
                                      item.require("center").text());
        o.box.c = m.points.front();
        has_center = true;
        o.path = std::move(m);
      } else {
        motion->require("kind").fail("unknown motion kind '" + kind + "': use lateral, velocity or trajectory");
      }
      // Timing: a speed profile, or a pause as its shorthand (ranges: check_scenario).
      if (auto prof = motion->find("profile")) {
        if (motion->find("pause")) prof->fail("give either 'profile' or 'pause', not both");
        remember(*prof);
        prof->expect_map();
        prof->check_keys({"times", "scale"});
        SpeedProfile p;
        const YamlValue times = prof->require("times"), scale = prof->require("scale");
        remember(times);
        remember(scale);
        p.times = times.as_double_list({}, kMaxPathPoints);
        p.scale = scale.as_double_list({}, kMaxPathPoints);
        for (const YamlValue* values : {&times, &scale})  // each value's place, for range errors
          for (const auto& e : values->elements(0, kMaxPathPoints)) remember(e);
        if (p.times.empty()) times.fail("needs at least one time, got " + times.text());
        if (p.scale.size() != p.times.size())
          scale.fail("needs one scale per time (" + std::to_string(p.times.size()) + "), got " +
                     std::to_string(p.scale.size()));
        o.profile = std::move(p);
      } else if (auto pause = motion->find("pause")) {
        remember(*pause);
        pause->expect_map();
        pause->check_keys({"at", "duration"});
        const double at = number(pause->require("at")), dur = number(pause->require("duration"));
        SpeedProfile p;
        if (at > 0.0) p.times = {0.0, at, at + dur}, p.scale = {1.0, 0.0, 1.0};
        else p.times = {0.0, dur}, p.scale = {0.0, 1.0};
        if (!(at >= 0.0)) pause->require("at").fail("must be >= 0 s (from the trigger), got " + pause->require("at").text());
        if (!(dur > 0.0)) pause->require("duration").fail("must be > 0 s, got " + pause->require("duration").text());
        o.profile = std::move(p);
      }
    }
    if (!has_center) {
      if (o.shape.kind == SK::kPolygon || o.shape.kind == SK::kWall) o.box.c = {};  // coordinates are world ones
      else item.require("center");  // throws: missing required key
    }

    // ---- trigger ----
    if (auto trig = item.find("trigger")) {
      if (!o.is_mover()) trig->fail("a trigger needs a motion, got " + trig->kind_and_text());
      remember(*trig);
      if (trig->is_scalar()) {
        const std::string ref = trig->as_string(kMaxNameLength);
        const auto it = std::find_if(s.triggers.begin(), s.triggers.end(), [&](const NamedTrigger& t) { return t.name == ref; });
        if (it == s.triggers.end()) trig->fail("no trigger named '" + ref + "' under triggers:, got " + trig->text());
        o.shared_trigger = static_cast<int>(it - s.triggers.begin());
      } else {
        o.trigger = trigger_v2(*trig);
      }
    } else if (o.is_mover()) {
      o.trigger = TriggerSpec{};  // default: robot within 2 m of the shape
    }
    if (o.shape.kind != SK::kBox) {
      Vec2 offset;
      shape_local_bounds(o.shape, o.box.size, offset, o.box.size);
    }
    s.obstacles.push_back(std::move(o));
  }
}

}  // namespace occnav::scenario_detail
