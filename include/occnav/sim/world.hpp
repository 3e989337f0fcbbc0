// The Box2D world: static blocks as static bodies, lateral movers as kinematic bodies started by
// their trigger, and the car as a dynamic body with a sensor fixture whose transform follows the
// vehicle model, so Box2D reports its contacts with every obstacle. A contact is a collision.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "occnav/core/geometry.hpp"
#include "occnav/scenario/scenario.hpp"
#include "occnav/scenario/shape.hpp"

namespace occnav {

struct ContactEvent {
  double t = 0.0;       // time of first contact, s
  int obstacle = -1;    // index into Scenario::obstacles
};

struct RayHit {
  int obstacle = -1;        // closest obstacle hit, -1 if none
  double fraction = 1.0;    // along the segment, in [0, 1]
  Vec2 point;
};

class World {
 public:
  explicit World(const Scenario& scenario);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Restores the initial state (obstacles at their start, movers idle, no contacts).
  void reset();
  // Advances by dt: places the car at `car_pose`, starts movers whose trigger the car has
  // reached, moves the movers (stopping them after their travel), steps Box2D and records
  // contacts that began in this step.
  // `car_pose` and `car_velocity` are the car's state at the end of the step (time() + dt, i.e.
  // after the vehicle's own step); contacts and triggers are stamped with that time. A mover's
  // displacement is |velocity|·(t − t_trigger), capped at its travel, computed exactly.
  void step(double dt, const Pose& car_pose, Vec2 car_velocity);

  double time() const;
  int obstacle_count() const;
  OrientedBox obstacle_box(int i) const;      // current box (a non-box shape: its bounding box)
  Pose obstacle_pose(int i) const;            // current origin pose (a box: centre and yaw)
  // True when obstacle i is a plain box (its box is its shape).
  bool obstacle_is_box(int i) const;
  const ObstacleSpec& obstacle_spec(int i) const;
  // The convex pieces of obstacle i at its current place (shape.hpp).
  void obstacle_pieces(int i, std::vector<ShapePiece>& out) const;
  Vec2 obstacle_velocity(int i) const;        // current velocity, m/s
  bool obstacle_triggered(int i) const;       // a mover that has started
  double obstacle_trigger_time(int i) const;  // when a mover started, s (NaN before / static)
  // The test a `visible` trigger (format 2) uses: true when obstacle i is seen from the pose.
  // Perception sets it (the episode wires it); without it such triggers never fire.
  void set_visibility_test(std::function<bool(const Pose&, int)> test);
  // Movers that started during the last step, in index order.
  const std::vector<int>& new_triggers() const;
  // Contacts that began during the last step, one per obstacle, sorted by obstacle index.
  const std::vector<ContactEvent>& new_contacts() const;
  // Obstacles currently touching the car.
  std::vector<int> touching() const;
  // Closest obstacle hit by the segment from a to b (Box2D ray cast, clipped to the closest hit).
  // The car's own fixture never blocks; a ray starting inside a box does not report that box
  // (Box2D polygon ray casts ignore the starting shape). `point` is b when nothing is hit.
  RayHit ray_cast(Vec2 a, Vec2 b) const;
  // Distance from `footprint` to the nearest obstacle box at its current place, m (+inf without
  // obstacles); `nearest` (if given) gets that obstacle's index, the lowest among equal distances.
  // Exactly the minimum of obstacle_distance over every obstacle, found through a spatial grid of the
  // static ones (pruned by bounding-box lower bounds) plus every mover.
  double clearance(const OrientedBox& footprint, int* nearest = nullptr) const;
  // Distance from `footprint` to obstacle i at its current place (box_distance for a box, the
  // nearest of its pieces for another shape), m: the quantity clearance() minimises.
  double obstacle_distance(int i, const OrientedBox& footprint) const;
  // Indices (ascending) of the obstacles whose axis-aligned bounding box comes within `r` of `p`
  // at their current place: a superset of those whose centre is within r.
  void obstacles_near(Vec2 p, double r, std::vector<int>& out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace occnav
