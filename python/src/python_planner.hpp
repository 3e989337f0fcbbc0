// Planners written in Python. register_planner(name, ...) adds a registry entry (registry.hpp)
// whose factory builds a PythonPlanner: a Planner whose do_plan calls the Python object's
// plan(obs). C++ runs with the GIL released (episodes, sweeps on TBB threads); every call into a
// Python planner takes one process-wide lock, then the GIL, so Python planners are called one at
// a time whatever the thread count, and a C++ thread never holds the GIL while it waits for the lock.
#pragma once

#include <pybind11/pybind11.h>

#include <atomic>

namespace occnav::py_bind {

// Runs `f` holding the GIL: directly when this thread holds it already, else after taking the
// Python-call lock and then the GIL.
template <class F>
auto with_python(F&& f) -> decltype(f());

// Counts C++ runs in flight (episodes, sweeps), so that registration can refuse to change the
// registry under them.
class RunGuard {
 public:
  RunGuard();
  ~RunGuard();
  RunGuard(const RunGuard&) = delete;
  RunGuard& operator=(const RunGuard&) = delete;
  static int active();
};

void bind_python_planners(pybind11::module_& m);

}  // namespace occnav::py_bind

#include "python_planner_impl.hpp"
