// Scenes and observations for unit tests, built in code: a straight road along +x, 1.5 m blocks
// (static or lateral movers) as the scenario and as a planner sees them, and one observation of
// the robot on that road. One builder for the sim, planner and episode tests.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "occnav/planning/episode_observation.hpp"
#include "occnav/planning/observation.hpp"
#include "occnav/scenario/scenario.hpp"

namespace occnav::test {

// The car at the origin facing +x, the goal `length` m ahead on the x axis, the reference path the
// straight line from start to goal; no obstacles, every other field at its default.
inline Scenario straight_road(const std::string& name, double length) {
  Scenario s;
  s.name = name;
  s.robot.start = {{0.0, 0.0}, 0.0};
  s.robot.goal = {length, 0.0};
  s.reference_path = {{0.0, 0.0}, {length, 0.0}};
  return s;
}

// The car at the origin facing +x on an L-shaped road: the reference path (0,0) → (leg1, 0) →
// (leg1, leg2), a left turn, with the goal at its end.
inline Scenario l_turn_road(const std::string& name, double leg1, double leg2) {
  Scenario s = straight_road(name, leg1);
  s.robot.goal = {leg1, leg2};
  s.reference_path = {{0.0, 0.0}, {leg1, 0.0}, {leg1, leg2}};
  return s;
}

// An axis-aligned block of the scenario centred at `c` (1.5 m x 1.5 m unless `size` is given),
// static or moving laterally.
inline ObstacleSpec block_spec(const std::string& name, Vec2 c, std::optional<LateralMotion> motion = std::nullopt,
                               Vec2 size = {1.5, 1.5}) {
  ObstacleSpec o;
  o.name = name;
  o.box = {c, size, 0.0};
  o.motion = motion;
  return o;
}

// A box as a planner sees it: id, box, bounding circle and velocity.
inline VisibleObstacle visible_box(int id, const OrientedBox& box, Vec2 velocity = {}) {
  VisibleObstacle o;
  o.id = id;
  o.box = box;
  o.bound = o.box.bounding_circle();
  o.velocity = velocity;
  return o;
}

// The paper's 1.5 m block as a planner sees it.
inline VisibleObstacle visible_block(int id, Vec2 c, Vec2 velocity = {}) {
  return visible_box(id, OrientedBox{c, {1.5, 1.5}, 0.0}, velocity);
}

// What the robot on `s` observes at control step `step` (t = 0.1 s per step) at `pose`, driving
// at speed `v` and yaw rate `omega`, with `obstacles` in view. The observation points into `s`:
// `s` must outlive it.
inline Observation observe(const Scenario& s, int step, std::uint64_t seed, Pose pose, double v, double omega,
                           std::vector<VisibleObstacle> obstacles) {
  Observation obs = episode_observation(s, seed, 0.1);
  obs.t = 0.1 * step;
  obs.step = step;
  obs.pose = pose;
  obs.v = v;
  obs.omega = omega;
  obs.obstacles = std::move(obstacles);
  return obs;
}

}  // namespace occnav::test
