// The planner interface. `plan()` is non-virtual: it checks the observation, times the call and
// hands over to the planner's own `do_plan()` (Drake's SolverBase → DoSolve). Planners are made
// by name from the registry (registry.hpp) and see the Observation only.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "occnav/planning/observation.hpp"
#include "occnav/planning/obstacle_memory.hpp"
#include "occnav/planning/params.hpp"
#include "occnav/planning/plan.hpp"

namespace occnav {

class Planner {
 public:
  explicit Planner(ParamSet params) : params_(std::move(params)) {}
  virtual ~Planner() = default;
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;

  // Plans one control step. Validates `obs` (finite state, robot spec present), measures the
  // call's wall time into plan.telemetry.plan_ms, and guarantees a finite, limit-respecting
  // control in the returned plan: a planner that yields NaN gets a braking fallback and the
  // status kFallback. The returned reference stays valid until the next call.
  const Plan& plan(const Observation& obs);

  // Test seam for the planner contract test (tests/unit/planners/contract_test.cpp): the planner's
  // own output for `obs`, as do_plan() leaves it - before plan() replaces a non-finite control,
  // clamps it to the car's limits and times the call. Validates `obs` as plan() does and advances
  // the planner's state exactly as plan() would; episodes never call it.
  const Plan& plan_raw(const Observation& obs);

  // Forgets everything learnt in an episode (warm starts, beliefs); `seed` is the episode seed.
  void reset(std::uint64_t seed);

  virtual std::string name() const = 0;
  const ParamSet& params() const { return params_; }

 protected:
  virtual void do_plan(const Observation& obs, Plan& out) = 0;
  virtual void do_reset(std::uint64_t /*seed*/) {}
  // Planners that call this see, besides the visible obstacles, the static ones they saw
  // recently (obstacle_memory.hpp); off unless called.
  void use_obstacle_memory(const ObstacleMemoryParams& p) { memory_ = ObstacleMemory(p); }
  ParamSet params_;

 private:
  Plan plan_;
  ObstacleMemory memory_{ObstacleMemoryParams{false, 0.0, 0.0}};
  Observation remembered_;  // the observation with remembered obstacles (buffers reused)
};

// Braking command for one control period: speed reduced by the car's maximum deceleration,
// yaw rate kept within what the steering allows at the new speed.
Vec2 braking_command(const Observation& obs, double control_period);

}  // namespace occnav
