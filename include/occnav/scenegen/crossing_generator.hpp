// The "crossing" family: random scenes built like the paper's (and like scenarios/paper.yaml).
// A straight route along +x from (0, 0) to (length, 0) runs through an obstacle field. Close to
// the route stand `pairs` occluder/mover pairs: a 1.5 m occluder whose near edge is `offset` from
// the route, and behind it (further along x, same side) a mover that is hidden from the start
// pose (Assumption 1) and, once the robot comes within `trigger` (paper: 2 m), crosses the route
// at 0.6–1.0 m/s (paper) to the mirror position on the other side and stops there. Consecutive
// pairs stand on alternate sides (or each on a random side), at least `spacing_min` apart, so
// the side of the route opposite an occluder is open: no block stands within `open_width` of the
// route there, from `open_margin` before the occluder to `open_margin` past its mover, so a
// planner that respects the paper's risk regions can swing out, as the paper's risk-region
// planners do. Every other static block keeps `clearance` from the route (paper.yaml: 3.75 m).
//
// Every scene returned has passed the checks all generated scenes pass: a collision-free
// passage exists at the start, every mover is hidden from the start pose, and validate_scenario
// accepts it. The scene is a pure function of (params, seed); placement retries deterministically.
#pragma once

#include <cstdint>
#include <string>

#include "occnav/scenario/scenario.hpp"

namespace occnav {

struct CrossingParams {
  double length = 36.0;        // route length, m (paper.yaml: 36)
  double width = 20.0;         // obstacle field spans |y| ≤ width/2, m
  int pairs = 2;               // occluder/mover pairs (paper.yaml: 2)
  bool alternate = true;       // pairs on alternate sides (first side random); false: random sides
  double offset_min = 0.7;     // occluder's near edge from the route, m (paper.yaml: 0.9)
  double offset_max = 1.1;
  double behind_min = 0.6;     // gap between occluder and mover along x, m (paper.yaml: 0.9)
  double behind_max = 1.2;
  double spacing_min = 9.0;    // along-route distance between consecutive occluders, m (paper.yaml: 10)
  double speed_min = 0.6;      // mover speed range, m/s (paper: 0.6–1.0)
  double speed_max = 1.0;
  double trigger = 2.0;        // mover trigger distance, m (paper: 2)
  double block = 1.5;          // block edge, m (paper: 1.5)
  double clearance = 3.75;     // other static blocks keep this distance from the route, m
  double open_width = 7.5;     // opposite an occluder nothing stands this close to the route, m
  double open_margin = 4.0;    // ... from this far before the occluder to this far past its mover, m
  double density = 0.08;       // fraction of the field beyond `clearance` covered by other blocks
  double gap = 0.3;            // smallest gap between two blocks, m
  double start_clear = 8.0;    // no pair before x = start_clear, m
  double goal_clear = 4.0;     // the last mover stands at least this far before the goal, m
  double time_limit = 0.0;     // episode time limit, s; 0: 2.5 × length / v_ref + 10

  // Sets one parameter from text ("pairs", "3"); InputError naming `where` on an unknown key or a
  // bad or out-of-range value.
  void set(const std::string& key, const std::string& text, const std::string& where = "--param");
  // Range checks across fields (min ≤ max, room for the pairs along the route ...).
  void validate(const std::string& where = "--param") const;
};

// The generated scene for `seed`. Throws InputError when no valid placement is found within the
// retry budget (the parameters ask for too much).
Scenario generate_crossing(const CrossingParams& params, std::uint64_t seed);

}  // namespace occnav
