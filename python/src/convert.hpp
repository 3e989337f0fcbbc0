// C++ → Python conversions shared by the bindings: metrics as dicts, the trace as NumPy columns,
// events and recorded steps (plans, branches, risk regions) as plain dicts and arrays.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "occnav/episode/episode.hpp"
#include "occnav/planning/observation.hpp"
#include "occnav/planning/params.hpp"

namespace occnav::py_bind {

namespace py = pybind11;

// A parameter value as Python: a float (int for integers, bool for booleans), a list or a string.
py::object param_value(const ParamValue& v, ParamKind kind);
// A declared parameter as a dict {key, kind, default, unit, min, max, choices, doc}.
py::dict param_decl(const ParamDecl& d);
// Resolved parameters {key: value} in declaration order.
py::dict param_values(const ParamSet& params);
// EpisodeMetrics::numeric() as {key: float}, plus "first_collision_obstacle" (str).
py::dict metrics_dict(const EpisodeMetrics& m);
// The trace as {column: 1-D array}, one entry per trace row (CSV column names of trace.csv).
py::dict trace_columns(const std::vector<TraceRow>& trace);
py::list events_list(const std::vector<EpisodeEvent>& events);
// One plan: command, status, branches (states N×3 x,y,theta; inputs N×2 v,omega), risk regions
// (K×4 branch,x,y,r), occluded regions, guidance path and point, telemetry.
py::dict plan_dict(const Plan& plan);
py::dict recorded_step_dict(const RecordedStep& s);
// An observation as seen by a planner, copied (nothing points back into C++).
py::dict observation_dict(const Observation& obs);
// n×2 array of points.
py::array_t<double> points_array(const std::vector<Vec2>& pts);

}  // namespace occnav::py_bind
