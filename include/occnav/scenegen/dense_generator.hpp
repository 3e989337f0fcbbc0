// The "dense" family: the paper's obstacle-dense kind of scene (Section V-A, Fig. 3). A straight
// route along +x from (0, 0) to (field_start + field_length + goal_clear, 0) enters, at
// x = field_start (default 14 m: at v_ref 1.8 m/s a robot accelerating from rest at 2 m/s² gets
// there after ≈ 8 s, the paper's "entering the obstacle-dense area" snapshot), a field of 1.5 m
// blocks standing in rows on both sides of the route:
//
//   * the lane between the two inner rows (inner edge to inner edge) has a width drawn per scene
//     from [lane_min, lane_max] (default 3–6 m: a one-lane service road or a warehouse aisle up to
//     a two-lane street between parked vehicles; the range is the scene's, never a planner's);
//   * each row is a sequence of blocks with gaps drawn from [row_gap_min, row_gap_max] along x,
//     each block pushed away from the route by up to `row_jitter`, each left out with probability
//     `row_missing`; with `outer_rows` a second row stands `outer_offset` beyond each inner row;
//   * `pairs` occluder/mover pairs stand by the route inside the rows: a 1.5 m occluder whose near
//     edge is [offset_min, offset_max] from the route (it juts out of its row into the lane) and,
//     right behind it (further along x, same side), a mover hidden from the start pose
//     (Assumption 1). Once the robot comes within `trigger` (paper: 2 m) the mover moves laterally
//     across the lane at [speed_min, speed_max] (paper: 0.6–1.0 m/s) and stops `stop_gap` short
//     of the opposite row's inner edge. Sides are random; consecutive occluders are at least
//     `spacing_min` apart. Row blocks that would touch an occluder, a mover or a mover's sweep are
//     left out;
//   * with `walls` (default), the street's side walls (buildings), `wall_gap` beyond the outermost
//     rows over the whole route (start to goal, 3 m past each end), so the way to the goal is the
//     lane (or a gap of the rows) and not around the field.
//
// Every scene returned has passed the checks all generated scenes pass (a collision-free passage
// exists at the start inside the inner rows' band, every mover is hidden from the start pose,
// validate_scenario accepts it), and one more: a collision-free passage also exists with every
// mover where it stops (both checks for a disc of the robot's width, passage_exists in
// generator.hpp: a car's length and turning radius may still not fit the passage left). The
// scene is a pure function of (params, seed); placement retries deterministically; nothing in it
// depends on a planner.
#pragma once

#include <cstdint>
#include <string>

#include "occnav/scenario/scenario.hpp"

namespace occnav {

struct DenseParams {
  double field_start = 14.0;   // x where the rows begin, m
  double field_length = 20.0;  // length of the rows along x, m
  double goal_clear = 4.0;     // open stretch after the rows before the goal, m
  double lane_min = 3.0;       // lane width between the inner rows' inner edges, m
  double lane_max = 6.0;
  double row_jitter = 0.4;     // each row block pushed away from the route by up to this, m
  double row_gap_min = 0.3;    // gap between consecutive blocks of a row, m
  double row_gap_max = 1.5;
  double row_missing = 0.15;   // probability that a row block is left out
  bool outer_rows = true;      // a second row beyond each inner row
  double outer_offset = 1.0;   // gap between an inner row's outer edge and its outer row, m (+ jitter)
  bool walls = true;           // side walls along the whole street
  double wall_gap = 0.5;       // gap between the outermost rows' reach and the walls, m
  double wall_thickness = 0.5; // m
  int pairs = 3;               // occluder/mover pairs
  double offset_min = 0.7;     // occluder's near edge from the route, m
  double offset_max = 1.1;
  double behind_min = 0.6;     // gap between occluder and mover along x, m
  double behind_max = 1.2;
  double spacing_min = 6.0;    // along-route distance between consecutive occluders, m
  double speed_min = 0.6;      // mover speed range, m/s (paper: 0.6–1.0)
  double speed_max = 1.0;
  double trigger = 2.0;        // mover trigger distance, m (paper: 2)
  double stop_gap = 0.3;       // a mover stops this far short of the opposite row's inner edge, m
  double block = 1.5;          // block edge, m (paper: 1.5)
  double gap = 0.3;            // smallest gap between two blocks, m
  double time_limit = 0.0;     // episode time limit, s; 0: 2.5 × route length / v_ref + 10

  // Sets one parameter from text ("pairs", "2"); InputError naming `where` on an unknown key or a
  // bad or out-of-range value.
  void set(const std::string& key, const std::string& text, const std::string& where = "--param");
  // Range checks across fields (min ≤ max, room for the pairs along the field, occluders inside
  // the lane ...).
  void validate(const std::string& where = "--param") const;
  // Route length start → goal, m.
  double route_length() const { return field_start + field_length + goal_clear; }
};

// The generated scene for `seed`, named "dense-<seed>". Throws InputError when no valid placement
// is found within the retry budget (the parameters ask for too much).
Scenario generate_dense(const DenseParams& params, std::uint64_t seed);

// The scene with every mover moved to where it stops (for the passage check of a robot that
// waits; exposed for tests).
Scenario with_movers_stopped(const Scenario& s);

}  // namespace occnav
