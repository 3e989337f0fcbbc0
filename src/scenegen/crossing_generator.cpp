#include "occnav/scenegen/crossing_generator.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "generator_parts.hpp"
#include "occnav/core/rng.hpp"

namespace occnav {

namespace {

using namespace generator_parts;

constexpr int kMaxSceneAttempts = 200;   // whole-scene retries before giving up
constexpr int kMaxBlockAttempts = 60;    // placement tries per extra block

// Range of occluder centre x that leaves room for its mover before goal_clear.
struct PairRange {
  double lo, hi;
};
PairRange pair_range(const CrossingParams& p) {
  const double hb = 0.5 * p.block;
  return {p.start_clear + hb, p.length - p.goal_clear - hb - p.behind_max - p.block};
}

bool try_place(const CrossingParams& p, Rng& rng, Scenario& s, PlacementBudget& budget) {
  const double hb = 0.5 * p.block, half_w = 0.5 * p.width;
  const PairRange range = pair_range(p);
  std::vector<ObstacleSpec> statics, movers;
  std::vector<OrientedBox> keep_clear;  // mover sweeps and the open windows opposite occluders

  // Occluder positions: uniform over all placements with consecutive gaps ≥ spacing_min (sorted
  // uniform draws on the slack, then each shifted by k × spacing_min).
  const double slack = (range.hi - range.lo) - (p.pairs - 1) * p.spacing_min;
  std::vector<double> xs(static_cast<std::size_t>(p.pairs));
  for (auto& x : xs) x = rng.uniform(0.0, slack);
  std::sort(xs.begin(), xs.end());
  double side = rng.uniform() < 0.5 ? 1.0 : -1.0;
  for (int k = 0; k < p.pairs; ++k) {
    if (k > 0) side = p.alternate ? -side : (rng.uniform() < 0.5 ? 1.0 : -1.0);
    const double x_o = range.lo + xs[static_cast<std::size_t>(k)] + k * p.spacing_min;
    const double y = side * (rng.uniform(p.offset_min, p.offset_max) + hb);
    const double x_m = x_o + p.block + rng.uniform(p.behind_min, p.behind_max);
    ObstacleSpec occluder = make_block("occluder-" + std::to_string(k + 1), {x_o, y}, p.block);
    ObstacleSpec mover = make_block("mover-" + std::to_string(k + 1), {x_m, y}, p.block);
    // It crosses the route to the mirror position and stops there.
    LateralMotion motion;
    motion.trigger_distance = p.trigger;
    motion.velocity = -side * std::min(rng.uniform(p.speed_min, std::nextafter(p.speed_max, 1e300)), p.speed_max);
    motion.travel = 2.0 * std::abs(y);
    mover.motion = motion;
    const OrientedBox swept = swept_box(mover);
    if (!clear_of(occluder.box, statics, p.gap) || !clear_of(swept, statics, p.gap)) return false;
    for (const auto& other : movers)
      if (box_distance(swept_box(other), swept) < p.gap || box_distance(swept_box(other), occluder.box) < p.gap)
        return false;
    // The open window on the other side of the route.
    const double x_from = x_o - hb - p.open_margin, x_to = x_m + hb + p.open_margin;
    keep_clear.push_back(swept);
    keep_clear.push_back(OrientedBox{{0.5 * (x_from + x_to), -side * 0.5 * p.open_width}, {x_to - x_from, p.open_width}, 0.0});
    statics.push_back(std::move(occluder));
    movers.push_back(std::move(mover));
  }

  // Other static blocks beyond `clearance` on either side, up to the requested density; a block
  // that finds no room after its tries is left out (the density is an upper bound).
  const double y_lo = p.clearance + hb, y_hi = half_w - hb;
  if (y_hi >= y_lo && p.density > 0.0) {
    const double x_lo = p.start_clear + hb, x_hi = p.length - hb;
    const double band_area = 2.0 * (half_w - p.clearance) * (p.length - p.start_clear);
    const int wanted = static_cast<int>(std::lround(p.density * band_area / (p.block * p.block)));
    for (int b = 0; b < wanted; ++b)
      for (int k = 0; k < kMaxBlockAttempts; ++k) {
        const double sign = rng.uniform() < 0.5 ? 1.0 : -1.0;
        ObstacleSpec block = make_block("", {rng.uniform(x_lo, x_hi), sign * rng.uniform(y_lo, y_hi)}, p.block);
        if (!clear_of(block.box, statics, p.gap, budget) || !clear_of(block.box, movers, p.gap)) continue;
        if (!std::all_of(keep_clear.begin(), keep_clear.end(),
                         [&](const OrientedBox& sw) { return box_distance(sw, block.box) >= p.gap; }))
          continue;
        statics.push_back(std::move(block));
        break;
      }
  }
  assign_obstacles(s, std::move(statics), std::move(movers));
  return scene_is_acceptable(s, s.robot.start.p.x - 1.0, s.robot.goal.x + 1.0, -half_w, half_w);
}

}  // namespace

void CrossingParams::set(const std::string& key, const std::string& text, const std::string& where) {
  if (key == "pairs") {
    pairs = parse_count(key, text, 0, 20, where);
    return;
  }
  if (key == "alternate") {
    alternate = parse_bool(key, text, where);
    return;
  }
  if (set_number_field(key, text, {
      {"length", &length, 15.0, 500.0},        {"width", &width, 6.0, 100.0},
      {"offset_min", &offset_min, 0.3, 5.0},   {"offset_max", &offset_max, 0.3, 5.0},
      {"behind_min", &behind_min, 0.0, 5.0},   {"behind_max", &behind_max, 0.0, 5.0},
      {"spacing_min", &spacing_min, 3.0, 100.0}, {"speed_min", &speed_min, 0.0, 5.0},
      {"speed_max", &speed_max, 0.0, 5.0},     {"trigger", &trigger, 0.0, 20.0},
      {"block", &block, 0.2, 5.0},             {"clearance", &clearance, 1.0, 50.0},
      {"open_width", &open_width, 0.0, 50.0},  {"open_margin", &open_margin, 0.0, 50.0},
      {"density", &density, 0.0, 0.5},         {"gap", &gap, 0.0, 5.0},
      {"start_clear", &start_clear, 2.0, 100.0}, {"goal_clear", &goal_clear, 1.0, 100.0},
      {"time_limit", &time_limit, 0.0, 3600.0},
  }, where))
    return;
  throw InputError(where + ": unknown generator parameter '" + key +
                   "' for family crossing (known: length, width, pairs, alternate, offset_min, offset_max, "
                   "behind_min, behind_max, spacing_min, speed_min, speed_max, trigger, block, clearance, open_width, "
                   "open_margin, density, "
                   "gap, start_clear, goal_clear, time_limit)");
}

void CrossingParams::validate(const std::string& where) const {
  auto pair_fail = [&](const char* a, double va, const char* b, double vb) {
    throw InputError(where + ": generator parameters: " + a + " " + fmt(va) + " exceeds " + b + " " + fmt(vb));
  };
  if (offset_min > offset_max) pair_fail("offset_min", offset_min, "offset_max", offset_max);
  if (behind_min > behind_max) pair_fail("behind_min", behind_min, "behind_max", behind_max);
  if (speed_min > speed_max) pair_fail("speed_min", speed_min, "speed_max", speed_max);
  if (pairs > 0 && speed_max <= 0.0) throw InputError(where + ": generator parameters: movers need speed_max > 0");
  if (offset_max + block > 0.5 * width)
    throw InputError(where + ": generator parameters: width " + fmt(width) + " m has no room for an occluder at offset " +
                     fmt(offset_max) + " m");
  const PairRange r = pair_range(*this);
  if (pairs > 0 && r.hi - r.lo < (pairs - 1) * spacing_min)
    throw InputError(where + ": generator parameters: length " + fmt(length) + " m has no room for " +
                     std::to_string(pairs) + " pairs " + fmt(spacing_min) + " m apart after start_clear " +
                     fmt(start_clear) + " m and before goal_clear " + fmt(goal_clear) + " m");
}

Scenario generate_crossing(const CrossingParams& params, std::uint64_t seed) {
  params.validate();
  PlacementBudget budget;
  return place_with_retries(
      route_scene("crossing", seed, {0.0, 0.0}, {params.length, 0.0}, params.block, params.time_limit, params.length),
      kMaxSceneAttempts,
      [&](Rng& rng, Scenario& s) { return try_place(params, rng, s, budget); }, "fewer pairs, a longer route, or occluders closer to the route");
}

}  // namespace occnav
