#include "convert.hpp"

#include <pybind11/stl.h>

#include <string>

namespace occnav::py_bind {

namespace {

py::tuple xy(Vec2 p) { return py::make_tuple(p.x, p.y); }

// A 1-D array of `n` entries filled by `get(i)`.
template <class T, class F>
py::array_t<T> column(std::size_t n, F get) {
  py::array_t<T> a(static_cast<py::ssize_t>(n));
  T* d = a.mutable_data();
  for (std::size_t i = 0; i < n; ++i) d[i] = get(i);
  return a;
}

py::array_t<double> matrix(std::size_t rows, std::size_t cols) {
  return py::array_t<double>({static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(cols)});
}

}  // namespace

py::object param_value(const ParamValue& v, ParamKind kind) {
  if (const double* d = std::get_if<double>(&v)) {
    if (kind == ParamKind::kBool) return py::bool_(*d != 0.0);
    if (kind == ParamKind::kInteger) return py::int_(static_cast<long long>(*d));
    return py::float_(*d);
  }
  if (const auto* l = std::get_if<std::vector<double>>(&v)) return py::cast(*l);
  return py::str(std::get<std::string>(v));
}

py::dict param_decl(const ParamDecl& d) {
  py::dict o;
  o["key"] = d.key;
  o["kind"] = kind_name(d.kind);
  o["default"] = param_value(d.default_value, d.kind);
  o["unit"] = d.unit;
  o["min"] = d.min;
  o["max"] = d.max;
  o["choices"] = py::cast(d.choices);
  o["doc"] = d.doc;
  return o;
}

py::dict param_values(const ParamSet& params) {
  py::dict o;
  const auto values = params.values();
  const auto& decls = params.declarations();
  for (std::size_t i = 0; i < values.size(); ++i)
    o[py::str(values[i].first)] = param_value(values[i].second, decls[i].kind);
  return o;
}

py::dict metrics_dict(const EpisodeMetrics& m) {
  py::dict o;
  for (const auto& [k, v] : m.numeric()) o[py::str(k)] = v;
  o["first_collision_obstacle"] = m.first_collision_obstacle;
  return o;
}

py::dict trace_columns(const std::vector<TraceRow>& tr) {
  const std::size_t n = tr.size();
  py::dict o;
  o["t"] = column<double>(n, [&](std::size_t i) { return tr[i].t; });
  o["x"] = column<double>(n, [&](std::size_t i) { return tr[i].pose.p.x; });
  o["y"] = column<double>(n, [&](std::size_t i) { return tr[i].pose.p.y; });
  o["theta"] = column<double>(n, [&](std::size_t i) { return tr[i].pose.theta; });
  o["v"] = column<double>(n, [&](std::size_t i) { return tr[i].v; });
  o["omega"] = column<double>(n, [&](std::size_t i) { return tr[i].omega; });
  o["steer"] = column<double>(n, [&](std::size_t i) { return tr[i].steer; });
  o["v_lon"] = column<double>(n, [&](std::size_t i) { return tr[i].v_lon; });
  o["v_lat"] = column<double>(n, [&](std::size_t i) { return tr[i].v_lat; });
  o["a_lat"] = column<double>(n, [&](std::size_t i) { return tr[i].a_lat; });
  o["v_cmd"] = column<double>(n, [&](std::size_t i) { return tr[i].v_cmd; });
  o["omega_cmd"] = column<double>(n, [&](std::size_t i) { return tr[i].omega_cmd; });
  o["plan_ms"] = column<double>(n, [&](std::size_t i) { return tr[i].plan_ms; });
  o["solve_ms"] = column<double>(n, [&](std::size_t i) { return tr[i].solve_ms; });
  o["iterations"] = column<int>(n, [&](std::size_t i) { return tr[i].iterations; });
  o["converged"] = column<bool>(n, [&](std::size_t i) { return tr[i].converged; });
  o["fallback"] = column<bool>(n, [&](std::size_t i) { return tr[i].fallback; });
  py::list status;
  for (const auto& r : tr) status.append(to_string(r.status));
  o["status"] = py::module_::import("numpy").attr("array")(status);
  o["clearance"] = column<double>(n, [&](std::size_t i) { return tr[i].clearance; });
  o["visible_count"] = column<int>(n, [&](std::size_t i) { return tr[i].visible_count; });
  o["planned"] = column<bool>(n, [&](std::size_t i) { return tr[i].planned; });
  return o;
}

py::list events_list(const std::vector<EpisodeEvent>& events) {
  py::list o;
  for (const auto& e : events) {
    py::dict d;
    d["t"] = e.t;
    d["kind"] = to_string(e.kind);
    d["obstacle"] = e.obstacle;
    d["detail"] = e.detail;
    o.append(d);
  }
  return o;
}

py::array_t<double> points_array(const std::vector<Vec2>& pts) {
  py::array_t<double> a = matrix(pts.size(), 2);
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    m(i, 0) = pts[i].x;
    m(i, 1) = pts[i].y;
  }
  return a;
}

py::dict plan_dict(const Plan& p) {
  py::dict o;
  o["v_cmd"] = p.v_cmd;
  o["omega_cmd"] = p.omega_cmd;
  o["status"] = to_string(p.status);
  py::list branches;
  for (const auto& b : p.branches) {
    py::array_t<double> states = matrix(b.states.size(), 3);
    auto s = states.mutable_unchecked<2>();
    for (std::size_t i = 0; i < b.states.size(); ++i) {
      s(i, 0) = b.states[i].p.x;
      s(i, 1) = b.states[i].p.y;
      s(i, 2) = b.states[i].theta;
    }
    py::dict d;
    d["states"] = states;
    d["inputs"] = points_array(b.inputs);
    d["label"] = b.label;
    d["probability"] = b.probability;
    branches.append(d);
  }
  o["branches"] = branches;
  o["consensus_steps"] = p.consensus_steps;
  o["executed_branch"] = p.executed_branch;
  py::array_t<double> risk = matrix(p.risk_regions.size(), 4);
  auto r = risk.mutable_unchecked<2>();
  for (std::size_t i = 0; i < p.risk_regions.size(); ++i) {
    r(i, 0) = p.risk_regions[i].branch;
    r(i, 1) = p.risk_regions[i].circle.c.x;
    r(i, 2) = p.risk_regions[i].circle.c.y;
    r(i, 3) = p.risk_regions[i].circle.r;
  }
  o["risk_regions"] = risk;
  py::list occluded;
  for (const auto& q : p.occluded_regions) {
    py::dict d;
    d["apex"] = xy(q.apex);
    d["angle_lo"] = q.angle_lo;
    d["angle_hi"] = q.angle_hi;
    d["occluder"] = py::make_tuple(q.occluder.c.x, q.occluder.c.y, q.occluder.r);
    d["range"] = q.range;
    occluded.append(d);
  }
  o["occluded_regions"] = occluded;
  o["guidance_path"] = points_array(p.guidance_path);
  o["guidance_point"] = xy(p.guidance_point);
  py::dict t;
  t["solve_ms"] = p.telemetry.solve_ms;
  t["plan_ms"] = p.telemetry.plan_ms;
  t["iterations"] = p.telemetry.iterations;
  t["primal_residual"] = p.telemetry.primal_residual;
  t["dual_residual"] = p.telemetry.dual_residual;
  t["max_violation"] = p.telemetry.max_violation;
  t["converged"] = p.telemetry.converged;
  t["fallback"] = p.telemetry.fallback;
  o["telemetry"] = t;
  return o;
}

py::dict recorded_step_dict(const RecordedStep& s) {
  py::dict o;
  o["t"] = s.t;
  o["pose"] = py::make_tuple(s.pose.p.x, s.pose.p.y, s.pose.theta);
  o["v"] = s.v;
  o["steer"] = s.steer;
  o["velocity"] = xy(s.velocity);
  // Obstacles as K×7: x, y, width, height, yaw, visible, moving.
  py::array_t<double> obs = matrix(s.obstacles.size(), 7);
  auto m = obs.mutable_unchecked<2>();
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const auto& b = s.obstacles[i].box;
    m(i, 0) = b.c.x;
    m(i, 1) = b.c.y;
    m(i, 2) = b.size.x;
    m(i, 3) = b.size.y;
    m(i, 4) = b.yaw;
    m(i, 5) = s.obstacles[i].visible ? 1.0 : 0.0;
    m(i, 6) = s.obstacles[i].moving ? 1.0 : 0.0;
  }
  o["obstacles"] = obs;
  o["plan"] = plan_dict(s.plan);
  return o;
}

py::dict observation_dict(const Observation& obs) {
  py::dict o;
  o["t"] = obs.t;
  o["step"] = obs.step;
  o["seed"] = obs.seed;
  o["x"] = obs.pose.p.x;
  o["y"] = obs.pose.p.y;
  o["theta"] = obs.pose.theta;
  o["v"] = obs.v;
  o["omega"] = obs.omega;
  o["steer"] = obs.steer;
  o["goal"] = xy(obs.goal);
  o["v_ref"] = obs.v_ref;
  o["reference_path"] = obs.reference_path ? points_array(*obs.reference_path) : points_array({});
  py::list obstacles;
  for (const auto& v : obs.obstacles) {
    py::dict d;
    d["id"] = v.id;
    d["center"] = xy(v.box.c);
    d["size"] = xy(v.box.size);
    d["yaw"] = v.box.yaw;
    d["radius"] = v.bound.r;
    d["velocity"] = xy(v.velocity);
    obstacles.append(d);
  }
  o["obstacles"] = obstacles;
  o["sensor_range"] = obs.sensor.range;
  o["sensor_fov"] = obs.sensor.fov;
  if (obs.robot) {
    const RobotSpec& r = *obs.robot;
    py::dict d;
    d["length"] = r.length;
    d["width"] = r.width;
    d["wheelbase"] = r.wheelbase;
    d["max_steer"] = r.max_steer;
    d["max_steer_rate"] = r.max_steer_rate;
    d["max_speed"] = r.max_speed;
    d["min_speed"] = r.min_speed;
    d["max_accel"] = r.max_accel;
    d["max_decel"] = r.max_decel;
    d["goal_tolerance"] = r.goal_tolerance;
    o["robot"] = d;
  }
  o["default_obstacle_size"] = xy(obs.default_obstacle_size);
  o["control_period"] = obs.control_period;
  return o;
}

}  // namespace occnav::py_bind
