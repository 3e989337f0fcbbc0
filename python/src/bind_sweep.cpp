#include "bind_sweep.hpp"

#include <pybind11/stl.h>

#include <atomic>
#include <cmath>
#include <memory>
#include <optional>

#include "occnav/episode/metrics.hpp"
#include "occnav/sweep/results_db.hpp"
#include "occnav/sweep/suite.hpp"
#include "occnav/sweep/sweep.hpp"
#include "occnav/report/table.hpp"
#include "python_planner.hpp"

namespace occnav::py_bind {

namespace py = pybind11;

namespace {

// The metric keys, in EpisodeMetrics::numeric() order.
std::vector<std::string> metric_keys() {
  std::vector<std::string> keys;
  for (const auto& [k, v] : EpisodeMetrics{}.numeric()) keys.push_back(k);
  return keys;
}

py::dict row_dict(const EpisodeRow& r) {
  py::dict d;
  d["case_id"] = r.case_id;
  d["case_index"] = r.case_index;
  d["planner"] = r.planner;
  d["scenario"] = r.scenario;
  d["family"] = r.family;
  d["scenario_hash"] = r.scenario_hash;
  d["seed"] = r.seed;
  d["params_json"] = r.params_json;
  d["grid_json"] = r.grid_json;
  d["status"] = r.status;
  d["error"] = r.error;
  d["wall_s"] = r.wall_s;
  d["started_at"] = r.started_at;
  d["finished_at"] = r.finished_at;
  for (const auto& [k, v] : r.metrics) d[py::str(k)] = v;
  return d;
}

// A row dict (as row_dict makes it, possibly edited) back to an EpisodeRow.
EpisodeRow row_from_dict(const py::dict& d) {
  EpisodeRow r;
  auto get = [&](const char* key, auto& out) {
    if (d.contains(key)) out = py::cast<std::decay_t<decltype(out)>>(d[key]);
  };
  get("case_id", r.case_id);
  get("case_index", r.case_index);
  get("planner", r.planner);
  get("scenario", r.scenario);
  get("family", r.family);
  get("scenario_hash", r.scenario_hash);
  get("seed", r.seed);
  get("params_json", r.params_json);
  get("grid_json", r.grid_json);
  get("status", r.status);
  get("error", r.error);
  get("wall_s", r.wall_s);
  if (r.params_json.empty()) r.params_json = "{}";
  if (r.grid_json.empty()) r.grid_json = "{}";
  for (const auto& k : metric_keys())
    if (d.contains(k.c_str())) r.metrics.emplace_back(k, py::cast<double>(d[k.c_str()]));
  return r;
}

py::dict interval_dict(const Interval& iv) {
  py::dict d;
  d["estimate"] = iv.estimate;
  d["lo"] = iv.lo;
  d["hi"] = iv.hi;
  d["n"] = iv.n;
  return d;
}

py::list table_rows(const Table& t) {
  py::list out;
  for (const TableRow& r : t.rows) {
    py::dict d;
    d["algorithm"] = r.algorithm;
    d["paper_name"] = r.paper_name;
    d["planner"] = r.planner;
    d["variant"] = r.variant;
    d["t_c"] = r.t_c;
    d["consensus_steps"] = r.consensus_steps;
    d["episodes"] = r.episodes;
    d["failed"] = r.failed;
    d["collisions"] = r.collisions;
    d["collision_rate"] = interval_dict(r.collision);
    d["lat_vel_range"] = interval_dict(r.lat_vel_range);
    d["peak_lat_acc"] = interval_dict(r.peak_lat_acc);
    d["solve_ms_mean"] = interval_dict(r.solve_ms_mean);
    out.append(d);
  }
  return out;
}

std::vector<EpisodeRow> rows_of(const py::handle& source) {
  if (py::isinstance<ResultsDb>(source)) return source.cast<const ResultsDb&>().episodes();
  std::vector<EpisodeRow> rows;
  for (const py::handle h : source) rows.push_back(row_from_dict(h.cast<py::dict>()));
  return rows;
}

py::dict summary_dict(const SweepSummary& s) {
  py::dict d;
  d["cases"] = s.cases;
  d["in_shard"] = s.in_shard;
  d["skipped"] = s.skipped;
  d["ran"] = s.ran;
  d["failed"] = s.failed;
  d["interrupted"] = s.interrupted;
  d["elapsed_s"] = s.elapsed_s;
  d["db"] = s.db_path;
  return d;
}

}  // namespace

void bind_sweep(py::module_& m) {
  py::class_<Suite, std::shared_ptr<Suite>>(m, "Suite", "A loaded suite (load_suite): planners × scenarios × grid × seeds.")
      .def_property_readonly("name", [](const Suite& s) { return s.name; })
      .def_property_readonly("file", [](const Suite& s) { return s.file; })
      .def_property_readonly("planners", [](const Suite& s) { return s.planners; })
      .def_property_readonly("seeds", [](const Suite& s) { return s.seeds; })
      .def("__repr__", [](const Suite& s) { return "<occnav.Suite '" + s.name + "'>"; });

  m.def(
      "_load_suite_file", [](const std::string& path) { return std::make_shared<Suite>(load_suite_file(path)); },
      py::arg("path"), py::call_guard<py::gil_scoped_release>());
  m.def(
      "_load_suite_text",
      [](const std::string& text, const std::string& name) {
        return std::make_shared<Suite>(load_suite_text(text, name));
      },
      py::arg("text"), py::arg("name"), py::call_guard<py::gil_scoped_release>());

  m.def(
      "_case_count",
      [](const Suite& suite, std::optional<std::uint64_t> scenes) {
        Suite s = suite;
        if (scenes) limit_generated(s, *scenes);
        py::gil_scoped_release release;
        return expand_suite(s).size();
      },
      py::arg("suite"), py::arg("scenes"));

  m.def(
      "_run_suite",
      [](const Suite& suite, const std::string& db, int jobs, bool retry_failed, std::optional<std::uint64_t> scenes,
         const py::object& progress) {
        Suite s = suite;
        if (scenes) limit_generated(s, *scenes);
        std::atomic<bool> stop{false};
        bool interrupted_by_signal = false;
        SweepOptions so;
        so.jobs = jobs;
        so.retry_failed = retry_failed;
        so.stop = &stop;
        // After every episode (serialised by run_sweep): Ctrl-C stops the sweep cleanly, and the
        // progress callable, if any, sees the counts.
        so.on_progress = [&](const SweepProgress& p) {
          with_python([&] {
            if (PyErr_CheckSignals() != 0) {
              PyErr_Clear();
              interrupted_by_signal = true;
              stop = true;
              return;
            }
            if (progress.is_none() || stop) return;
            try {
              py::dict d;
              d["done"] = p.done;
              d["failed"] = p.failed;
              d["todo"] = p.todo;
              d["skipped"] = p.skipped;
              d["elapsed_s"] = p.elapsed_s;
              d["last_case"] = p.last_case;
              progress(d);
            } catch (py::error_already_set& e) {
              stop = true;  // a failing callback stops the sweep; the episodes done are kept
              const std::string text = std::string("sweep progress callback failed: ") + e.what();
              if (PyErr_WarnEx(PyExc_RuntimeWarning, text.c_str(), 1) < 0) PyErr_Clear();  // warnings as errors
            }
          });
        };
        SweepSummary summary;
        {
          RunGuard guard;
          py::gil_scoped_release release;
          const auto cases = expand_suite(s);
          summary = run_sweep(s, cases, db, so);
        }
        if (interrupted_by_signal) {
          PyErr_SetNone(PyExc_KeyboardInterrupt);
          throw py::error_already_set();
        }
        return summary_dict(summary);
      },
      py::arg("suite"), py::arg("db"), py::arg("jobs"), py::arg("retry_failed"), py::arg("scenes"),
      py::arg("progress"));

  py::class_<ResultsDb>(m, "ResultsDb", "A sweep results database, opened to read (open_results).")
      .def_property_readonly("path", &ResultsDb::path)
      .def_property_readonly("suite_name", &ResultsDb::suite_name)
      .def_property_readonly("suite_hash", &ResultsDb::suite_hash)
      .def_property_readonly("case_count", &ResultsDb::case_count)
      .def("metric_columns", &ResultsDb::metric_columns, "The metric columns, in table order.")
      .def(
          "_rows",
          [](const ResultsDb& db) {
            py::list out;
            for (const auto& r : db.episodes()) out.append(row_dict(r));
            return out;
          })
      .def("_experiments_json", [](const ResultsDb& db) { return db.experiments().dump(); });
  m.def(
      "_open_results", [](const std::string& path) { return ResultsDb::open_existing(path); }, py::arg("path"));
  m.def(
      "_table",
      [](const py::object& source, const std::string& layout, const std::string& format, const std::string& family,
         const std::string& scenario) {
        const TableLayout l = parse_table_layout(layout);
        const std::vector<EpisodeRow> rows = rows_of(source);
        const Table t = build_table(rows, l, {family, scenario});
        if (format == "rows") return py::object(table_rows(t));
        return py::object(py::str(format_table(t, parse_table_format(format))));
      },
      py::arg("source"), py::arg("layout"), py::arg("format"), py::arg("family"), py::arg("scenario"));
  m.def("_metric_keys", &metric_keys);
}

}  // namespace occnav::py_bind
