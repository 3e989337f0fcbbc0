// What a planner is given each control step, and nothing else: the robot's own state, the
// obstacles it can see (Assumption 1), the task, and the car's limits. Hidden obstacles are
// absent by construction; that wall keeps the benchmark honest.
#pragma once

#include <cstdint>
#include <vector>

#include "occnav/core/geometry.hpp"
#include "occnav/scenario/scenario.hpp"

namespace occnav {

// A convex piece of an obstacle of another shape than a box: its bounding box and the radius of
// the circle around that box's centre that holds the piece (a circle piece: its own radius).
struct ObstaclePart {
  OrientedBox box;
  double bound_r = 0.0;
  // What `box` is of the piece: the piece itself (a wall segment, a rectangle), the bounding box
  // of a circle of radius bound_r, or the bounding box of another convex polygon.
  enum class Kind { kPolygon, kBox, kCircle };
  Kind kind = Kind::kPolygon;
};

struct VisibleObstacle {
  int id = -1;             // stable index of the obstacle in the scenario
  OrientedBox box;         // current box (another shape: its bounding box)
  Circle bound;            // bounding circle (centre = box centre), eq. (Gobs) uses it
  Vec2 velocity;           // current velocity, m/s (0 for static ones)
  // Empty for a box; otherwise the shape's pieces (a circle, a convex polygon, one per wall
  // segment), each moving with `velocity`. Planners cover each piece with circles.
  std::vector<ObstaclePart> parts;
  // Out of view, handed on by the planner's memory of static obstacles (obstacle_memory.hpp).
  bool remembered = false;
};

struct Observation {
  double t = 0.0;                        // simulation time, s
  int step = 0;                          // control step index
  std::uint64_t seed = 0;                // episode seed (planners derive per-step seeds from it)
  Pose pose;                             // robot pose (centre of the footprint)
  double v = 0.0;                        // forward speed, m/s
  double omega = 0.0;                    // yaw rate, rad/s
  double steer = 0.0;                    // current steering angle, rad
  Vec2 goal;                             // goal position, m
  double v_ref = 1.8;                    // reference speed, m/s
  const std::vector<Vec2>* reference_path = nullptr;  // polyline, owned by the scenario
  std::vector<VisibleObstacle> obstacles;  // visible obstacles only
  SensorSpec sensor;                     // range and field of view, for occlusion reasoning
  const RobotSpec* robot = nullptr;      // footprint and limits, owned by the scenario
  Vec2 default_obstacle_size{1.5, 1.5};  // size assumed for a hypothesised hidden obstacle, m
  double control_period = 0.1;           // time until the next plan() call, s (1 / control rate)
};

}  // namespace occnav
