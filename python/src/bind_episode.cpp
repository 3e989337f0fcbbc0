#include "bind_episode.hpp"

#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <optional>

#include "convert.hpp"
#include "occnav/episode/episode.hpp"
#include "occnav/episode/result_io.hpp"
#include "occnav/planners/registry.hpp"
#include "occnav/scenario/loader.hpp"
#include "python_planner.hpp"

namespace occnav::py_bind {

namespace {

using ScenarioPtr = std::shared_ptr<Scenario>;
using Overrides = std::vector<std::pair<std::string, std::string>>;

// An episode's result with the scenario it ran on (converted to Python on access).
struct PyResult {
  ScenarioPtr scenario;
  EpisodeResult result;
  double wall_s = 0.0;  // run_episode's own wall time (run() only), s
};

py::list planner_list() {
  py::list out;
  for (const PlannerInfo& info : planner_registry()) {
    py::dict d;
    d["name"] = info.name;
    d["paper_name"] = info.paper_name;
    d["description"] = info.description;
    d["external"] = is_external_planner(info.name);
    py::list params;
    for (const ParamDecl& p : info.declare()) params.append(param_decl(p));
    d["params"] = params;
    out.append(d);
  }
  return out;
}

// The step API: EpisodeSim driven from Python.
class PyEpisode {
 public:
  PyEpisode(ScenarioPtr scenario, std::optional<std::uint64_t> seed, bool record_steps, double stall_time,
            double wall_clock_limit, std::string label)
      : scenario_(std::move(scenario)), label_(std::move(label)) {
    EpisodeOptions o;
    o.record_steps = record_steps;
    o.stall_time = stall_time;
    o.wall_clock_limit_s = wall_clock_limit;
    seed_ = seed.value_or(scenario_->seed);
    py::gil_scoped_release release;
    sim_ = std::make_unique<EpisodeSim>(*scenario_, seed_, o);
  }

  py::dict observation() {
    std::lock_guard lock(mutex_);
    check_running("observation");
    observed_at_ = std::chrono::steady_clock::now();
    observed_ = true;
    return observation_dict(sim_->observation());
  }

  bool step(double v, double omega) {
    py::gil_scoped_release release;
    std::lock_guard lock(mutex_);
    check_running("step");
    if (!std::isfinite(v) || !std::isfinite(omega))
      throw InputError("Episode.step: command must be finite, got v=" + std::to_string(v) +
                       " omega=" + std::to_string(omega));
    Plan plan;
    const Vec2 cmd = limit_command(scenario_->robot, v, omega);
    plan.v_cmd = cmd.x;
    plan.omega_cmd = cmd.y;
    plan.status = PlanStatus::kOpenLoop;
    // The decision time: from the observation handed out to this command.
    if (observed_)
      plan.telemetry.plan_ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - observed_at_).count();
    observed_ = false;
    sim_->step(plan);
    return sim_->done();
  }

  std::shared_ptr<PyResult> result() {
    py::gil_scoped_release release;
    std::lock_guard lock(mutex_);
    if (!result_) {
      EpisodeResult r = sim_->finish();
      r.planner = label_;
      result_ = std::make_shared<PyResult>(PyResult{scenario_, std::move(r), 0.0});
    }
    return result_;
  }

  bool done() const { return result_ || sim_->done(); }
  double time() const { return sim_->time(); }
  int control_step() const { return sim_->control_step(); }
  std::string stop_reason() const { return sim_->stop_reason(); }
  std::uint64_t seed() const { return seed_; }

 private:
  void check_running(const char* what) const {
    if (result_ || sim_->done())
      throw InputError(std::string("Episode.") + what + ": the episode is over (stop reason: " +
                       (result_ ? "result taken" : sim_->stop_reason()) + ")");
  }
  ScenarioPtr scenario_;
  std::string label_;
  std::uint64_t seed_ = 0;
  std::unique_ptr<EpisodeSim> sim_;
  std::shared_ptr<PyResult> result_;
  std::chrono::steady_clock::time_point observed_at_;
  bool observed_ = false;
  std::mutex mutex_;  // one call at a time on the simulator (step runs with the GIL released)
};

py::dict scenario_summary(const Scenario& s) {
  py::dict d;
  d["name"] = s.name;
  d["seed"] = s.seed;
  d["source_file"] = s.source_file;
  d["start"] = py::make_tuple(s.robot.start.p.x, s.robot.start.p.y, s.robot.start.theta);
  d["goal"] = py::make_tuple(s.robot.goal.x, s.robot.goal.y);
  d["time_limit"] = s.sim.time_limit;
  d["physics_rate"] = s.sim.physics_rate;
  d["control_rate"] = s.sim.control_rate;
  return d;
}

// Obstacles as a list of dicts (name, center, size, yaw, moving and its motion).
py::list scenario_obstacles(const Scenario& s) {
  py::list out;
  for (const auto& o : s.obstacles) {
    py::dict d;
    d["name"] = o.name;
    d["center"] = py::make_tuple(o.box.c.x, o.box.c.y);
    d["size"] = py::make_tuple(o.box.size.x, o.box.size.y);
    d["yaw"] = o.box.yaw;
    d["moving"] = o.motion.has_value();
    if (o.motion) {
      d["trigger_distance"] = o.motion->trigger_distance;
      d["velocity"] = o.motion->velocity;
      d["travel"] = o.motion->travel;
    }
    out.append(d);
  }
  return out;
}

}  // namespace

void bind_episode(py::module_& m) {
  py::class_<Scenario, std::shared_ptr<Scenario>>(m, "Scenario",
                                                  "A validated, immutable scenario (load_scenario / load_scenario_text).")
      .def_property_readonly("name", [](const Scenario& s) { return s.name; })
      .def_property_readonly("seed", [](const Scenario& s) { return s.seed; })
      .def_property_readonly("source_file", [](const Scenario& s) { return s.source_file; })
      .def_property_readonly("info", &scenario_summary, "Name, seed, file, start, goal and rates as a dict.")
      .def_property_readonly("obstacles", &scenario_obstacles, "Obstacles as dicts (name, center, size, yaw, motion).")
      .def_property_readonly("reference_path", [](const Scenario& s) { return points_array(s.reference_path); },
                             "The reference path, an n×2 array.")
      .def("to_yaml", &scenario_to_yaml, "The scenario as YAML that loads back to the same scenario.")
      .def("__repr__", [](const Scenario& s) {
        return "<occnav.Scenario '" + s.name + "', " + std::to_string(s.obstacles.size()) + " obstacles>";
      });

  m.def(
      "_load_scenario_file",
      [](const std::string& path) { return std::make_shared<Scenario>(load_scenario_file(path)); },
      py::arg("path"), py::call_guard<py::gil_scoped_release>());
  m.def(
      "_load_scenario_text",
      [](const std::string& text, const std::string& name) {
        return std::make_shared<Scenario>(load_scenario_text(text, name));
      },
      py::arg("text"), py::arg("name"), py::call_guard<py::gil_scoped_release>());

  m.def("_planners", &planner_list);
  m.def(
      "_resolve_params",
      [](const std::string& planner, const Scenario& scenario, const Overrides& overrides) {
        return param_values(resolve_params(planner, scenario, overrides));
      },
      py::arg("planner"), py::arg("scenario"), py::arg("overrides"));

  py::class_<PyResult, std::shared_ptr<PyResult>>(m, "Result", "One episode's outcome (values converted on access).")
      .def_property_readonly("planner", [](const PyResult& r) { return r.result.planner; })
      .def_property_readonly("scenario_name", [](const PyResult& r) { return r.result.scenario_name; })
      .def_property_readonly("seed", [](const PyResult& r) { return r.result.seed; })
      .def_property_readonly("status", [](const PyResult& r) { return r.result.status; },
                             "'ok', or 'error: ...' when the episode could not finish.")
      .def_property_readonly("params", [](const PyResult& r) { return param_values(r.result.params); },
                             "Resolved planner parameters {key: value}.")
      .def_property_readonly("overrides", [](const PyResult& r) { return r.result.overrides; })
      .def_property_readonly("wall_s", [](const PyResult& r) { return r.wall_s; },
                             "Wall time of the C++ episode alone (run_episode, GIL released), s; 0 from Episode.")
      .def_property_readonly("metrics", [](const PyResult& r) { return metrics_dict(r.result.metrics); },
                             "The metrics of docs/DESIGN.md §4 {key: float} (flags 0/1), plus first_collision_obstacle.")
      .def_property_readonly("trace", [](const PyResult& r) { return trace_columns(r.result.record.trace); },
                             "The trace, one NumPy array per trace.csv column (one entry per control step).")
      .def_property_readonly("events", [](const PyResult& r) { return events_list(r.result.record.events); },
                             "Events in time order: dicts {t, kind, obstacle, detail}.")
      .def_property_readonly(
          "steps",
          [](const PyResult& r) {
            py::list out;
            for (const auto& s : r.result.record.steps) out.append(recorded_step_dict(s));
            return out;
          },
          "Per control step: pose, obstacles (K×7: x, y, w, h, yaw, visible, moving) and the plan "
          "(branches, risk regions, occluded regions, guidance); empty unless recorded (steps=True).")
      .def("result_json",
           [](const PyResult& r) { return result_to_json(r.result, *r.scenario).dump(2) + "\n"; },
           "result.json's content, as `occnav run` writes it.")
      .def("trace_csv", [](const PyResult& r) { return trace_to_csv(r.result.record); },
           "trace.csv's content, as `occnav run` writes it.")
      .def("__repr__", [](const PyResult& r) {
        const auto& mm = r.result.metrics;
        return "<occnav.Result " + r.result.planner + " on '" + r.result.scenario_name + "' seed " +
               std::to_string(r.result.seed) + ": " + (mm.collision ? "collision" : "no collision") + ", " +
               (mm.goal_reached ? "goal" : "no goal") + ", " + r.result.status + ">";
      });

  m.def(
      "_run",
      [](const ScenarioPtr& scenario, const std::string& planner, const Overrides& overrides,
         std::optional<std::uint64_t> seed, bool record_steps, double wall_clock_limit, double stall_time) {
        EpisodeOptions eo;
        eo.planner = planner;
        eo.overrides = overrides;
        eo.params = resolve_params(planner, *scenario, overrides);  // resolved once, here
        eo.seed = seed;
        eo.record_steps = record_steps;
        eo.wall_clock_limit_s = wall_clock_limit;
        eo.stall_time = stall_time;
        auto out = std::make_shared<PyResult>();
        out->scenario = scenario;
        {
          RunGuard guard;
          py::gil_scoped_release release;
          const auto t0 = std::chrono::steady_clock::now();
          out->result = run_episode(*scenario, eo);
          out->wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        }
        return out;
      },
      py::arg("scenario"), py::arg("planner"), py::arg("overrides"), py::arg("seed"), py::arg("record_steps"),
      py::arg("wall_clock_limit"), py::arg("stall_time"));

  py::class_<PyEpisode>(m, "Episode",
                        "Episode(scenario, seed=None, record_steps=False, stall_time=10.0, wall_clock_limit=0.0, "
                        "label='python')\n\n"
                        "The simulator one control step at a time: read observation(), apply step(v, omega) until\n"
                        "done, then result(). Commands are clamped to the car's limits as every planner's are.")
      .def(py::init<ScenarioPtr, std::optional<std::uint64_t>, bool, double, double, std::string>(),
           py::arg("scenario"), py::arg("seed") = py::none(), py::arg("record_steps") = false,
           py::arg("stall_time") = 10.0, py::arg("wall_clock_limit") = 0.0, py::arg("label") = "python")
      .def("observation", &PyEpisode::observation,
           "What a planner sees at this control step (visible obstacles only), as a dict.")
      .def("step", &PyEpisode::step, py::arg("v"), py::arg("omega"),
           "Applies (v m/s, omega rad/s) for one control period; returns True when the episode is over.")
      .def("result", &PyEpisode::result, "Ends the episode (if still running) and returns its Result.")
      .def_property_readonly("done", &PyEpisode::done)
      .def_property_readonly("t", &PyEpisode::time, "Simulation time, s.")
      .def_property_readonly("control_step", &PyEpisode::control_step)
      .def_property_readonly("stop_reason", &PyEpisode::stop_reason)
      .def_property_readonly("seed", &PyEpisode::seed);
}

}  // namespace occnav::py_bind
