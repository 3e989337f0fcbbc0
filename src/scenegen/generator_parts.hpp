// Pieces the scene generators share (internal to the sweep layer): parameter parsing with
// messages that name where a value came from, block construction, spacing tests, and the
// checks every generated scene must pass before it is returned.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <initializer_list>
#include <string>
#include <vector>

#include "occnav/core/error.hpp"
#include "occnav/core/format.hpp"
#include "occnav/core/rng.hpp"
#include "occnav/scenario/scenario.hpp"

namespace occnav::generator_parts {

// Ten significant digits, printf "%.10g".
inline std::string fmt(double v) { return format_general(v, 10); }

// A finite number from `text`, or an InputError naming `where` and the key.
double parse_number(const std::string& key, const std::string& text, const std::string& where);
// `v` in [lo, hi], or an InputError naming `where`, the key and the value.
void check_range(const std::string& key, double v, double lo, double hi, const std::string& where);
// A whole number in [lo, hi] (e.g. a count), or an InputError.
int parse_count(const std::string& key, const std::string& text, int lo, int hi, const std::string& where);
// "true"/"1" or "false"/"0", or an InputError.
bool parse_bool(const std::string& key, const std::string& text, const std::string& where);

// One numeric generator parameter: its key, where its value goes and its range.
struct NumberField {
  const char* name;
  double* value;
  double lo, hi;
};
// Parses `text` as a number and stores it in the field named `key` after the range check;
// false (nothing parsed) when no field has that name.
bool set_number_field(const std::string& key, const std::string& text, std::initializer_list<NumberField> fields,
                      const std::string& where);

// A bound on the work of generating one scene, over all its attempts: the number of box-to-box
// distance tests it may make. Counting tests instead of timing keeps generation deterministic;
// parameters that need more (a huge, dense field) get an InputError instead of a hang.
class PlacementBudget {
 public:
  static constexpr long long kDefaultTests = 5'000'000;
  explicit PlacementBudget(long long tests = kDefaultTests) : left_(tests) {}
  // Spends n tests; InputError when the budget is exhausted.
  void spend(std::size_t n);

 private:
  long long left_;
};

// True when `box` keeps at least `gap` from every box in `others`.
bool clear_of(const OrientedBox& box, const std::vector<ObstacleSpec>& others, double gap);
// The same, charging others.size() tests to `budget`.
bool clear_of(const OrientedBox& box, const std::vector<ObstacleSpec>& others, double gap, PlacementBudget& budget);
// An axis-aligned square block of edge `edge` centred at `c`.
ObstacleSpec make_block(const std::string& name, Vec2 c, double edge);
// The box a lateral mover sweeps from its start to where it stops.
OrientedBox swept_box(const ObstacleSpec& mover);

// Puts `statics` then `movers` into s.obstacles, sorted by x (then y) within each group and
// named "<static_prefix>-k" / "<mover_prefix>-k" unless already named, with key paths set.
void assign_obstacles(Scenario& s, std::vector<ObstacleSpec> statics, std::vector<ObstacleSpec> movers);

// The guarantees of every generated scene: a collision-free passage for the robot exists from
// start to goal at the start inside [x0,x1]×[y0,y1], every mover is hidden from the start pose
// (Assumption 1), and validate_scenario passes.
bool scene_is_acceptable(const Scenario& s, double x0, double x1, double y0, double y1);

// A straight-route scene from `start` to `goal` (reference path between them), blocks of edge
// `block`, time limit `time_limit` (0: 2.5 × `length` / v_ref + 10 s), named "<family>-<seed>";
// obstacles still to place.
Scenario route_scene(const std::string& family, std::uint64_t seed, Vec2 start, Vec2 goal, double block,
                     double time_limit, double length);
// Calls place(rng, scene) with attempt k's own random stream (derived from seed and k) until it
// returns true, at most `attempts` times, so the result depends on (parameters, seed) only;
// InputError naming the family, the seed and `hint` when every attempt fails.
Scenario place_with_retries(Scenario scene, int attempts, const std::function<bool(Rng&, Scenario&)>& place,
                            const std::string& hint);

}  // namespace occnav::generator_parts
