// The "robust" family: varied scenes a user might write, to test planners outside the paper's
// straight occluded corridor. Each seed picks one kind (round robin over kinds(), so any run of
// consecutive seeds covers every kind; or one fixed kind with `kind=NAME`) and draws its geometry
// within realistic ranges:
//
//   arc           a circular bend (radius 12–30 m, 60–160°) through scattered blocks
//   l_turn        a 90° turn around a building whose corner the straight start→goal line cuts
//   chicane       a walled corridor with boards from alternate walls leaving 2.0–2.8 m gaps
//   gap           one or two walls across the route, each with a 2.0–2.5 m opening off the route
//   parking       an aisle between rows of parked cars, pedestrians hidden between the cars
//   walls         a corridor of long thin walls with openings, slender rotated boards around it
//   clutter       a dense field of mixed-size rotated boxes (15–25% covered)
//   long_route    a 150–170 m route with gentle bends, sparse blocks and hidden crossings
//   hairpin       a U-turn around the end of a divider wall; the goal lies behind the divider
//   facing_block  the start in a dead-end bay facing its wall; min_speed < 0 (reversing allowed)
//   narrow_view   a turn around a large block seen with a 40–70° sensor: it leaves the view
//   crossing      hidden movers from either side at 0.4–1.4 m/s, triggers 1.5–3.5 m
//   slalom        pillars on and beside the route, alternating sides
//
// With `variants` on (default), each scene also draws a robot (default, small 0.5×0.3 m at
// 0.7 m/s, large 1.6×0.9 m, or fast at v_ref 3.5 m/s), a sensor (default, narrow 50–80° or short
// 5–7 m range), a control rate (10, 5 or 20 Hz) and a frame (as built heading +x, heading west,
// or rotated by an arbitrary angle, and translated). Kinds that need one fix it (narrow_view's
// narrow sensor, facing_block's negative min_speed).
//
// Hidden movers stand behind an occluder (a static block or parked car) so that the ray from the
// start to the mover's centre meets the occluder first (Assumption 1); triggered, each crosses
// the reference path along its normal and stops on the other side.
//
// Every scene returned has passed the checks all generated scenes pass (in the frame it was built
// in, before rotation): a collision-free passage exists from start to goal inside the scene's
// bounds, every mover is hidden from the start pose, and validate_scenario accepts it (after
// rotation). Scenes are built without regard to any planner. A scene is a pure function of
// (params, seed); placement retries deterministically.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "occnav/scenario/scenario.hpp"

namespace occnav {

struct RobustParams {
  std::string kind = "any";  // "any" (round robin by seed) or one of robust_kinds()
  bool variants = true;      // draw robot, sensor, control rate and frame (false: defaults, +x)
  double gap = 0.3;          // smallest gap between two placed obstacles, m
  double time_limit = 0.0;   // episode time limit, s; 0: 2.5 × path length / v_ref + 15

  // Sets one parameter from text ("kind", "hairpin"); InputError naming `where` on an unknown key
  // or a bad value.
  void set(const std::string& key, const std::string& text, const std::string& where = "--param");
  void validate(const std::string& where = "--param") const;
};

// The kind names, in round-robin order (seed 1 → the first).
const std::vector<std::string>& robust_kinds();
// The kind `seed` builds under `params` (params.kind, or the round-robin pick for "any").
std::string robust_kind_for(const RobustParams& params, std::uint64_t seed);

// The generated scene for `seed`, named "robust-<seed>-<kind>". Throws InputError when no valid
// placement is found within the retry budget.
Scenario generate_robust(const RobustParams& params, std::uint64_t seed);

}  // namespace occnav
