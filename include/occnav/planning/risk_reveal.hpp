// Risk circles that end where the plan sees them (ours; the CMPC family's parameter risk_reveal).
//
// A risk circle stands for a hidden obstacle whose centre c lies on the edge of an occluder's
// shadow (eq. centers; with the hiding room, the first point there where one fits). Under
// Assumption 1 such an obstacle is seen as soon as c is in view: within the sensor's range and
// field of view, with the sight line from the robot reaching c before it enters any visible
// obstacle. With braking regions (risk_regions.hpp) the radius of a state already holds the room
// to stop from that state's speed, so the first planned state from which c is in view is the last
// state the circle has to keep clear: if an obstacle is at c it is seen from there and the robot
// brakes; if none is, c is free space for the rest of the horizon. The paper's circle instead
// constrains all N states, as if the robot never looked: in a lane lined with blocks the circles
// of the blocks hidden along the row then push the whole plan towards the other side even where
// the plan itself will have looked behind them.
//
// The planned states are predicted before the solve: the previous plan shifted by one control
// period (a plan made then for t + k·Δt), or, without a usable previous plan, the robot rolled
// straight on at its speed (a standing robot sees nothing new, and keeps every circle whole).
// Each re-plan checks again from its own prediction, so the first executed states always keep the
// circle: safety rests on the braking room of the states before the one that sees c.
//
// Only the circles of occluded regions are cut; blind points (seen_space.hpp) are out of view by
// definition and stay whole.
#pragma once

#include <vector>

#include "occnav/core/geometry.hpp"
#include "occnav/planning/observation.hpp"

namespace occnav {

// A predicted sensor pose of the plan: the footprint centre and heading of state s(k).
struct SightPose {
  Vec2 p;
  double theta = 0.0;
};

// Whether `c` is in view from `from` (Assumption 1 for a point): ‖c − p‖ ≤ range, the bearing
// within ±fov/2 of the heading (any bearing for fov ≥ 2π), and the segment p → c entering none
// of obs.obstacles. `first` (an index into obs.obstacles, or −1) is tested first: the occluder
// whose shadow holds c, the usual blocker.
bool point_in_view(const Observation& obs, const SightPose& from, Vec2 c, int first = -1);

// The first k ∈ [1, n] for which path[k − 1] (the pose of state s(k)) has `c` in view; n + 1 when
// none has.
int first_state_seeing(const Observation& obs, Vec2 c, int first, const SightPose* path, int n);

}  // namespace occnav
