// Scenarios, planners, episodes (run and the step API) and their results, for Python.
#pragma once

#include <pybind11/pybind11.h>

namespace occnav::py_bind {

void bind_episode(pybind11::module_& m);

}  // namespace occnav::py_bind
