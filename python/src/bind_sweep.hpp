// Suites, sweeps, results databases and tables, for Python.
#pragma once

#include <pybind11/pybind11.h>

namespace occnav::py_bind {

void bind_sweep(pybind11::module_& m);

}  // namespace occnav::py_bind
