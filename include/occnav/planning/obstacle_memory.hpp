// A short-term map of the static obstacles a planner has seen. Planners see only what is visible
// now (Assumption 1); a car turning past a block loses it from a narrow field of view and would
// plan through it. The memory keeps each obstacle seen at rest (zero velocity) at its last seen
// box for `forget_after` seconds, or until the robot is farther than `max_distance` from it,
// and hands it to the planner as if visible while it is out of view. It never adds an obstacle
// the planner has not seen, and movers are not remembered as static: an obstacle once seen moving
// is dropped from the static map and never remembered at rest again. (A mover seen only at rest
// before it starts is remembered at that spot until it is seen again or forgotten: a conservative
// ghost.) A mover that leaves the view while moving is tracked for `track_time` seconds at its
// last seen velocity, c(t) = c_seen + v·(t − t_seen) (its velocity is handed on, so the planners'
// constant-velocity prediction continues from there), then dropped: a mover that crosses in from
// beside the robot, outside a narrow field of view, is not forgotten the instant it leaves it.
//
// Off by the planners' `remember_obstacles` parameter (false) for paper-literal runs.
#pragma once

#include <vector>

#include "occnav/planning/observation.hpp"

namespace occnav {

struct ObstacleMemoryParams {
  bool enabled = true;
  double forget_after = 30.0;  // s since last seen
  double max_distance = 30.0;  // m from the robot's centre to the obstacle's bounding circle
  double track_time = 2.0;     // s a mover is tracked after it was last seen moving (0: never)
};

class ObstacleMemory {
 public:
  explicit ObstacleMemory(ObstacleMemoryParams p = {}) : params_(p) {}
  const ObstacleMemoryParams& params() const { return params_; }
  void clear();
  // Records the obstacles of `obs` (at rest: remembered or refreshed; moving: dropped for good)
  // and forgets the stale and far ones.
  void update(const Observation& obs);
  // `obs` with every remembered obstacle not visible in it appended (copied into `out`, whose
  // buffers are reused); returns `out`.
  const Observation& augment(const Observation& obs, Observation& out) const;
  // Remembered obstacles (ids) and those seen moving, for tests and the plan record.
  std::size_t size() const { return entries_.size(); }
  bool remembers(int id) const;

 private:
  struct Entry {
    VisibleObstacle last;  // as last seen (static map: velocity 0; tracks: its velocity)
    double t_seen = 0.0;
  };
  ObstacleMemoryParams params_;
  std::vector<Entry> entries_;
  std::vector<Entry> tracks_;  // movers last seen moving, with their velocity
  std::vector<int> moved_;  // ids seen moving
};

}  // namespace occnav
