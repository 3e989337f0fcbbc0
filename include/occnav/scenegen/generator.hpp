// Random scenes of the paper's kind: an occluded, obstacle-dense corridor along +x with 1.5 m
// static blocks and lateral movers hidden behind them that cross the route when the robot comes
// within their trigger distance (paper: 0.6–1.0 m/s, 2 m). Every scene returned has been checked:
// a collision-free passage exists at the start, every mover is hidden from the start pose
// (Assumption 1), and validate_scenario passes. Placement retries deterministically.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "occnav/scenario/scenario.hpp"

namespace occnav {

struct CorridorParams {
  double length = 30.0;         // corridor length along +x, m
  double width = 8.0;           // corridor width (y from -width/2 to +width/2), m
  double density = 0.12;        // fraction of the obstacle zone's area covered by static blocks
  int movers = 2;               // lateral movers, each hidden behind a static block
  double speed_min = 0.6;       // mover speed range, m/s (paper: 0.6–1.0)
  double speed_max = 1.0;
  double trigger = 2.0;         // mover trigger distance, m (paper: 2 m)
  double block = 1.5;           // block edge, m (paper: 1.5 m)
  double start_clear = 5.0;     // obstacle-free stretch after the start, m
  double goal_clear = 3.0;      // obstacle-free stretch before the goal, m
  double gap = 0.3;             // smallest gap between two blocks, m
  double time_limit = 0.0;      // episode time limit, s; 0: 2.5 × length / v_ref + 10
  bool walls = false;           // add thin side walls along the corridor edges

  // Sets one parameter from text ("length", "30"); InputError naming `where` on an unknown key
  // or a bad or out-of-range value.
  void set(const std::string& key, const std::string& text, const std::string& where = "--param");
  // Range checks across fields (speed_min ≤ speed_max, room for the movers ...).
  void validate(const std::string& where = "--param") const;
  // Canonical "key=value" list, in a fixed order (for case ids and manifests).
  std::vector<std::pair<std::string, std::string>> items() const;
};

// The generated scene for `seed`: a pure function of (params, seed). Throws InputError when no
// valid placement is found within the retry budget (the parameters ask for too dense a scene).
Scenario generate_corridor(const CorridorParams& params, std::uint64_t seed);

// --- the checks, exposed for tests -------------------------------------------------------------

// True when a collision-free passage for the robot exists from its start to its goal among the
// obstacles at their initial positions: breadth-first search on an occupancy grid of
// `resolution` metres inflated by the robot's half-width, inside the box [x0,x1]×[y0,y1].
bool passage_exists(const Scenario& s, double x0, double x1, double y0, double y1, double resolution = 0.1);
// Assumption 1 from `pose` ignoring range and field of view: true when the segment from the pose
// to obstacle `i`'s centre meets another obstacle before obstacle `i` itself.
bool occluded_from(const Scenario& s, const Pose& pose, int i);
// Distance along the segment a→b, as a fraction in [0, 1], at which it first enters `box`;
// a negative value when it misses.
double segment_box_entry(Vec2 a, Vec2 b, const OrientedBox& box);

}  // namespace occnav
