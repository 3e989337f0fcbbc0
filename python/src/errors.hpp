// occnav.InputError: the library's InputError as a Python exception (a ValueError) carrying the
// file, line, column, key and offending value of the message, and the translator that raises it.
// InternalError becomes RuntimeError. Nothing crosses into Python as a crash.
#pragma once

#include <pybind11/pybind11.h>

namespace occnav::py_bind {

void bind_errors(pybind11::module_& m);

}  // namespace occnav::py_bind
