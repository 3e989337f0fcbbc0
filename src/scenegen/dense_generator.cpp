#include "occnav/scenegen/dense_generator.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "generator_parts.hpp"
#include "occnav/core/rng.hpp"
#include "occnav/scenegen/generator.hpp"

namespace occnav {

namespace {

using namespace generator_parts;

constexpr int kMaxSceneAttempts = 200;  // whole-scene retries before giving up

// Range of occluder centre x that keeps the pair inside the field.
struct PairRange {
  double lo, hi;
};
PairRange pair_range(const DenseParams& p) {
  const double hb = 0.5 * p.block;
  return {p.field_start + hb, p.field_start + p.field_length - hb - p.behind_max - p.block};
}

// Distance from the route to the inner face of the side walls.
double wall_distance(const DenseParams& p, double lane) {
  const double row = p.row_jitter + p.block;
  return 0.5 * lane + row + (p.outer_rows ? p.outer_offset + row : 0.0) + p.wall_gap;
}

// One row of blocks on `side` (±1) whose near edges stand at least `near` from the route.
void place_row(const DenseParams& p, Rng& rng, double side, double near, std::vector<ObstacleSpec>& statics,
               const std::vector<ObstacleSpec>& movers, const std::vector<OrientedBox>& keep_clear,
               PlacementBudget& budget) {
  const double hb = 0.5 * p.block, x_end = p.field_start + p.field_length;
  double x = p.field_start + rng.uniform(0.0, p.row_gap_max);  // near x-edge of the next block
  while (x + p.block <= x_end) {
    const bool missing = rng.uniform() < p.row_missing;
    const double y = side * (near + rng.uniform(0.0, p.row_jitter) + hb);
    const ObstacleSpec block = make_block("", {x + hb, y}, p.block);
    x += p.block + rng.uniform(p.row_gap_min, p.row_gap_max);
    if (missing) continue;
    if (!clear_of(block.box, statics, p.gap, budget) || !clear_of(block.box, movers, p.gap)) continue;
    if (!std::all_of(keep_clear.begin(), keep_clear.end(),
                     [&](const OrientedBox& sw) { return box_distance(sw, block.box) >= p.gap; }))
      continue;
    statics.push_back(block);
  }
}

bool try_place(const DenseParams& p, Rng& rng, Scenario& s, PlacementBudget& budget) {
  const double hb = 0.5 * p.block;
  const double lane = rng.uniform(p.lane_min, p.lane_max), half_lane = 0.5 * lane;
  const PairRange range = pair_range(p);
  std::vector<ObstacleSpec> statics, movers;
  std::vector<OrientedBox> keep_clear;  // the movers' sweeps

  // Occluder positions: uniform over all placements with consecutive gaps ≥ spacing_min (sorted
  // uniform draws on the slack, then each shifted by k × spacing_min); sides at random.
  const double slack = (range.hi - range.lo) - (p.pairs - 1) * p.spacing_min;
  std::vector<double> xs(static_cast<std::size_t>(p.pairs));
  for (auto& x : xs) x = rng.uniform(0.0, slack);
  std::sort(xs.begin(), xs.end());
  for (int k = 0; k < p.pairs; ++k) {
    const double side = rng.uniform() < 0.5 ? 1.0 : -1.0;
    const double x_o = range.lo + xs[static_cast<std::size_t>(k)] + k * p.spacing_min;
    const double offset = rng.uniform(p.offset_min, p.offset_max);
    const double y = side * (offset + hb);
    const double x_m = x_o + p.block + rng.uniform(p.behind_min, p.behind_max);
    ObstacleSpec occluder = make_block("occluder-" + std::to_string(k + 1), {x_o, y}, p.block);
    ObstacleSpec mover = make_block("mover-" + std::to_string(k + 1), {x_m, y}, p.block);
    // Across the lane: its leading edge goes from `offset` on its side to stop_gap short of the
    // opposite row's inner edge (half_lane on the other side).
    LateralMotion motion;
    motion.trigger_distance = p.trigger;
    motion.velocity = -side * std::min(rng.uniform(p.speed_min, std::nextafter(p.speed_max, 1e300)), p.speed_max);
    motion.travel = offset + half_lane - p.stop_gap;
    mover.motion = motion;
    const OrientedBox swept = swept_box(mover);
    if (!clear_of(occluder.box, statics, p.gap) || !clear_of(swept, statics, p.gap)) return false;
    for (const auto& other : movers)
      if (box_distance(swept_box(other), swept) < p.gap || box_distance(swept_box(other), occluder.box) < p.gap)
        return false;
    keep_clear.push_back(swept);
    statics.push_back(std::move(occluder));
    movers.push_back(std::move(mover));
  }

  // The rows: inner rows at the lane's edges, outer rows beyond them.
  for (const double side : {1.0, -1.0}) {
    place_row(p, rng, side, half_lane, statics, movers, keep_clear, budget);
    if (p.outer_rows)
      place_row(p, rng, side, half_lane + p.row_jitter + p.block + p.outer_offset, statics, movers, keep_clear, budget);
  }
  // The street's side walls, over its whole length.
  const double wall_y = wall_distance(p, lane);
  if (p.walls)
    for (const double side : {1.0, -1.0}) {
      ObstacleSpec wall;
      wall.name = side > 0 ? "wall-left" : "wall-right";
      const double x0 = s.robot.start.p.x - 3.0, x1 = s.robot.goal.x + 3.0;
      wall.box = OrientedBox{{0.5 * (x0 + x1), side * (wall_y + 0.5 * p.wall_thickness)}, {x1 - x0, p.wall_thickness}, 0.0};
      wall.where.file = "<generated>";
      statics.push_back(std::move(wall));
    }
  assign_obstacles(s, std::move(statics), std::move(movers));
  // The passage stays inside the walls (with walls off: inside where they would stand, so it
  // never goes around the field).
  const double band = wall_y;
  const double x0 = s.robot.start.p.x - 1.0, x1 = s.robot.goal.x + 1.0;
  if (!scene_is_acceptable(s, x0, x1, -band, band)) return false;
  // A robot that waits for the movers still gets through once they have stopped.
  return passage_exists(with_movers_stopped(s), x0, x1, -band, band);
}

}  // namespace

Scenario with_movers_stopped(const Scenario& s) {
  Scenario out = s;
  for (auto& o : out.obstacles)
    if (o.motion) {
      o.box.c.y += (o.motion->velocity > 0.0 ? 1.0 : -1.0) * o.motion->travel;
      o.motion.reset();
    }
  return out;
}

void DenseParams::set(const std::string& key, const std::string& text, const std::string& where) {
  if (key == "pairs") {
    pairs = parse_count(key, text, 0, 20, where);
    return;
  }
  if (key == "outer_rows") {
    outer_rows = parse_bool(key, text, where);
    return;
  }
  if (key == "walls") {
    walls = parse_bool(key, text, where);
    return;
  }
  if (set_number_field(key, text, {
      {"field_start", &field_start, 2.0, 200.0}, {"field_length", &field_length, 5.0, 500.0},
      {"goal_clear", &goal_clear, 1.0, 100.0},   {"lane_min", &lane_min, 1.0, 30.0},
      {"lane_max", &lane_max, 1.0, 30.0},        {"row_jitter", &row_jitter, 0.0, 5.0},
      {"row_gap_min", &row_gap_min, 0.0, 20.0},  {"row_gap_max", &row_gap_max, 0.0, 20.0},
      {"row_missing", &row_missing, 0.0, 1.0},   {"outer_offset", &outer_offset, 0.0, 20.0},
      {"wall_gap", &wall_gap, 0.0, 20.0},        {"wall_thickness", &wall_thickness, 0.05, 5.0},
      {"offset_min", &offset_min, 0.3, 10.0},    {"offset_max", &offset_max, 0.3, 10.0},
      {"behind_min", &behind_min, 0.0, 5.0},     {"behind_max", &behind_max, 0.0, 5.0},
      {"spacing_min", &spacing_min, 2.0, 100.0}, {"speed_min", &speed_min, 0.0, 5.0},
      {"speed_max", &speed_max, 0.0, 5.0},       {"trigger", &trigger, 0.0, 20.0},
      {"stop_gap", &stop_gap, 0.0, 5.0},         {"block", &block, 0.2, 5.0},
      {"gap", &gap, 0.0, 5.0},                   {"time_limit", &time_limit, 0.0, 3600.0},
  }, where))
    return;
  throw InputError(where + ": unknown generator parameter '" + key +
                   "' for family dense (known: field_start, field_length, goal_clear, lane_min, lane_max, row_jitter, "
                   "row_gap_min, row_gap_max, row_missing, outer_rows, outer_offset, walls, wall_gap, wall_thickness, pairs, offset_min, offset_max, "
                   "behind_min, behind_max, spacing_min, speed_min, speed_max, trigger, stop_gap, block, gap, "
                   "time_limit)");
}

void DenseParams::validate(const std::string& where) const {
  auto pair_fail = [&](const char* a, double va, const char* b, double vb) {
    throw InputError(where + ": generator parameters: " + a + " " + fmt(va) + " exceeds " + b + " " + fmt(vb));
  };
  if (lane_min > lane_max) pair_fail("lane_min", lane_min, "lane_max", lane_max);
  if (row_gap_min > row_gap_max) pair_fail("row_gap_min", row_gap_min, "row_gap_max", row_gap_max);
  if (offset_min > offset_max) pair_fail("offset_min", offset_min, "offset_max", offset_max);
  if (behind_min > behind_max) pair_fail("behind_min", behind_min, "behind_max", behind_max);
  if (speed_min > speed_max) pair_fail("speed_min", speed_min, "speed_max", speed_max);
  if (pairs > 0 && speed_max <= 0.0) throw InputError(where + ": generator parameters: movers need speed_max > 0");
  // The occluders jut into the lane, and a mover stops inside it.
  if (pairs > 0 && offset_max >= 0.5 * lane_min)
    pair_fail("offset_max", offset_max, "half of lane_min", 0.5 * lane_min);
  if (pairs > 0 && stop_gap >= 0.5 * lane_min) pair_fail("stop_gap", stop_gap, "half of lane_min", 0.5 * lane_min);
  const PairRange r = pair_range(*this);
  if (pairs > 0 && r.hi - r.lo < (pairs - 1) * spacing_min)
    throw InputError(where + ": generator parameters: field_length " + fmt(field_length) + " m has no room for " +
                     std::to_string(pairs) + " pairs " + fmt(spacing_min) + " m apart");
}

Scenario generate_dense(const DenseParams& params, std::uint64_t seed) {
  params.validate();
  PlacementBudget budget;
  const double length = params.route_length();
  return place_with_retries(
      route_scene("dense", seed, {0.0, 0.0}, {length, 0.0}, params.block, params.time_limit, length),
      kMaxSceneAttempts, [&](Rng& rng, Scenario& s) { return try_place(params, rng, s, budget); },
      "fewer pairs, a longer field, or a wider lane");
}

}  // namespace occnav
