// One episode, end to end: world, vehicle, perception, planner, recorder, metrics. A pure
// function of (scenario, planner configuration, seed): same inputs, same trace, whatever the
// thread count; only measured times differ.
#pragma once

#include <cstdint>
#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "occnav/episode/metrics.hpp"
#include "occnav/episode/record.hpp"
#include "occnav/planning/observation.hpp"
#include "occnav/planning/params.hpp"
#include "occnav/scenario/scenario.hpp"

namespace occnav {

class Planner;

struct EpisodeOptions {
  std::string planner = "tracker";
  std::vector<std::pair<std::string, std::string>> overrides;  // "--set planner.KEY=VALUE" pairs
  // The planner's resolved parameters (resolve_params in planners/registry.hpp), as run and
  // stored. Callers that resolved them (run, compare, sweeps, Python) pass them here and the
  // episode uses them as they are; when empty, the episode resolves the scenario's overrides and
  // `overrides` itself, once. `overrides` is then only recorded (result.json "overrides.cli").
  std::optional<ParamSet> params;
  std::optional<std::uint64_t> seed;   // replaces the scenario's seed
  bool record_steps = false;           // keep every step's plan and obstacles (for rendering)
  // Deadlock stop: the episode ends (event "stalled", no success) once the robot has stood still,
  // speed below stall_speed, for stall_time seconds in a row. 0 disables it. A robot that waits
  // for a mover to pass resumes well within 10 s; one that stays put longer would do so until
  // the time limit, which only costs simulation time.
  double stall_time = 10.0;            // s
  double stall_speed = 0.05;           // m/s
  double wall_clock_limit_s = 0.0;     // 0: none; else the episode stops with an error status
  // When set and true, the episode stops at the next control step with status
  // "error: interrupted" (a signal handler sets it); may be null.
  const std::atomic<bool>* cancel = nullptr;
  // Called after every control step (for progress, live snapshots); may be empty.
  std::function<void(const RecordedStep&)> on_step;
  // Called right before every plan() call with the Observation the planner is given (for
  // recording and replaying planner inputs, e.g. bench_planners); may be empty. The
  // Observation's raw pointers point into the Scenario: a copy stays valid while it lives.
  std::function<void(const Observation&)> on_observation;
  // Test seam: called once with the planner right after it is built (before reset and the first
  // plan), e.g. to arm CmpcPlanner::fault_injection(); may be empty. Empty changes nothing.
  std::function<void(Planner&)> configure_planner;
};

struct EpisodeResult {
  std::string scenario_name;
  std::string planner;
  std::uint64_t seed = 0;
  ParamSet params;                     // resolved planner parameters
  std::vector<std::pair<std::string, std::string>> overrides;  // the "--set" pairs applied
  EpisodeMetrics metrics;
  EpisodeRecord record;
  std::string status = "ok";           // "ok", or "error: ..." when the episode could not finish
};

// The episode's simulator, driven one control step at a time (the loop of run_episode turned
// inside out, for planners that live outside the registry, e.g. in Python). Construction builds
// the world and advances to the first control step; then, until done(): read observation(), decide
// a command, call step(). finish() closes the trace and computes the metrics. run_episode is this
// loop with a registered planner, so both give the same trace for the same commands.
// `scenario` is kept by reference and must outlive the object.
class EpisodeSim {
 public:
  // Throws InputError for unusable simulation rates. Uses options.stall_time, stall_speed,
  // wall_clock_limit_s, record_steps and on_step; the planner fields are not used.
  EpisodeSim(const Scenario& scenario, std::uint64_t seed, const EpisodeOptions& options);
  ~EpisodeSim();
  EpisodeSim(const EpisodeSim&) = delete;
  EpisodeSim& operator=(const EpisodeSim&) = delete;

  // True once a stop condition held (goal, collision with stop_on_collision, time limit, stall,
  // wall-clock limit) or the episode failed; the trace then holds its final row.
  bool done() const;
  // What the planner is given at the current control step (only visible obstacles). Its raw
  // pointers point into the scenario. InternalError when done().
  const Observation& observation() const;
  double time() const;            // simulation time of the current control step, s
  int control_step() const;       // control steps taken so far
  const std::string& stop_reason() const;  // "" while running; "goal", "time limit", ...
  // Applies `plan` (its command, already within the car's limits, and its telemetry for the
  // trace) for one control period, then advances to the next control step or a stop.
  void step(const Plan& plan);
  // Ends the episode at the current control step without a command: the step's row is kept
  // (unplanned) and `status` ("error: ..." for a planner failure, or "ok") becomes the result's.
  void stop_here(const std::string& status);
  // Ends the episode with `status` without a final row (a fault outside the planner call).
  void fail(const std::string& status);
  // The moment options.wall_clock_limit_s runs out (nullopt without a limit): run_episode opens a
  // DeadlineScope (core/deadline.hpp) with it around plan(), so a slow solve stops inside.
  std::optional<std::chrono::steady_clock::time_point> wall_deadline() const;
  // True when the wall-clock limit has run out; stop_wall_clock() then ends the episode at the
  // current control step as the control-step check does (status "error: wall-clock limit",
  // stop reason "wall clock", the step's row kept unplanned).
  bool wall_clock_exceeded() const;
  void stop_wall_clock();
  // Closes the episode (stop_here("ok") first if it is still running) and returns the record
  // and metrics; the planner fields of the result are left for the caller. Call once.
  EpisodeResult finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Clamps a command to the car's input limits: speed within [min_speed, max_speed], yaw rate
// within what the steering allows at that speed (what Planner::plan guarantees).
Vec2 limit_command(const RobotSpec& robot, double v, double omega);

// Runs one episode. Bad configuration (unknown planner or parameter) throws InputError; a
// planner fault is survived and counted (fallbacks), never thrown.
EpisodeResult run_episode(const Scenario& scenario, const EpisodeOptions& options);

}  // namespace occnav
