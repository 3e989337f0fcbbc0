// The occnav Python extension (occnav._occnav). The public API is the pure-Python package
// python/occnav/__init__.py, which wraps these functions with argument handling and docstrings.
#include <pybind11/pybind11.h>

#include "bind_episode.hpp"
#include "bind_sweep.hpp"
#include "errors.hpp"
#include "occnav/core/build_commit.hpp"
#include "python_planner.hpp"

PYBIND11_MODULE(_occnav, m) {
  m.doc() = "occnav's C++ core (use the occnav package, not this module)";
  m.attr("__version__") = OCCNAV_VERSION;
  m.attr("build_type") = OCCNAV_BUILD_TYPE;
  m.attr("git_commit") = occnav::build_git_commit();
  occnav::py_bind::bind_errors(m);
  occnav::py_bind::bind_episode(m);
  occnav::py_bind::bind_python_planners(m);
  occnav::py_bind::bind_sweep(m);
}
