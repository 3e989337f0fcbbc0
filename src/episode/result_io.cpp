#include "occnav/episode/result_io.hpp"
#include "occnav/core/build_commit.hpp"

#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "occnav/episode/expectations.hpp"
#include "occnav/planners/registry.hpp"

namespace occnav {

using nlohmann::json;

namespace {

// A number for JSON: non-finite values (e.g. no obstacle, so infinite clearance) become null.
json num(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }
double num_from(const json& j) { return j.is_null() ? std::numeric_limits<double>::infinity() : j.get<double>(); }

json vec(Vec2 v) { return json::array({v.x, v.y}); }
Vec2 vec_from(const json& j) { return {j.at(0).get<double>(), j.at(1).get<double>()}; }
json pose(const Pose& p) { return json::array({p.p.x, p.p.y, p.theta}); }
Pose pose_from(const json& j) { return {{j.at(0).get<double>(), j.at(1).get<double>()}, j.at(2).get<double>()}; }
json box(const OrientedBox& b) { return {{"c", vec(b.c)}, {"size", vec(b.size)}, {"yaw", b.yaw}}; }
OrientedBox box_from(const json& j) { return {vec_from(j.at("c")), vec_from(j.at("size")), j.at("yaw").get<double>()}; }
json circle(const Circle& c) { return {{"c", vec(c.c)}, {"r", c.r}}; }
Circle circle_from(const json& j) { return {vec_from(j.at("c")), j.at("r").get<double>()}; }

json param_value(const ParamValue& v) {
  if (const double* d = std::get_if<double>(&v)) return *d;
  if (const auto* l = std::get_if<std::vector<double>>(&v)) return *l;
  return std::get<std::string>(v);
}

PlanStatus plan_status_from(const std::string& s) {
  for (PlanStatus k : {PlanStatus::kConverged, PlanStatus::kMaxIterations, PlanStatus::kFallback, PlanStatus::kOpenLoop})
    if (s == to_string(k)) return k;
  throw InputError("unknown plan status '" + s + "' in steps file");
}

// Shortest text that reads back to the same double ("inf"/"nan" for non-finite values).
void append_number(std::string& out, double x) {
  if (!std::isfinite(x)) {
    out += std::isnan(x) ? "nan" : (x > 0 ? "inf" : "-inf");
    return;
  }
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, res.ptr);
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) {
        std::string m = line.substr(colon + 1);
        const auto b = m.find_first_not_of(" \t");
        return b == std::string::npos ? "" : m.substr(b);
      }
    }
  }
  return "unknown";
}

json plan_to_json(const Plan& p) {
  json branches = json::array();
  for (const auto& b : p.branches) {
    json states = json::array(), inputs = json::array();
    for (const auto& s : b.states) states.push_back(pose(s));
    for (const auto& u : b.inputs) inputs.push_back(vec(u));
    branches.push_back({{"label", b.label}, {"probability", b.probability}, {"states", states}, {"inputs", inputs}});
  }
  json risks = json::array();
  for (const auto& r : p.risk_regions) risks.push_back({{"branch", r.branch}, {"circle", circle(r.circle)}});
  json occluded = json::array();
  for (const auto& o : p.occluded_regions)
    occluded.push_back({{"apex", vec(o.apex)}, {"angle_lo", o.angle_lo}, {"angle_hi", o.angle_hi},
                        {"occluder", circle(o.occluder)}, {"range", o.range}});
  json guidance = json::array();
  for (const auto& g : p.guidance_path) guidance.push_back(vec(g));
  const PlanTelemetry& t = p.telemetry;
  return {{"v_cmd", p.v_cmd},
          {"omega_cmd", p.omega_cmd},
          {"status", to_string(p.status)},
          {"branches", branches},
          {"consensus_steps", p.consensus_steps},
          {"executed_branch", p.executed_branch},
          {"risk_regions", risks},
          {"occluded_regions", occluded},
          {"guidance_path", guidance},
          {"guidance_point", vec(p.guidance_point)},
          {"telemetry",
           {{"solve_ms", t.solve_ms}, {"plan_ms", t.plan_ms}, {"iterations", t.iterations},
            {"primal_residual", num(t.primal_residual)}, {"dual_residual", num(t.dual_residual)},
            {"max_violation", num(t.max_violation)}, {"converged", t.converged}, {"fallback", t.fallback}}}};
}

Plan plan_from_json(const json& j) {
  Plan p;
  p.v_cmd = j.at("v_cmd").get<double>();
  p.omega_cmd = j.at("omega_cmd").get<double>();
  p.status = plan_status_from(j.at("status").get<std::string>());
  for (const auto& b : j.at("branches")) {
    PlannedTrajectory tr;
    tr.label = b.at("label").get<std::string>();
    tr.probability = b.at("probability").get<double>();
    for (const auto& s : b.at("states")) tr.states.push_back(pose_from(s));
    for (const auto& u : b.at("inputs")) tr.inputs.push_back(vec_from(u));
    p.branches.push_back(std::move(tr));
  }
  p.consensus_steps = j.at("consensus_steps").get<int>();
  p.executed_branch = j.at("executed_branch").get<int>();
  for (const auto& r : j.at("risk_regions")) p.risk_regions.push_back({r.at("branch").get<int>(), circle_from(r.at("circle"))});
  for (const auto& o : j.at("occluded_regions"))
    p.occluded_regions.push_back({vec_from(o.at("apex")), o.at("angle_lo").get<double>(), o.at("angle_hi").get<double>(),
                                  circle_from(o.at("occluder")), o.at("range").get<double>()});
  for (const auto& g : j.at("guidance_path")) p.guidance_path.push_back(vec_from(g));
  p.guidance_point = vec_from(j.at("guidance_point"));
  const json& t = j.at("telemetry");
  p.telemetry.solve_ms = t.at("solve_ms").get<double>();
  p.telemetry.plan_ms = t.at("plan_ms").get<double>();
  p.telemetry.iterations = t.at("iterations").get<int>();
  p.telemetry.primal_residual = num_from(t.at("primal_residual"));
  p.telemetry.dual_residual = num_from(t.at("dual_residual"));
  p.telemetry.max_violation = num_from(t.at("max_violation"));
  p.telemetry.converged = t.at("converged").get<bool>();
  p.telemetry.fallback = t.at("fallback").get<bool>();
  return p;
}

}  // namespace

json build_info() {
  return {{"occnav_version", OCCNAV_VERSION},
          {"git_commit", build_git_commit()},
          {"build_type", OCCNAV_BUILD_TYPE},
          {"compiler", OCCNAV_COMPILER},
          {"cpu_model", cpu_model()}};
}

json result_to_json(const EpisodeResult& r, const Scenario& scenario) {
  // Metrics in the fixed order of EpisodeMetrics::numeric(); flags as booleans, counts as integers.
  json metrics = json::object();
  for (const auto& [key, value] : r.metrics.numeric()) {
    if (key == "collision" || key == "success" || key == "goal_reached") metrics[key] = value != 0.0;
    else if (key == "collision_count" || key == "fallback_count" || key == "steps" || key == "movers" ||
             key == "movers_started" || key == "movers_met")
      metrics[key] = static_cast<long>(value);
    else metrics[key] = num(value);
  }
  metrics["first_collision_obstacle"] = r.metrics.first_collision_obstacle;

  json params = json::object();
  for (const auto& [key, value] : r.params.values()) params[key] = param_value(value);
  json cli = json::object();
  for (const auto& [key, text] : r.overrides) cli[key] = text;
  json from_scenario = json::object();
  for (const auto& [planner, list] : scenario.planner_params) {
    if (planner != "*" && planner != r.planner) continue;
    for (const auto& o : list)
      if (r.params.has(o.key)) from_scenario[o.key] = param_value(o.value);
  }
  const PlannerInfo* info = lookup_planner(r.planner);
  const std::string paper_name = info != nullptr ? info->paper_name : "";

  json events = json::array();
  for (const auto& e : r.record.events) {
    json je = {{"t", e.t}, {"kind", to_string(e.kind)}, {"obstacle", e.obstacle}, {"detail", e.detail}};
    if (std::isfinite(e.distance)) je["distance"] = e.distance;
    if (std::isfinite(e.lead)) je["lead"] = e.lead;
    je["obstacle_name"] = e.obstacle >= 0 && e.obstacle < static_cast<int>(scenario.obstacles.size())
                              ? scenario.obstacles[e.obstacle].name
                              : "";
    events.push_back(je);
  }

  // The scenario file as an absolute path, so that `occnav render` finds it from any folder.
  std::string file = scenario.source_file;
  if (!file.empty()) {
    std::error_code ec;
    const auto abs = std::filesystem::absolute(file, ec);
    if (!ec) file = abs.lexically_normal().string();
  }
  const SimSpec& sim = scenario.sim;
  json out = {{"status", r.status},
          {"scenario",
           {{"name", r.scenario_name}, {"file", file}, {"seed", r.seed},
            {"scenario_seed", scenario.seed}, {"obstacles", scenario.obstacles.size()}}},
          {"planner",
           {{"name", r.planner}, {"paper_name", paper_name}, {"params", params},
            {"overrides", {{"scenario", from_scenario}, {"cli", cli}}}}},
          {"sim",
           {{"physics_rate", sim.physics_rate}, {"control_rate", sim.control_rate},
            {"time_limit", sim.time_limit}, {"stop_on_collision", sim.stop_on_collision}}},
          {"metrics", metrics},
          {"events", events},
          {"build", build_info()}};
  // A format 2 scene's declared outcome and whether this episode met it (only when declared).
  if (declares_expectations(scenario)) {
    json e = json::object();
    if (scenario.expect.collision) e["collision"] = *scenario.expect.collision;
    if (scenario.expect.success) e["success"] = *scenario.expect.success;
    const std::vector<std::string> failures = expectation_failures(scenario, r);
    e["met"] = failures.empty();
    e["failures"] = failures;
    out["expect"] = e;
  }
  return out;
}

std::string trace_to_csv(const EpisodeRecord& record) {
  std::string out =
      "t,x,y,theta,v,omega,steer,v_lon,v_lat,a_lat,v_cmd,omega_cmd,plan_ms,solve_ms,iterations,converged,"
      "fallback,status,clearance,visible_count,planned\n";
  out.reserve(out.size() + record.trace.size() * 200);
  for (const auto& r : record.trace) {
    for (double x : {r.t, r.pose.p.x, r.pose.p.y, r.pose.theta, r.v, r.omega, r.steer, r.v_lon, r.v_lat, r.a_lat,
                     r.v_cmd, r.omega_cmd, r.plan_ms, r.solve_ms}) {
      append_number(out, x);
      out += ',';
    }
    out += std::to_string(r.iterations) + ',' + (r.converged ? "1," : "0,") + (r.fallback ? "1," : "0,");
    out += std::string(to_string(r.status)) + ',';
    append_number(out, r.clearance);
    out += ',' + std::to_string(r.visible_count) + ',' + (r.planned ? "1" : "0") + '\n';
  }
  return out;
}

json steps_to_json(const EpisodeRecord& record) {
  json steps = json::array();
  for (const auto& s : record.steps) {
    json obstacles = json::array();
    for (const auto& o : s.obstacles) obstacles.push_back({{"box", box(o.box)}, {"visible", o.visible}, {"moving", o.moving}});
    steps.push_back({{"t", s.t}, {"pose", pose(s.pose)}, {"v", s.v}, {"steer", s.steer}, {"velocity", vec(s.velocity)},
                     {"obstacles", obstacles}, {"plan", plan_to_json(s.plan)}});
  }
  return {{"format", kStepsFormat}, {"steps", steps}};
}

namespace {

// Every number of a recorded-steps document is finite and within ±1e9 (metres, seconds, ms):
// anything else cannot come from an episode and would make drawing it unbounded.
void check_step_numbers(const json& j, const std::string& at) {
  if (j.is_number()) {
    const double x = j.get<double>();
    if (!std::isfinite(x) || std::abs(x) > kMaxRecordedMagnitude)
      throw InputError("key '" + at + "': value " + j.dump() + " is out of range (|x| ≤ 1e9)");
  } else if (j.is_object()) {
    for (const auto& [k, v] : j.items()) check_step_numbers(v, at + "." + k);
  } else if (j.is_array()) {
    std::size_t i = 0;
    for (const auto& v : j) check_step_numbers(v, at + "[" + std::to_string(i++) + "]");
  }
}

}  // namespace

std::vector<RecordedStep> steps_from_json(const json& j) {
  if (!j.is_object() || !j.contains("format") || !j.at("format").is_string())
    throw InputError("malformed steps file: expected an object with \"format\": \"" + std::string(kStepsFormat) + "\"");
  if (j.at("format").get<std::string>() != kStepsFormat)
    throw InputError("steps file format " + j.at("format").dump() + " is not supported (this occnav reads \"" +
                     kStepsFormat + "\")");
  if (!j.contains("steps") || !j.at("steps").is_array())
    throw InputError("malformed steps file: key 'steps': expected a list");
  const json& steps = j.at("steps");
  check_step_numbers(steps, "steps");
  std::vector<RecordedStep> out;
  out.reserve(steps.size());
  try {
    for (const auto& js : steps) {
      RecordedStep s;
      s.t = js.at("t").get<double>();
      s.pose = pose_from(js.at("pose"));
      s.v = js.at("v").get<double>();
      s.steer = js.at("steer").get<double>();
      s.velocity = vec_from(js.at("velocity"));
      for (const auto& o : js.at("obstacles"))
        s.obstacles.push_back({box_from(o.at("box")), o.at("visible").get<bool>(), o.at("moving").get<bool>()});
      s.plan = plan_from_json(js.at("plan"));
      out.push_back(std::move(s));
    }
  } catch (const json::exception& e) {
    throw InputError("malformed steps file (step " + std::to_string(out.size()) + "): " + e.what());
  }
  for (std::size_t i = 1; i < out.size(); ++i)
    if (!(out[i].t >= out[i - 1].t))
      throw InputError("malformed steps file: step " + std::to_string(i) + " has time " + std::to_string(out[i].t) +
                       " before the previous step's");
  return out;
}

void write_file_atomic(const std::string& path, const std::string& content) {
  // Temporary file beside the target (same file system), flushed, then renamed over it.
  const std::string tmp = path + ".tmp." + std::to_string(static_cast<long>(::getpid()));
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw InputError("cannot write '" + path + "': cannot create '" + tmp + "'");
  const bool written = std::fwrite(content.data(), 1, content.size(), f) == content.size();
  const bool flushed = std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
  const bool closed = std::fclose(f) == 0;
  if (!written || !flushed || !closed) {
    std::remove(tmp.c_str());
    throw InputError("cannot write '" + path + "' (disk full or not writable?)");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw InputError("cannot write '" + path + "': rename failed");
  }
}

void install_file_atomic(const std::string& from, const std::string& to) {
  std::ifstream in(from, std::ios::binary);
  if (!in) throw InputError("cannot read the finished output '" + from + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  write_file_atomic(to, ss.str());
}

ResultForDrawing result_for_drawing(const json& result, const Scenario& scenario, const std::string& file,
                                    const std::string& scenario_file, const std::string& fallback_label) {
  ResultForDrawing out;
  try {
    if (!result.is_object()) throw InputError("'" + file + "' is not a JSON object");
    // The episode must be of this scenario: a result of another one would be drawn on the
    // wrong obstacles (and its obstacle indices could point past this scenario's).
    const std::string recorded = result.at("scenario").at("name").get<std::string>();
    if (recorded != scenario.name)
      throw InputError("'" + file + "' is an episode of scenario '" + recorded + "', but the scenario file '" +
                       scenario_file + "' is '" + scenario.name + "'; give the matching --scenario");
    if (result.at("scenario").contains("obstacles") &&
        result.at("scenario").at("obstacles").get<std::size_t>() != scenario.obstacles.size())
      throw InputError("'" + file + "' records " + result.at("scenario").at("obstacles").dump() +
                       " obstacles, but the scenario file '" + scenario_file + "' has " +
                       std::to_string(scenario.obstacles.size()) + "; give the matching --scenario");
    out.label = result.value("/planner/paper_name"_json_pointer, std::string());
    if (out.label.empty()) out.label = result.value("/planner/name"_json_pointer, fallback_label);
    for (const json& je : result.value("events", json::array())) {
      EpisodeEvent ev;
      ev.t = je.at("t").get<double>();
      const std::string kind = je.at("kind").get<std::string>();
      const auto k = event_kind_from(kind);
      if (!k) throw InputError("unknown event kind '" + kind + "' in '" + file + "'");
      ev.kind = *k;
      ev.obstacle = je.value("obstacle", -1);
      if (ev.obstacle < -1 || ev.obstacle >= static_cast<int>(scenario.obstacles.size()))
        throw InputError("'" + file + "': event obstacle index " + std::to_string(ev.obstacle) +
                         " is not an obstacle of the scenario");
      ev.detail = je.value("detail", std::string());
      out.events.push_back(ev);
    }
  } catch (const json::exception& ex) {
    throw InputError("'" + file + "' is malformed: " + ex.what());
  }
  return out;
}

}  // namespace occnav
