// Loading a recorded episode and turning it into the replay viewer's data.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "occnav/episode/result_io.hpp"
#include "occnav/render/obstacle_shape.hpp"
#include "occnav/render/renderer.hpp"
#include "occnav/report/html_report.hpp"
#include "occnav/scenario/loader.hpp"
#include "occnav/scenario/path_frame.hpp"

namespace occnav {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json read_json_file(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot open '" + path.string() + "' (is this a folder written by `occnav run`?)");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw InputError("'" + path.string() + "' is not valid JSON: " + e.what());
  }
}

// trace.csv rows (the columns the viewer uses), by header name.
std::vector<TraceRow> read_trace(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError("cannot open '" + file.string() + "'");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string h; std::getline(hs, h, ',');) header.push_back(h);
  const auto col = [&](const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    throw InputError("'" + file.string() + "' line 1: no column '" + name + "'");
  };
  const std::size_t ct = col("t"), cx = col("x"), cy = col("y"), cth = col("theta"), cv = col("v"), clat = col("v_lat");
  std::vector<TraceRow> rows;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
    TraceRow r;
    try {
      r.t = std::stod(cells.at(ct));
      r.pose = {{std::stod(cells.at(cx)), std::stod(cells.at(cy))}, std::stod(cells.at(cth))};
      r.v = std::stod(cells.at(cv));
      r.v_lat = std::stod(cells.at(clat));
    } catch (const std::exception&) {
      throw InputError(file.string() + ":" + std::to_string(line_no) + ": malformed trace row");
    }
    rows.push_back(r);
  }
  return rows;
}

double r3(double x) { return std::isfinite(x) ? std::round(x * 1000.0) / 1000.0 : 0.0; }
json xy(Vec2 p) { return json::array({r3(p.x), r3(p.y)}); }
json rgba(Rgba c) { return json::array({c.r, c.g, c.b, c.a}); }

}  // namespace

ReplayEpisode load_replay_episode(const std::string& dir_text) {
  const fs::path dir(dir_text);
  ReplayEpisode e;
  e.result = read_json_file(dir / "result.json");
  std::string file = e.result.value("/scenario/file"_json_pointer, std::string());
  if (file.empty()) throw InputError("'" + (dir / "result.json").string() + "' names no scenario file");
  if (!fs::path(file).is_absolute() || !fs::exists(file)) {
    if (fs::exists(dir / file)) file = (dir / file).string();
  }
  e.scenario = load_scenario_file(file);
  for (const json& je : e.result.value("events", json::array())) {
    EpisodeEvent ev;
    try {
      ev.t = je.at("t").get<double>();
      const std::string kind = je.at("kind").get<std::string>();
      const auto k = event_kind_from(kind);
      if (!k) throw InputError("unknown event kind '" + kind + "' in '" + (dir / "result.json").string() + "'");
      ev.kind = *k;
      ev.obstacle = je.value("obstacle", -1);
      ev.detail = je.value("detail", std::string());
    } catch (const json::exception& x) {
      throw InputError("malformed event in '" + (dir / "result.json").string() + "': " + x.what());
    }
    e.record.events.push_back(ev);
  }
  if (!fs::exists(dir / "steps.json"))
    throw InputError("'" + dir.string() + "' has no steps.json (written by `occnav run`)");
  e.record.steps = steps_from_json(read_json_file(dir / "steps.json"));
  e.record.trace = read_trace(dir / "trace.csv");
  e.title = e.result.value("/planner/name"_json_pointer, std::string("?")) + " on " +
            e.result.value("/scenario/name"_json_pointer, std::string("?")) + " (seed " +
            std::to_string(e.result.value("/scenario/seed"_json_pointer, 0)) + ")";
  return e;
}

json replay_data(const ReplayEpisode& e) {
  const Scenario& s = e.scenario;
  json path = json::array();
  for (Vec2 p : s.reference_path) path.push_back(r3(p.x)), path.push_back(r3(p.y));
  json names = json::array();
  for (const auto& o : s.obstacles) names.push_back(o.name);
  // Each obstacle's shape in the frame of its bounding box (what the steps record): null for a
  // box; else its pieces, a circle as {c: [x, y], r} and a convex polygon as {p: [x0, y0, ...]}.
  json shapes = json::array();
  std::vector<ShapePiece> pieces;
  for (const auto& o : s.obstacles) {
    if (o.shape.kind == ShapeSpec::Kind::kBox) {
      shapes.push_back(nullptr);
      continue;
    }
    shape_pieces_in_bounds_frame(o, pieces);
    json list = json::array();
    for (const ShapePiece& p : pieces) {
      if (p.is_circle) {
        list.push_back({{"c", xy(p.circle.c)}, {"r", r3(p.circle.r)}});
        continue;
      }
      json pts = json::array();
      for (Vec2 q : p.polygon) pts.push_back(r3(q.x)), pts.push_back(r3(q.y));
      list.push_back({{"p", pts}});
    }
    shapes.push_back({{"kind", o.shape.kind == ShapeSpec::Kind::kWall ? "wall" : "convex"}, {"pieces", list}});
  }
  json steps = json::array();
  RenderOptions defaults;
  const PathFrame frame(s.reference_path);  // the lateral metrics' frame, for the viewer's arrow
  for (const RecordedStep& st : e.record.steps) {
    json obstacles = json::array();
    for (const RecordedObstacle& o : st.obstacles)
      obstacles.push_back({r3(o.box.c.x), r3(o.box.c.y), r3(o.box.size.x), r3(o.box.size.y), r3(o.box.yaw), o.visible ? 1 : 0});
    const Plan& p = st.plan;
    json branches = json::array(), labels = json::array();
    for (const auto& b : p.branches) {
      json pts = json::array();
      for (const Pose& q : b.states) pts.push_back(r3(q.p.x)), pts.push_back(r3(q.p.y));
      branches.push_back(pts);
      labels.push_back(b.label);
    }
    json risks = json::array();
    for (const auto& r : p.risk_regions) risks.push_back({r.branch, r3(r.circle.c.x), r3(r.circle.c.y), r3(r.circle.r)});
    json occluded = json::array();
    for (const auto& o : p.occluded_regions)
      occluded.push_back({r3(o.apex.x), r3(o.apex.y), r3(o.angle_lo), r3(o.angle_hi), r3(o.range), r3(o.occluder.c.x),
                          r3(o.occluder.c.y), r3(o.occluder.r)});
    json guidance = json::array();
    for (Vec2 g : p.guidance_path) guidance.push_back(r3(g.x)), guidance.push_back(r3(g.y));
    json js = {{"t", r3(st.t)},
               {"p", {r3(st.pose.p.x), r3(st.pose.p.y), r3(st.pose.theta)}},
               {"v", r3(st.v)},
               {"st", r3(st.steer)},
               {"vel", xy(st.velocity)},
               {"o", obstacles},
               {"b", branches},
               {"bl", labels},
               {"nc", p.consensus_steps},
               {"eb", p.executed_branch},
               {"rr", risks},
               {"oc", occluded},
               {"gp", guidance},
               {"status", to_string(p.status)}};
    if (is_finite(p.guidance_point)) js["gt"] = xy(p.guidance_point);
    if (s.reference_path.size() >= 2) js["tan"] = xy(frame.tangent(st.pose.p));
    steps.push_back(std::move(js));
  }
  json trace = {{"t", json::array()}, {"x", json::array()}, {"y", json::array()}, {"v", json::array()}, {"v_lat", json::array()}};
  for (const TraceRow& r : e.record.trace) {
    trace["t"].push_back(r3(r.t));
    trace["x"].push_back(r3(r.pose.p.x));
    trace["y"].push_back(r3(r.pose.p.y));
    trace["v"].push_back(r3(r.v));
    trace["v_lat"].push_back(r3(r.v_lat));
  }
  json events = json::array();
  for (const EpisodeEvent& ev : e.record.events) {
    const std::string name = ev.obstacle >= 0 && ev.obstacle < static_cast<int>(s.obstacles.size()) ? s.obstacles[ev.obstacle].name : "";
    events.push_back({{"t", r3(ev.t)}, {"kind", to_string(ev.kind)}, {"name", name}});
  }
  json branches = json::array();
  for (int i = 0; i < 8; ++i) branches.push_back(rgba(palette::branch_color(i)));
  return {{"title", e.title},
          {"scene",
           {{"robot", {{"length", s.robot.length}, {"width", s.robot.width}, {"wheelbase", s.robot.wheelbase}}},
            {"goal", xy(s.robot.goal)},
            {"goal_tolerance", s.robot.goal_tolerance},
            {"reference_path", path},
            {"obstacles", names},
            {"shapes", shapes},
            {"sensor_range", s.sensor.range}}},
          {"follow_extent", defaults.follow_extent},
          {"follow_ahead", defaults.follow_ahead},
          {"steps", steps},
          {"trace", trace},
          {"events", events},
          {"palette",
           {{"background", rgba(palette::kBackground)}, {"robot", rgba(palette::kRobot)},
            {"robot_edge", rgba(palette::kRobotEdge)}, {"wheel", rgba(palette::kWheel)},
            {"visible_obstacle", rgba(palette::kVisibleObstacle)}, {"hidden_obstacle", rgba(palette::kHiddenObstacle)},
            {"consensus", rgba(palette::kConsensus)}, {"guidance", rgba(palette::kGuidance)},
            {"driven", rgba(palette::kDriven)}, {"occluded", rgba(palette::kOccluded)}, {"branches", branches}}}};
}

}  // namespace occnav
