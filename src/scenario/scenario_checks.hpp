// Private to the scenario layer: the rules every Scenario must satisfy, shared by the YAML loader
// (which knows where each value came from) and validate_scenario (for generated scenarios).
#pragma once

#include <map>
#include <string>

#include "occnav/scenario/scenario.hpp"

namespace occnav::scenario_detail {

// Degrees → radians factor used by the loader and the writer (the same constant both ways, so a
// value written by scenario_to_yaml reads back to the same double).
inline constexpr double kRadPerDeg = kPi / 180.0;

// Limits on sizes and counts (besides those of yaml_reader.hpp).
inline constexpr double kMaxSize = 1e4;             // any length or size, m
inline constexpr double kMaxCoordinate = 1e5;       // |x|, |y| of any point, m
inline constexpr std::size_t kMaxObstacles = 10000;
inline constexpr std::size_t kMaxPathPoints = 10000;
inline constexpr double kMaxPhysicsRate = 10000.0;  // Hz
inline constexpr double kMaxTimeLimit = 3600.0;     // s
// Episode length in steps (time_limit × rate): bounds run time and the trace's memory.
inline constexpr double kMaxPhysicsSteps = 4e6;     // e.g. 3600 s at 1 kHz
inline constexpr double kMaxControlSteps = 1e5;     // e.g. 3600 s at 25 Hz; a trace row each
// Control steps × obstacles: the per-step obstacle snapshots `occnav run` records (≈ 50 B each).
inline constexpr double kMaxObstacleSnapshots = 2e7;
inline constexpr double kMaxSpeed = 100.0;          // any speed limit, m/s
inline constexpr double kMaxAccel = 100.0;          // any acceleration limit, m/s²
inline constexpr double kMaxObstacleSpeed = 50.0;   // |lateral velocity| of a mover, m/s
inline constexpr double kMaxProfileScale = 10.0;    // largest factor of a format 2 speed profile
inline constexpr std::size_t kMaxNameLength = 256;  // bytes
inline constexpr std::size_t kMaxParamList = 100000;
inline constexpr std::size_t kMaxParamString = 4096;

// Where a value of a loaded file was, and its text there (for messages that quote it).
struct ValueOrigin {
  SourceLocation where;
  std::string text;
};
// Key path (e.g. "obstacles[2].size[0]") → origin.
using OriginMap = std::map<std::string, ValueOrigin>;

// Checks every rule; throws InputError at the origin of the offending key when `origins` has
// it, otherwise at the scenario's source file (and the obstacle's entry for obstacle keys).
void check_scenario(const Scenario& s, const OriginMap* origins);

// True when `name` is a valid planner name for `planners:` ("*" or [A-Za-z0-9_-]+).
bool valid_planner_name(const std::string& name);
// True when `key` is a valid parameter key ([A-Za-z0-9_.-]+).
bool valid_param_key(const std::string& key);

}  // namespace occnav::scenario_detail
