// CommonRoad XML to a format 2 scenario (the mapping is documented in commonroad.hpp).
#include "occnav/import/commonroad.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <set>
#include <sstream>

#include "commonroad_xml.hpp"
#include "occnav/scenario/loader.hpp"
#include "occnav/scenario/shape.hpp"
#include "occnav/scenario/yaml_reader.hpp"
#include "occnav/sim/perception.hpp"
#include "occnav/sim/world.hpp"

namespace occnav {

namespace {

using commonroad::Shape;
using commonroad::XmlFile;

// CommonRoad's default ego vehicle (vehicle type 2), m.
constexpr double kEgoLength = 4.508, kEgoWidth = 1.610, kEgoWheelbase = 2.578;
// The fastest speed limit a scenario may have (validate_scenario's), m/s: a faster import is capped.
constexpr double kSpeedLimit = 100.0;

struct Lanelet {
  std::string id;
  std::vector<Vec2> left, right;
  std::vector<std::string> successors;
  std::string adj_left, adj_right;      // "" when none
  bool adj_left_same = false, adj_right_same = false;
  pugi::xml_node node;
};

// Ray-casting point-in-polygon (any simple polygon).
bool inside_polygon(const std::vector<Vec2>& poly, Vec2 p) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2 a = poly[i], b = poly[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

std::vector<Vec2> lanelet_polygon(const Lanelet& l) {
  std::vector<Vec2> poly = l.left;
  poly.insert(poly.end(), l.right.rbegin(), l.right.rend());
  return poly;
}

// Resamples a polyline to n points evenly spaced by arc length.
std::vector<Vec2> resample(const std::vector<Vec2>& pts, std::size_t n) {
  std::vector<double> s{0.0};
  for (std::size_t i = 1; i < pts.size(); ++i) s.push_back(s.back() + distance(pts[i - 1], pts[i]));
  std::vector<Vec2> out;
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double target = s.back() * static_cast<double>(i) / static_cast<double>(n - 1);
    while (k + 2 < pts.size() && s[k + 1] < target) ++k;
    const double span = s[k + 1] - s[k];
    const double u = span > 0.0 ? std::clamp((target - s[k]) / span, 0.0, 1.0) : 0.0;
    out.push_back(pts[k] + (pts[k + 1] - pts[k]) * u);
  }
  return out;
}

std::vector<Vec2> centre_line(const Lanelet& l) {
  std::vector<Vec2> a = l.left, b = l.right;
  if (a.size() != b.size()) {
    const std::size_t n = std::max(a.size(), b.size());
    a = resample(a, n);
    b = resample(b, n);
  }
  std::vector<Vec2> c;
  for (std::size_t i = 0; i < a.size(); ++i) c.push_back((a[i] + b[i]) * 0.5);
  return c;
}

// Douglas–Peucker simplification: drops points within `tol` of the simplified line.
void simplify(const std::vector<Vec2>& in, std::size_t i0, std::size_t i1, double tol, std::vector<char>& keep) {
  if (i1 <= i0 + 1) return;
  double worst = -1.0;
  std::size_t at = i0;
  for (std::size_t i = i0 + 1; i < i1; ++i) {
    const double d = point_segment_distance(in[i], in[i0], in[i1]);
    if (d > worst) worst = d, at = i;
  }
  if (worst <= tol) return;
  keep[at] = 1;
  simplify(in, i0, at, tol, keep);
  simplify(in, at, i1, tol, keep);
}
std::vector<Vec2> simplified(const std::vector<Vec2>& in, double tol) {
  std::vector<Vec2> dedup;
  for (const Vec2& p : in)
    if (dedup.empty() || distance(dedup.back(), p) > 1e-9) dedup.push_back(p);
  if (dedup.size() < 3) return dedup;
  std::vector<char> keep(dedup.size(), 0);
  keep.front() = keep.back() = 1;
  simplify(dedup, 0, dedup.size() - 1, tol, keep);
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < dedup.size(); ++i)
    if (keep[i]) out.push_back(dedup[i]);
  return out;
}

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

class Importer {
 public:
  Importer(const XmlFile& f, const CommonRoadOptions& o, CommonRoadImport& out) : f_(f), opt_(o), out_(out) {}
  void run(const pugi::xml_node& root);

 private:
  Vec2 scaled(Vec2 p) const { return p * opt_.scale; }
  Vec2 position(const pugi::xml_node& state, const std::string& who);
  void read_lanelet(const pugi::xml_node& n);
  void add_obstacle(const pugi::xml_node& n, const std::string& kind, bool dynamic);
  void add_static_shapes(const std::vector<Shape>& shapes, Pose at, const std::string& name, const pugi::xml_node& n);
  void read_planning_problem(const pugi::xml_node& root);
  void build_route_and_walls();

  const XmlFile& f_;
  const CommonRoadOptions& opt_;
  CommonRoadImport& out_;
  double dt_ = 0.1;
  std::vector<Lanelet> lanelets_;
  std::map<std::string, std::size_t> lanelet_index_;
  std::vector<std::string> goal_lanelets_;
  bool goal_from_route_ = false;             // the goal has no position: the route's end
  std::size_t route_end_ = 0;                // then: the lanelet it ends on
  std::map<std::string, int> uncertain_;     // states with an uncertain position, per element
  double time_of(int step) const {
    // k / (1/dt) when 1/dt is an integer: 3 steps of 0.1 s give 0.3, not 0.30000000000000004.
    const double inv = std::round(1.0 / dt_);
    return std::abs(inv * dt_ - 1.0) < 1e-12 ? static_cast<double>(step) / inv : static_cast<double>(step) * dt_;
  }
  Scenario& s() { return out_.scenario; }
};

Vec2 Importer::position(const pugi::xml_node& state, const std::string& who) {
  const pugi::xml_node pos = f_.child(state, "position");
  if (const pugi::xml_node p = pos.child("point")) return f_.point(p);
  // An uncertain position (a shape): its centre.
  const std::vector<Shape> shapes = commonroad::read_shapes(f_, pos);
  const Shape& sh = shapes.front();
  Vec2 c = sh.center;
  if (sh.kind == Shape::Kind::kPolygon) {
    c = {};
    for (const Vec2& v : sh.vertices) c += v;
    c = c / static_cast<double>(sh.vertices.size());
  }
  ++uncertain_[who];
  return c;
}

void Importer::read_lanelet(const pugi::xml_node& n) {
  Lanelet l;
  l.node = n;
  l.id = n.attribute("id").value();
  if (l.id.empty()) f_.fail(n, "a <lanelet> without an id");
  for (const pugi::xml_node& p : f_.child(n, "leftBound").children("point")) l.left.push_back(scaled(f_.point(p)));
  for (const pugi::xml_node& p : f_.child(n, "rightBound").children("point")) l.right.push_back(scaled(f_.point(p)));
  if (l.left.size() < 2 || l.right.size() < 2) f_.fail(n, "a lanelet bound needs at least 2 points");
  for (const pugi::xml_node& p : n.children("successor")) l.successors.push_back(p.attribute("ref").value());
  if (const pugi::xml_node a = n.child("adjacentLeft")) {
    l.adj_left = a.attribute("ref").value();
    l.adj_left_same = std::string(a.attribute("drivingDir").value()) == "same";
  }
  if (const pugi::xml_node a = n.child("adjacentRight")) {
    l.adj_right = a.attribute("ref").value();
    l.adj_right_same = std::string(a.attribute("drivingDir").value()) == "same";
  }
  lanelet_index_[l.id] = lanelets_.size();
  lanelets_.push_back(std::move(l));
}

void Importer::add_static_shapes(const std::vector<Shape>& shapes, Pose at, const std::string& name,
                                 const pugi::xml_node& n) {
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    const Shape& sh = shapes[k];
    ObstacleSpec o;
    o.name = shapes.size() > 1 ? name + "-" + std::to_string(k) : name;
    o.where = f_.at(n);
    const Vec2 c = scaled(to_world(at, sh.center));
    if (sh.kind == Shape::Kind::kRectangle) {
      o.box = {c, Vec2{sh.length, sh.width} * opt_.scale, wrap_angle(at.theta + sh.orientation)};
    } else if (sh.kind == Shape::Kind::kCircle) {
      o.shape.kind = ShapeSpec::Kind::kCircle;
      o.shape.radius = sh.radius * opt_.scale;
      o.box.c = c;
    } else {
      std::vector<Vec2> world;
      for (const Vec2& v : sh.vertices) world.push_back(scaled(to_world(at, v)));
      std::vector<Vec2> hull = convex_hull(world);
      if (hull.size() < 3) f_.fail(n, "a polygon of zero area");
      const double area = std::abs(polygon_signed_area(simplified(world, 0.0)));
      if (polygon_signed_area(hull) > 1.001 * area + 1e-9)
        out_.notes.push_back(o.name + ": a non-convex polygon, replaced by its convex hull");
      Vec2 m;
      for (const Vec2& v : hull) m += v;
      m = m / static_cast<double>(hull.size());
      o.shape.kind = ShapeSpec::Kind::kPolygon;
      o.box.c = m;
      for (const Vec2& v : hull) o.shape.points.push_back(v - m);
    }
    if (o.shape.kind != ShapeSpec::Kind::kBox) {
      Vec2 offset;
      shape_local_bounds(o.shape, o.box.size, offset, o.box.size);
    }
    s().obstacles.push_back(std::move(o));
    ++out_.static_obstacles;
  }
}

void Importer::add_obstacle(const pugi::xml_node& n, const std::string& kind, bool dynamic) {
  const std::string id = n.attribute("id").value();
  const std::string name = kind + "-" + id;
  const std::vector<Shape> shapes = commonroad::read_shapes(f_, f_.child(n, "shape"));
  if (kind == "environment") {  // world coordinates, no state
    add_static_shapes(shapes, Pose{}, name, n);
    return;
  }
  const pugi::xml_node init = f_.child(n, "initialState");
  bool interval = false;
  Pose at{position(init, name), 0.0};
  if (const pugi::xml_node o = init.child("orientation")) at.theta = f_.exact_or_middle(o, &interval);
  if (interval) out_.notes.push_back(name + ": an orientation interval is reduced to its middle");
  for (const char* extra : {"signalState", "signalSeries"})
    if (n.child(extra)) out_.unmapped.push_back(name + ": <" + extra + "> (signals are not modelled)");
  const pugi::xml_node traj = n.child("trajectory");
  if (!dynamic || !traj) {
    if (dynamic) {
      const char* pred = n.child("occupancySet") ? "an occupancySet prediction" : "no trajectory";
      out_.unmapped.push_back(name + ": " + pred + " (only trajectories become motions); kept static at its initial state");
    }
    add_static_shapes(shapes, at, name, n);
    return;
  }
  if (shapes.size() > 1) f_.fail(n.child("shape"), "a moving <shapeGroup> is not supported");
  const Shape& sh = shapes.front();
  ObstacleSpec o;
  o.name = name;
  o.where = f_.at(n);
  // Shape in the mover's frame (origin: the state's position, heading: its orientation).
  if (sh.kind == Shape::Kind::kCircle) {
    o.shape.kind = ShapeSpec::Kind::kCircle;
    o.shape.radius = sh.radius * opt_.scale;
    if (!(sh.center == Vec2{})) out_.notes.push_back(name + ": the circle's centre offset is dropped");
  } else if (sh.kind == Shape::Kind::kRectangle && sh.center == Vec2{} && sh.orientation == 0.0) {
    o.box.size = Vec2{sh.length, sh.width} * opt_.scale;
  } else {
    std::vector<Vec2> v = sh.vertices;
    if (sh.kind == Shape::Kind::kRectangle) {
      const OrientedBox b{sh.center, {sh.length, sh.width}, sh.orientation};
      Vec2 c[4];
      b.corners(c);
      v.assign(c, c + 4);
    }
    for (Vec2& p : v) p = scaled(p);
    o.shape.kind = ShapeSpec::Kind::kPolygon;
    o.shape.points = convex_hull(v);
  }
  PathMotion m;
  m.kind = PathMotion::Kind::kTrajectory;
  int t0 = 0;
  if (const pugi::xml_node t = init.child("time")) t0 = static_cast<int>(std::lround(f_.exact_or_middle(t)));
  m.times.push_back(0.0);
  m.points.push_back(scaled(at.p));
  m.headings.push_back(at.theta);
  int last = t0;
  for (const pugi::xml_node& st : traj.children("state")) {
    bool iv = false;
    const int step = static_cast<int>(std::lround(f_.exact_or_middle(f_.child(st, "time"), &iv)));
    if (step <= last) f_.fail(st, "time step " + std::to_string(step) + " does not follow " + std::to_string(last));
    last = step;
    m.times.push_back(time_of(step - t0));
    m.points.push_back(scaled(position(st, name)));
    double h = m.headings.back();
    if (const pugi::xml_node ori = st.child("orientation")) h = f_.exact_or_middle(ori, &iv);
    // Unwrapped, so that interpolation never turns the long way round.
    m.headings.push_back(m.headings.back() + wrap_angle(h - m.headings.back()));
  }
  if (m.times.size() < 2) f_.fail(traj, "a trajectory without states");
  if (t0 > 0)
    out_.unmapped.push_back(name + ": appears at time step " + std::to_string(t0) +
                            "; occnav has it in place from the start (at its first state)");
  out_.notes.push_back(name + ": held at its last state after t = " + format_number(m.times.back()) +
                       " s (CommonRoad: it leaves the scene)");
  o.box.c = m.points.front();
  o.box.yaw = m.headings.front();
  o.path = std::move(m);
  TriggerSpec trig;
  trig.kind = TriggerSpec::Kind::kTime;
  trig.time = time_of(t0);
  o.trigger = trig;
  if (o.shape.kind != ShapeSpec::Kind::kBox) {
    Vec2 offset;
    shape_local_bounds(o.shape, o.box.size, offset, o.box.size);
  }
  s().obstacles.push_back(std::move(o));
  ++out_.movers;
}

void Importer::read_planning_problem(const pugi::xml_node& root) {
  pugi::xml_node pp;
  std::vector<std::string> others;
  for (const pugi::xml_node& p : root.children("planningProblem")) {
    const std::string id = p.attribute("id").value();
    if (!pp && (opt_.planning_problem.empty() || id == opt_.planning_problem)) pp = p;
    else others.push_back(id);
  }
  if (!pp && opt_.start && opt_.goal && opt_.planning_problem.empty()) {
    // No planning problem: the start and goal the caller gave.
    s().name = std::string(root.attribute("benchmarkID").value());
    RobotSpec& r = s().robot;
    r.length = kEgoLength * opt_.scale;
    r.width = kEgoWidth * opt_.scale;
    r.wheelbase = kEgoWheelbase * opt_.scale;
    r.start = {scaled(opt_.start->p), opt_.start->theta};
    r.goal = scaled(*opt_.goal);
    r.goal_tolerance = 2.0 * opt_.scale;
    out_.notes.push_back("no planningProblem: start and goal from --start and --goal");
    s().sim.time_limit = std::min(3600.0, std::max(1.5 * distance(r.start.p, r.goal) / r.v_ref, 10.0));
    return;
  }
  if (!pp) {
    if (!opt_.planning_problem.empty())
      throw InputError(f_.at(root), "no planningProblem with id " + opt_.planning_problem +
                                        (others.empty() ? std::string(" (the file has none)") : " (ids: " + join(others) + ")"));
    throw InputError(f_.at(root), "the file has no planningProblem: give the start and goal with --start X,Y,THETA_DEG and --goal X,Y");
  }
  if (!others.empty()) out_.unmapped.push_back("planningProblem " + join(others) + ": not imported (choose with --planning-problem)");
  s().name = std::string(root.attribute("benchmarkID").value()) + "-pp" + pp.attribute("id").value();
  RobotSpec& r = s().robot;
  const double k = opt_.scale;
  r.length = kEgoLength * k;
  r.width = kEgoWidth * k;
  r.wheelbase = kEgoWheelbase * k;
  const pugi::xml_node init = f_.child(pp, "initialState");
  r.start.p = scaled(position(init, "planningProblem"));
  if (const pugi::xml_node o = init.child("orientation")) r.start.theta = wrap_angle(f_.exact_or_middle(o));
  double v0 = 0.0;
  if (const pugi::xml_node v = init.child("velocity")) {
    bool interval = false;
    v0 = f_.exact_or_middle(v, &interval) * k;
    if (interval) out_.notes.push_back("planningProblem initialState: a velocity interval is reduced to its middle, " + format_number(v0) + " m/s");
  }
  // The initial speed is also the reference speed, unless the car starts (nearly) at rest: then
  // occnav's default (1.8 m/s, not scaled).
  r.v_ref = v0 >= 1.0 * k ? v0 : r.v_ref;
  r.max_speed = std::min(kSpeedLimit, std::max(1.25 * r.v_ref, r.v_ref + 1.0));
  if (r.v_ref > r.max_speed) {
    out_.unmapped.push_back("planningProblem initialState velocity " + format_number(v0) + " m/s: above the " +
                            format_number(kSpeedLimit) + " m/s a scenario allows, v_ref and max_speed are " +
                            format_number(kSpeedLimit) + " m/s");
    r.v_ref = r.max_speed;
  }
  r.max_accel = 3.0 * k;
  r.max_decel = 8.0 * k;
  // The car starts rolling along its start heading at the initial speed (format 2 start.speed),
  // within the speeds the robot can drive: [min(0, min_speed), max_speed].
  const double lowest = std::min(0.0, r.min_speed);
  r.start_speed = std::clamp(v0, lowest, r.max_speed);
  if (r.start_speed != v0)
    out_.unmapped.push_back("planningProblem initialState velocity " + format_number(v0) + " m/s: outside the robot's speeds [" +
                            format_number(lowest) + ", " + format_number(r.max_speed) + "] m/s, the car starts at " +
                            format_number(r.start_speed) + " m/s");
  for (const char* extra : {"yawRate", "slipAngle", "acceleration"})
    if (init.child(extra) && f_.exact_or_middle(init.child(extra)) != 0.0)
      out_.unmapped.push_back(std::string("planningProblem initialState ") + extra + ": not modelled");

  std::vector<pugi::xml_node> goals;
  for (const pugi::xml_node& g : pp.children("goalState")) goals.push_back(g);
  if (goals.empty()) f_.fail(pp, "a planningProblem without a goalState");
  if (goals.size() > 1) out_.unmapped.push_back("planningProblem: " + std::to_string(goals.size() - 1) + " further goalState(s) not imported (the first is the goal)");
  const pugi::xml_node g = goals.front();
  GoalRegion region;
  bool has_region = false;
  if (const pugi::xml_node pos = g.child("position")) {
    if (pos.child("lanelet")) {
      std::vector<Vec2> pts;
      for (const pugi::xml_node& l : pos.children("lanelet")) {
        const std::string ref = l.attribute("ref").value();
        if (!lanelet_index_.count(ref)) f_.fail(l, "goal lanelet " + ref + " does not exist");
        goal_lanelets_.push_back(ref);
        const std::vector<Vec2> poly = lanelet_polygon(lanelets_[lanelet_index_[ref]]);
        pts.insert(pts.end(), poly.begin(), poly.end());
      }
      region.is_polygon = true;
      region.polygon = convex_hull(pts);
      out_.notes.push_back("goal: lanelet " + join(goal_lanelets_) + ", as the convex hull of its bounds");
      has_region = true;
    } else {
      const std::vector<Shape> shapes = commonroad::read_shapes(f_, pos);
      if (shapes.size() > 1) out_.unmapped.push_back("goal: " + std::to_string(shapes.size() - 1) + " further goal shape(s) not imported");
      const Shape& sh = shapes.front();
      if (sh.kind == Shape::Kind::kCircle) {
        r.goal = scaled(sh.center);
        r.goal_tolerance = sh.radius * k;
      } else if (sh.kind == Shape::Kind::kRectangle) {
        region.box = {scaled(sh.center), Vec2{sh.length, sh.width} * k, sh.orientation};
        has_region = true;
      } else {
        std::vector<Vec2> v;
        for (const Vec2& p : sh.vertices) v.push_back(scaled(p));
        region.is_polygon = true;
        region.polygon = convex_hull(v);
        has_region = true;
      }
    }
  } else {
    out_.unmapped.push_back("goal: no position (only time or speed conditions); the goal is the end of the longest lanelet chain from the start");
    goal_from_route_ = true;
  }
  if (const pugi::xml_node o = g.child("orientation")) {
    double half = 0.0;
    const double mid = f_.exact_or_middle(o, nullptr, &half);
    if (half < kPi) {
      region.heading = wrap_angle(mid);
      region.heading_tolerance = std::max(half, 1e-3);
      if (!has_region) {  // a point goal with a heading
        region.box = {r.goal, {0.0, 0.0}, 0.0};
        region.radius = r.goal_tolerance;
        has_region = true;
      }
    }
  }
  if (g.child("time"))
    out_.unmapped.push_back("goal: time interval [" + format_number(f_.number(g.child("time"), "intervalStart") * dt_) + ", " +
                            format_number(f_.number(g.child("time"), "intervalEnd") * dt_) + "] s is not a success condition in occnav");
  for (const char* extra : {"velocity", "yawRate"})
    if (g.child(extra)) out_.unmapped.push_back(std::string("goal: ") + extra + " interval is not a success condition in occnav");
  if (has_region) {
    r.goal_region = region;
    r.goal = region.centre();
    if (region.contains(Pose{r.start.p, region.heading}) && region.radius == 0.0) {
      // Reached at the first step: CommonRoad's goal means "be there at the goal time".
      r.goal_region.reset();
      r.goal_tolerance = 2.0 * k;
      out_.notes.push_back("goal: the region contains the start, so the goal is its centre (tolerance " +
                           format_number(r.goal_tolerance) + " m, heading condition dropped)");
    }
  }
  double tmax = 0.0;
  if (g.child("time")) tmax = f_.number(g.child("time"), "intervalEnd") * dt_;
  s().sim.time_limit = std::min(3600.0, std::max({tmax, 1.5 * distance(r.start.p, r.goal) / r.v_ref, 10.0}));
}

void Importer::build_route_and_walls() {
  const RobotSpec& r = s().robot;
  std::vector<std::size_t> start_lanes;
  for (std::size_t i = 0; i < lanelets_.size(); ++i)
    if (inside_polygon(lanelet_polygon(lanelets_[i]), r.start.p)) start_lanes.push_back(i);
  if (goal_from_route_) {
    // The end of the longest successor chain (by lanelet count, then first found) from the start.
    std::vector<std::size_t> best;
    std::vector<std::vector<std::size_t>> stack;
    for (std::size_t i : start_lanes) stack.push_back({i});
    while (!stack.empty()) {
      std::vector<std::size_t> chain = std::move(stack.back());
      stack.pop_back();
      if (chain.size() > best.size()) best = chain;
      if (chain.size() > lanelets_.size()) continue;
      for (const std::string& id : lanelets_[chain.back()].successors) {
        auto it = lanelet_index_.find(id);
        if (it == lanelet_index_.end() || std::find(chain.begin(), chain.end(), it->second) != chain.end()) continue;
        std::vector<std::size_t> next = chain;
        next.push_back(it->second);
        stack.push_back(std::move(next));
      }
    }
    if (best.empty()) throw InputError(f_.at(f_.root()), "the goal has no position and the start is on no lanelet: no goal to import");
    route_end_ = best.back();
    const std::vector<Vec2> c = centre_line(lanelets_[best.back()]);
    s().robot.goal = c.back();
    s().robot.goal_tolerance = 2.0 * opt_.scale;
    s().sim.time_limit = std::min(3600.0, std::max(s().sim.time_limit, 1.5 * distance(r.start.p, r.goal) / r.v_ref));
  }
  std::set<std::size_t> goal_lanes;
  for (const std::string& id : goal_lanelets_) goal_lanes.insert(lanelet_index_[id]);
  if (goal_from_route_) goal_lanes.insert(route_end_);
  if (goal_lanes.empty())
    for (std::size_t i = 0; i < lanelets_.size(); ++i)
      if (inside_polygon(lanelet_polygon(lanelets_[i]), r.goal)) goal_lanes.insert(i);

  // Breadth-first over successors, then same-direction neighbours (successors first: fewer lane changes).
  std::vector<long> parent(lanelets_.size(), -2);
  std::vector<char> via_side(lanelets_.size(), 0);
  std::deque<std::size_t> queue;
  for (std::size_t i : start_lanes) parent[i] = -1, queue.push_back(i);
  long found = -1;
  while (!queue.empty() && found < 0) {
    const std::size_t i = queue.front();
    queue.pop_front();
    if (goal_lanes.count(i)) {
      found = static_cast<long>(i);
      break;
    }
    const Lanelet& l = lanelets_[i];
    std::vector<std::pair<std::string, bool>> next;
    for (const auto& id : l.successors) next.emplace_back(id, false);
    if (!l.adj_left.empty() && l.adj_left_same) next.emplace_back(l.adj_left, true);
    if (!l.adj_right.empty() && l.adj_right_same) next.emplace_back(l.adj_right, true);
    for (const auto& [id, side] : next) {
      auto it = lanelet_index_.find(id);
      if (it == lanelet_index_.end()) {
        out_.unmapped.push_back("lanelet " + l.id + ": refers to lanelet " + id + ", which does not exist");
        continue;
      }
      if (parent[it->second] != -2) continue;
      parent[it->second] = static_cast<long>(i);
      via_side[it->second] = side ? 1 : 0;
      queue.push_back(it->second);
    }
  }
  std::vector<std::size_t> route;
  for (long i = found; i >= 0; i = parent[static_cast<std::size_t>(i)]) route.push_back(static_cast<std::size_t>(i));
  std::reverse(route.begin(), route.end());

  std::vector<Vec2> path{r.start.p};
  if (route.empty()) {
    out_.notes.push_back(lanelets_.empty() ? "no lanelets: the reference path is the line from start to goal"
                                           : "no lanelet route from the start to the goal: the reference path is the line from start to goal");
  } else {
    std::vector<std::string> ids;
    for (std::size_t i : route) ids.push_back(lanelets_[i].id);
    out_.notes.push_back("route: lanelets " + join(ids));
    // Centre lines in order; only points ahead of the last one along the lane (a lane change
    // starts partway along the neighbour), and never past the goal.
    for (std::size_t i : route) {
      const std::vector<Vec2> c = centre_line(lanelets_[i]);
      for (std::size_t k = 0; k + 1 < c.size() || k + 1 == c.size(); ++k) {
        const Vec2 tangent = k + 1 < c.size() ? c[k + 1] - c[k] : c[k] - c[k - 1];
        if (dot(c[k] - path.back(), tangent) <= 0.0) continue;
        path.push_back(c[k]);
      }
    }
    // Cut the path where it passes closest to the goal.
    std::size_t best = path.size() - 1;
    for (std::size_t k = 0; k < path.size(); ++k)
      if (distance(path[k], r.goal) < distance(path[best], r.goal)) best = k;
    path.resize(best + 1);
  }
  if (distance(path.back(), r.goal) > 1e-9) path.push_back(r.goal);
  s().reference_path = simplified(path, 0.02 * opt_.scale);
  if (s().reference_path.size() < 2) s().reference_path = {r.start.p, r.goal};

  // Walls: the outer bounds of the route's lanelets and of their neighbours (the whole road).
  std::set<std::size_t> road;
  std::deque<std::size_t> todo(route.begin(), route.end());
  while (!todo.empty()) {
    const std::size_t i = todo.front();
    todo.pop_front();
    if (!road.insert(i).second) continue;
    for (const std::string& id : {lanelets_[i].adj_left, lanelets_[i].adj_right})
      if (!id.empty() && lanelet_index_.count(id)) todo.push_back(lanelet_index_[id]);
  }
  const double thickness = opt_.wall_thickness * opt_.scale;
  std::vector<std::string> off_route;
  for (std::size_t i = 0; i < lanelets_.size(); ++i) {
    const Lanelet& l = lanelets_[i];
    if (!road.count(i)) {
      off_route.push_back(l.id);
      continue;
    }
    // A wall lies outside its lanelet: its axis is the bound moved outward by half the thickness
    // (`outward` +1: to the left of the driving direction, -1: to the right).
    const auto add_wall = [&](const std::vector<Vec2>& bound, const char* side, double outward) {
      ObstacleSpec o;
      o.name = "lanelet-" + l.id + "-" + side;
      o.where = f_.at(l.node);
      o.shape.kind = ShapeSpec::Kind::kWall;
      o.shape.thickness = thickness;
      const std::vector<Vec2> axis = simplified(bound, 0.02 * opt_.scale);
      for (std::size_t k = 0; k < axis.size(); ++k) {
        const Vec2 a = axis[k > 0 ? k - 1 : k], b = axis[k + 1 < axis.size() ? k + 1 : k];
        const double len = norm(b - a);
        const Vec2 n = len > 0.0 ? perp((b - a) / len) : Vec2{};
        o.shape.points.push_back(axis[k] + n * (outward * 0.5 * thickness));
      }
      Vec2 offset;
      shape_local_bounds(o.shape, o.box.size, offset, o.box.size);
      std::vector<ShapePiece> pieces;
      shape_pieces(o, obstacle_origin(o), pieces);
      const OrientedBox footprint{r.start.p, {r.length, r.width}, r.start.theta};
      if (pieces_overlap_box(pieces, footprint) || pieces_contain(pieces, r.goal)) {
        out_.unmapped.push_back(o.name + ": a wall on the start footprint or the goal, left out");
        return;
      }
      s().obstacles.push_back(std::move(o));
      ++out_.walls;
    };
    if (l.adj_left.empty()) add_wall(l.left, "left", 1.0);
    if (l.adj_right.empty()) add_wall(l.right, "right", -1.0);
  }
  if (!off_route.empty())
    out_.unmapped.push_back("lanelet " + join(off_route) + ": off the route (not beside it), bounds not mapped to walls");
}

void Importer::run(const pugi::xml_node& root) {
  if (!root) throw InputError(f_.at_offset(0), "not a CommonRoad file: no <commonRoad> root element");
  const std::string version = root.attribute("commonRoadVersion").value();
  if (version != "2020a" && version != "2018b")
    out_.notes.push_back("commonRoadVersion \"" + version + "\": read as 2020a");
  const pugi::xml_attribute step = root.attribute("timeStepSize");
  if (!step) f_.fail(root, "missing attribute timeStepSize");
  dt_ = step.as_double();
  if (!(dt_ > 0.0) || !std::isfinite(dt_)) f_.fail(root, std::string("timeStepSize must be a positive number, got \"") + step.value() + "\"");

  for (const pugi::xml_node& n : root.children("lanelet")) read_lanelet(n);
  out_.lanelets = static_cast<int>(lanelets_.size());
  std::map<std::string, int> ignored;
  std::set<std::string> lanelet_extras;
  for (const Lanelet& l : lanelets_)
    for (const pugi::xml_node& c : l.node.children())
      if (c.type() == pugi::node_element) {
        const std::string nm = c.name();
        if (nm != "leftBound" && nm != "rightBound" && nm != "successor" && nm != "predecessor" && nm != "adjacentLeft" &&
            nm != "adjacentRight")
          lanelet_extras.insert(nm);
      }
  if (!lanelet_extras.empty()) {
    std::vector<std::string> v(lanelet_extras.begin(), lanelet_extras.end());
    out_.unmapped.push_back("lanelet attributes " + join(v) + ": not modelled (lanelets give walls and the route only)");
  }
  read_planning_problem(root);
  for (const pugi::xml_node& n : root.children()) {
    if (n.type() != pugi::node_element) continue;
    const std::string nm = n.name();
    if (nm == "lanelet" || nm == "planningProblem") continue;
    if (nm == "staticObstacle") add_obstacle(n, "static", false);
    else if (nm == "dynamicObstacle") add_obstacle(n, "dynamic", true);
    else if (nm == "environmentObstacle") add_obstacle(n, "environment", false);
    else if (nm == "obstacle") {  // 2018b
      const std::string role = f_.child(n, "role").child_value();
      if (role != "static" && role != "dynamic") f_.fail(n.child("role"), "role must be static or dynamic, got \"" + role + "\"");
      add_obstacle(n, role, role == "dynamic");
    } else {
      ++ignored[nm];
    }
  }
  for (const auto& [nm, count] : ignored) {
    const bool meta = nm == "location" || nm == "scenarioTags";
    out_.unmapped.push_back("<" + nm + "> x" + std::to_string(count) + (meta ? ": metadata, not used" : ": not modelled"));
  }
  build_route_and_walls();
  for (const auto& [who, count] : uncertain_)
    out_.notes.push_back(who + ": " + std::to_string(count) + " uncertain position(s) (regions) reduced to their centre");

  Scenario& sc = s();
  sc.format = 2;
  sc.source_file = f_.file();
  sc.sensor.range = opt_.sensor_range * opt_.scale;
  sc.default_obstacle_size = Vec2{2.0, 2.0} * opt_.scale;
  out_.notes.push_back("robot: CommonRoad's vehicle type 2 footprint " + format_number(kEgoLength) + " x " +
                       format_number(kEgoWidth) + " m, wheelbase " + format_number(kEgoWheelbase) + " m (x scale)");
}

}  // namespace

CommonRoadImport import_commonroad_text(const std::string& xml, const std::string& file_name,
                                        const CommonRoadOptions& options) {
  if (!(options.scale > 0.0) || !std::isfinite(options.scale)) throw InputError("--scale must be a positive number");
  XmlFile f(xml, file_name);
  pugi::xml_document doc;
  const pugi::xml_parse_result res = doc.load_buffer(xml.data(), xml.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!res) throw InputError(f.at_offset(res.offset), std::string("XML error: ") + res.description());
  f.set_root(doc.child("commonRoad"));
  CommonRoadImport out;
  Importer imp(f, options, out);
  imp.run(doc.child("commonRoad"));
  // The result must be a valid scenario (start clear of walls and obstacles, ...).
  validate_scenario(out.scenario);
  out.hidden_at_start = movers_hidden_at_start(out.scenario);
  return out;
}

CommonRoadImport import_commonroad_file(const std::string& path, const CommonRoadOptions& options) {
  return import_commonroad_text(read_input_file(path), path, options);
}

std::vector<std::string> movers_hidden_at_start(const Scenario& s) {
  World world(s);
  Perception perception(s.sensor, world);
  std::vector<std::string> hidden;
  for (int i = 0; i < world.obstacle_count(); ++i)
    if (s.obstacles[static_cast<std::size_t>(i)].is_mover() && !perception.is_visible(s.robot.start, i))
      hidden.push_back(s.obstacles[static_cast<std::size_t>(i)].name);
  return hidden;
}

std::string commonroad_import_yaml(const CommonRoadImport& imp, const std::string& source) {
  std::ostringstream y;
  y << "# Imported from CommonRoad file " << source << " by `occnav import commonroad`.\n";
  y << "# lanelets: " << imp.lanelets << ", walls: " << imp.walls << ", static obstacles: " << imp.static_obstacles
    << ", movers: " << imp.movers << "\n";
  y << "# hidden at start: " << (imp.hidden_at_start.empty() ? "none" : join(imp.hidden_at_start)) << "\n";
  y << "# unmapped:" << (imp.unmapped.empty() ? " none" : "") << "\n";
  for (const std::string& u : imp.unmapped) y << "#   - " << u << "\n";
  y << "# approximations:" << (imp.notes.empty() ? " none" : "") << "\n";
  for (const std::string& n : imp.notes) y << "#   - " << n << "\n";
  return y.str() + scenario_to_yaml(imp.scenario);
}

}  // namespace occnav
