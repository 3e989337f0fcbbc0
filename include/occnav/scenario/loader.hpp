// Strict YAML loading of scenarios. An unknown key, a wrong type, a missing required field or a
// value out of range throws InputError naming the file, line, column, key path and value, e.g.
//   scenarios/x.yaml:12:11: key 'robot.length': must be in (0, 10000] m, got -0.8
// Nothing is returned partially: a scenario either loads whole and valid, or throws.
//
// The format (every key is documented in the fully commented scenarios/paper.yaml; angles are
// degrees in the file, radians in the model; "req." marks required keys, the rest default to the
// Scenario struct's values):
//   name (req.), seed
//   robot (req.): length, width, wheelbase, max_steer_deg, max_steer_rate_deg, max_speed,
//                 min_speed, max_accel, max_decel, v_ref, goal_tolerance,
//                 start (req.): {x (req.), y (req.), theta_deg},  goal (req.): {x (req.), y (req.)}
//   sensor: range, fov_deg
//   reference_path: [[x, y], ...]            (2 or more points; default start → goal)
//   default_obstacle_size: [w, h]
//   obstacles: - {name (req.), center (req.): [x, y], size: [w, h], yaw_deg,
//                 motion: {trigger_distance, velocity, travel}}
//   sim: physics_rate, control_rate, time_limit, stop_on_collision
//   planners: {<planner name or "*">: {<key>: number | [numbers] | true/false | string}}
// Format 2 (`format: 2`; README.md "Scenario format 2"; src/scenario/format2_reader.cpp) adds
//   obstacles: - {..., shape: {kind: box|circle|polygon|wall, ...}, motion: {kind: lateral|velocity|
//                 trajectory, ...}, trigger: {kind: distance|point|time|visible|region, ...} | name}
//   triggers: {<name>: <trigger>},  expect: {collision, success},  sensor.visibility,
//   robot.goal: {x, y} | {box: {...}} | {polygon: [...]} with heading_deg, heading_tolerance_deg
// Limits: sizes and lengths <= 1e4 m, coordinates within ±1e5 m, <= 10000 obstacles,
// physics_rate <= 10000 Hz and an integer multiple of control_rate, time_limit <= 3600 s; files
// <= 16 MiB, nesting <= 64 levels (see yaml_reader.hpp and src/scenario/scenario_checks.hpp).
#pragma once

#include <string>

#include "occnav/scenario/scenario.hpp"

namespace occnav {

// Loads and validates a scenario file.
Scenario load_scenario_file(const std::string& path);
// Loads and validates a scenario from YAML text; `file_name` is used in messages.
Scenario load_scenario_text(const std::string& yaml_text, const std::string& file_name);
// Checks every rule — ranges, limits and the cross-field rules (start footprint and goal outside
// obstacles, unique obstacle names, control rate dividing the physics rate, ...). Called by the
// loaders; exposed for generated scenarios, whose messages then name the key path (and
// `source_file` when set) instead of a line.
void validate_scenario(const Scenario& s);
// Writes a scenario as YAML that load_scenario_text reads back to the same Scenario (every
// field explicit; numbers in their shortest exact form; angles in degrees chosen so that they
// convert back to the same radians whenever such a decimal exists — always for a scenario that
// was itself loaded from YAML, otherwise within one rounding).
std::string scenario_to_yaml(const Scenario& s);

}  // namespace occnav
