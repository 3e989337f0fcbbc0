// Template part of python_planner.hpp.
#pragma once

#include <mutex>

namespace occnav::py_bind {

// Recursive: a Python planner may itself run an episode with a Python planner on its thread.
std::recursive_mutex& python_call_mutex();

template <class F>
auto with_python(F&& f) -> decltype(f()) {
  if (PyGILState_Check()) return f();
  std::lock_guard lock(python_call_mutex());
  pybind11::gil_scoped_acquire gil;
  return f();
}

}  // namespace occnav::py_bind
