// The part of an Observation that one episode fixes, filled from its scenario in one place (the
// episode loop, the Ipopt comparison bench and the tests' scene builder).
#pragma once

#include <cstdint>

#include "occnav/planning/observation.hpp"
#include "occnav/scenario/scenario.hpp"

namespace occnav {

// An observation with the fields one episode of `s` fixes: seed, goal, reference speed and path,
// sensor, robot, default obstacle size and control period; the rest (time, pose, speeds,
// obstacles) at their defaults. It points into `s`, which must outlive it.
inline Observation episode_observation(const Scenario& s, std::uint64_t seed, double control_period) {
  Observation obs;
  obs.seed = seed;
  obs.goal = s.robot.goal;
  obs.v_ref = s.robot.v_ref;
  obs.reference_path = &s.reference_path;
  obs.sensor = s.sensor;
  obs.robot = &s.robot;
  obs.default_obstacle_size = s.default_obstacle_size;
  obs.control_period = control_period;
  return obs;
}

}  // namespace occnav
