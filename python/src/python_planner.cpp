#include "python_planner.hpp"

#include <pybind11/stl.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "convert.hpp"
#include "occnav/planning/planner.hpp"
#include "occnav/planners/registry.hpp"

namespace occnav::py_bind {

namespace py = pybind11;

std::recursive_mutex& python_call_mutex() {
  static std::recursive_mutex m;
  return m;
}

namespace {

std::atomic<int> g_active_runs{0};

// Reads an (x, y) pair.
Vec2 to_vec2(const py::handle& h) {
  const auto s = py::cast<std::vector<double>>(h);
  if (s.size() != 2) throw std::runtime_error("expected an (x, y) pair");
  return {s[0], s[1]};
}

// Fills `out` from what plan() returned: (v, omega), or a dict with "v"/"omega" and optionally
// "branches" (arrays of rows x, y[, theta]), "risk_regions" (rows branch, x, y, r), "guidance_path".
void read_plan(const py::object& ret, Plan& out) {
  if (py::isinstance<py::dict>(ret)) {
    const py::dict d = ret.cast<py::dict>();
    if (!d.contains("v") || !d.contains("omega"))
      throw std::runtime_error("plan() returned a dict without 'v' and 'omega'");
    out.v_cmd = py::cast<double>(d["v"]);
    out.omega_cmd = py::cast<double>(d["omega"]);
    if (d.contains("branches"))
      for (const py::handle b : d["branches"]) {
        PlannedTrajectory t;
        for (const auto& row : py::cast<std::vector<std::vector<double>>>(b)) {
          if (row.size() < 2) throw std::runtime_error("a branch row needs x, y[, theta]");
          t.states.push_back({{row[0], row[1]}, row.size() > 2 ? row[2] : 0.0});
        }
        out.branches.push_back(std::move(t));
      }
    if (d.contains("risk_regions"))
      for (const auto& row : py::cast<std::vector<std::vector<double>>>(d["risk_regions"])) {
        if (row.size() != 4) throw std::runtime_error("a risk-region row is branch, x, y, r");
        out.risk_regions.push_back({static_cast<int>(row[0]), {{row[1], row[2]}, row[3]}});
      }
    if (d.contains("guidance_path"))
      for (const py::handle p : d["guidance_path"]) out.guidance_path.push_back(to_vec2(p));
    return;
  }
  const auto cmd = py::cast<std::vector<double>>(ret);
  if (cmd.size() != 2) throw std::runtime_error("plan() must return (v, omega) or a dict");
  out.v_cmd = cmd[0];
  out.omega_cmd = cmd[1];
}

class PythonPlanner final : public Planner {
 public:
  PythonPlanner(std::string name, ParamSet params, py::handle factory) : Planner(std::move(params)), name_(std::move(name)) {
    call([&] {
      py::gil_scoped_acquire gil;  // no-op under with_python; keeps the object's refcounts safe
      instance_ = new py::object(py::reinterpret_borrow<py::object>(factory)(param_values(params_)));
      has_reset_ = py::hasattr(*instance_, "reset");
      if (!py::hasattr(*instance_, "plan")) throw std::runtime_error("the planner object has no plan(obs) method");
    });
  }
  ~PythonPlanner() override {
    if (instance_) with_python([&] { delete instance_; });
  }
  std::string name() const override { return name_; }

 protected:
  void do_plan(const Observation& obs, Plan& out) override {
    call([&] {
      const py::object ret = instance_->attr("plan")(observation_dict(obs));
      read_plan(ret, out);
    });
  }
  void do_reset(std::uint64_t seed) override {
    if (has_reset_) call([&] { instance_->attr("reset")(seed); });
  }

 private:
  // Runs `f` in Python; a Python exception becomes a std::runtime_error carrying its text (its
  // objects are released while the GIL is still held).
  template <class F>
  void call(F&& f) {
    std::string error;
    with_python([&] {
      try {
        f();
      } catch (py::error_already_set& e) {
        error = e.what();
      } catch (const py::cast_error& e) {
        error = std::string("plan() returned something unusable: ") + e.what();
      } catch (const std::exception& e) {
        error = e.what();
      }
    });
    if (!error.empty()) throw std::runtime_error("Python planner '" + name_ + "': " + error);
  }

  std::string name_;
  py::object* instance_ = nullptr;
  bool has_reset_ = false;
};

// Reads one declaration (key, kind, default, unit, min, max, choices, doc) made by the Python layer.
ParamDecl read_decl(const py::dict& d) {
  ParamDecl p;
  p.key = py::cast<std::string>(d["key"]);
  const auto kind = py::cast<std::string>(d["kind"]);
  const py::object def = d["default"];
  if (kind == "number" || kind == "integer" || kind == "bool") {
    p.kind = kind == "number" ? ParamKind::kNumber : kind == "integer" ? ParamKind::kInteger : ParamKind::kBool;
    p.default_value = py::cast<double>(def);
  } else if (kind == "list") {
    p.kind = ParamKind::kList;
    p.default_value = py::cast<std::vector<double>>(def);
  } else if (kind == "choice") {
    p.kind = ParamKind::kChoice;
    p.default_value = py::cast<std::string>(def);
    p.choices = py::cast<std::vector<std::string>>(d["choices"]);
  } else {
    throw InputError("parameter '" + p.key + "': unknown kind '" + kind + "'");
  }
  p.unit = py::cast<std::string>(d["unit"]);
  p.min = py::cast<double>(d["min"]);
  p.max = py::cast<double>(d["max"]);
  p.doc = py::cast<std::string>(d["doc"]);
  // The default must itself be valid (ParamSet checks range, type and choices).
  ParamSet check({p});
  SourceLocation where;
  where.key_path = p.key;
  check.set(p.key, p.default_value, where);
  return p;
}

}  // namespace

RunGuard::RunGuard() { ++g_active_runs; }
RunGuard::~RunGuard() { --g_active_runs; }
int RunGuard::active() { return g_active_runs.load(); }

void bind_python_planners(py::module_& m) {
  m.def(
      "_register_planner",
      [](const std::string& name, const std::string& paper_name, const std::string& description,
         const py::list& decls, const py::object& factory) {
        if (RunGuard::active() > 0) throw InputError("register_planner: not while episodes or sweeps run");
        std::vector<ParamDecl> declared;
        for (const py::handle d : decls) declared.push_back(read_decl(d.cast<py::dict>()));
        // The factory lives as long as the process (the registry outlives the interpreter's
        // objects, so it must never drop the last reference at exit).
        PyObject* keep = factory.ptr();
        Py_INCREF(keep);
        PlannerInfo info;
        info.name = name;
        info.paper_name = paper_name.empty() ? name : paper_name;
        info.description = description;
        info.declare = [declared] { return declared; };
        info.make = [name, keep](ParamSet params) -> std::unique_ptr<Planner> {
          return std::make_unique<PythonPlanner>(name, std::move(params), py::handle(keep));
        };
        register_external_planner(std::move(info));
      },
      py::arg("name"), py::arg("paper_name"), py::arg("description"), py::arg("declarations"), py::arg("factory"));
  m.def("_is_external_planner", &is_external_planner, py::arg("name"));
}

}  // namespace occnav::py_bind
