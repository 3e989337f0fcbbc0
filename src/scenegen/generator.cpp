#include "occnav/scenegen/generator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <limits>

#include "occnav/core/rng.hpp"
#include "occnav/scenario/loader.hpp"
#include "generator_parts.hpp"

namespace occnav {

namespace {

using namespace generator_parts;

constexpr int kMaxSceneAttempts = 400;   // whole-scene retries before giving up
constexpr int kMaxBlockAttempts = 60;    // placement tries per block

// One placement attempt; false when this attempt's random draws do not give a valid scene.
bool try_place(const CorridorParams& p, Rng& rng, Scenario& s, PlacementBudget& budget) {
  const double half_w = 0.5 * p.width;
  const double hb = 0.5 * p.block;
  const double x_lo = s.robot.start.p.x + p.start_clear + hb;
  const double x_hi = s.robot.goal.x - p.goal_clear - hb;
  const double y_lim = half_w - hb;          // block centres stay inside the corridor
  if (x_hi <= x_lo || y_lim < 0.0) return false;
  std::vector<ObstacleSpec> statics, movers;

  // Movers first, each with an occluder on the sight line from the start: the ray from the start
  // to the mover's centre then meets the occluder first (Assumption 1: hidden).
  const double y_m_lo = std::min(hb + s.robot.width, y_lim);
  const double y_m_hi = std::max(y_m_lo, std::min(y_lim, hb + p.trigger - 0.1));  // the robot on the route triggers it
  for (int m = 0; m < p.movers; ++m) {
    bool placed = false;
    for (int k = 0; k < kMaxBlockAttempts && !placed; ++k) {
      const double side = rng.uniform() < 0.5 ? 1.0 : -1.0;
      const Vec2 c_m{rng.uniform(x_lo + 2.0 * p.block, x_hi), side * rng.uniform(y_m_lo, y_m_hi)};
      const Vec2 ray = c_m - s.robot.start.p;
      const double back = rng.uniform(1.3 * p.block + p.gap, 2.0 * p.block + p.gap);
      if (norm(ray) <= back + p.start_clear) continue;
      const Vec2 c_o = c_m - ray * (back / norm(ray));
      if (c_o.x < x_lo || std::abs(c_o.y) > y_lim) continue;
      ObstacleSpec occluder = make_block("", c_o, p.block);
      ObstacleSpec mover = make_block("", c_m, p.block);
      if (box_distance(occluder.box, mover.box) < p.gap) continue;
      if (!clear_of(occluder.box, statics, p.gap) || !clear_of(occluder.box, movers, p.gap)) continue;
      if (!clear_of(mover.box, statics, p.gap) || !clear_of(mover.box, movers, p.gap)) continue;
      // The mover crosses the route and stops beyond it on the other side.
      LateralMotion motion;
      motion.trigger_distance = p.trigger;
      const double speed = rng.uniform(p.speed_min, std::nextafter(p.speed_max, 1e300));
      motion.velocity = -side * std::min(speed, p.speed_max);
      motion.travel = std::abs(c_m.y) + p.block + 0.5;
      // Its swept box must stay clear of every block placed so far (and inside the corridor).
      const double y_end = c_m.y - side * motion.travel;
      if (std::abs(y_end) > y_lim) motion.travel = std::abs(c_m.y) + y_lim;
      mover.motion = motion;
      const OrientedBox swept = swept_box(mover);
      if (!clear_of(swept, statics, p.gap) || box_distance(swept, occluder.box) < p.gap) continue;
      bool swept_clear = true;
      for (const auto& other : movers) {
        const OrientedBox os = swept_box(other);
        if (box_distance(os, swept) < p.gap || box_distance(os, occluder.box) < p.gap) swept_clear = false;
      }
      if (!swept_clear) continue;
      statics.push_back(occluder);
      movers.push_back(mover);
      placed = true;
    }
    if (!placed) return false;
  }

  // Further static blocks, uniformly in the obstacle zone, up to the requested density; a block
  // that finds no room after its tries is left out (the density is an upper bound).
  const double zone_area = (x_hi - x_lo + p.block) * p.width;
  const int wanted = static_cast<int>(std::lround(p.density * zone_area / (p.block * p.block)));
  std::vector<OrientedBox> mover_sweeps;
  for (const auto& m : movers) mover_sweeps.push_back(swept_box(m));
  for (int b = static_cast<int>(statics.size()); b < wanted; ++b) {
    for (int k = 0; k < kMaxBlockAttempts; ++k) {
      const Vec2 c{rng.uniform(x_lo, x_hi), rng.uniform(-y_lim, y_lim)};
      ObstacleSpec block = make_block("", c, p.block);
      if (!clear_of(block.box, statics, p.gap, budget) || !clear_of(block.box, movers, p.gap)) continue;
      bool ok = true;
      for (const auto& sw : mover_sweeps) ok = ok && box_distance(sw, block.box) >= p.gap;
      if (!ok) continue;
      statics.push_back(block);
      break;
    }
  }

  // Blocks by x, then movers by x.
  assign_obstacles(s, std::move(statics), std::move(movers));
  if (p.walls) {
    for (double side : {1.0, -1.0}) {
      ObstacleSpec wall;
      wall.name = side > 0 ? "wall-left" : "wall-right";
      wall.box = OrientedBox{{0.5 * p.length, side * (half_w + 0.1)}, {p.length, 0.2}, 0.0};
      wall.where.file = "<generated>";
      wall.where.key_path = "obstacles[" + std::to_string(s.obstacles.size()) + "]";
      s.obstacles.push_back(wall);
    }
  }

  // The guarantees: a passage at the start, every mover hidden from the start pose, valid.
  return scene_is_acceptable(s, 0.0, p.length, -half_w, half_w);
}

}  // namespace

void CorridorParams::set(const std::string& key, const std::string& text, const std::string& where) {
  if (key == "walls") {
    walls = parse_bool(key, text, where);
    return;
  }
  if (key == "movers") {
    movers = parse_count(key, text, 0, 50, where);
    return;
  }
  const double v = parse_number(key, text, where);
  if (key == "length") { check_range(key, v, 10.0, 500.0, where); length = v; }
  else if (key == "width") { check_range(key, v, 3.0, 50.0, where); width = v; }
  else if (key == "density") { check_range(key, v, 0.0, 0.6, where); density = v; }
  else if (key == "speed_min") { check_range(key, v, 0.0, 5.0, where); speed_min = v; }
  else if (key == "speed_max") { check_range(key, v, 0.0, 5.0, where); speed_max = v; }
  else if (key == "trigger") { check_range(key, v, 0.0, 20.0, where); trigger = v; }
  else if (key == "block") { check_range(key, v, 0.2, 5.0, where); block = v; }
  else if (key == "start_clear") { check_range(key, v, 1.0, 100.0, where); start_clear = v; }
  else if (key == "goal_clear") { check_range(key, v, 1.0, 100.0, where); goal_clear = v; }
  else if (key == "gap") { check_range(key, v, 0.0, 5.0, where); gap = v; }
  else if (key == "time_limit") { check_range(key, v, 0.0, 3600.0, where); time_limit = v; }
  else
    throw InputError(where + ": unknown generator parameter '" + key +
                     "' (known: length, width, density, movers, speed_min, speed_max, trigger, block, "
                     "start_clear, goal_clear, gap, time_limit, walls)");
}

void CorridorParams::validate(const std::string& where) const {
  if (speed_min > speed_max)
    throw InputError(where + ": generator parameters: speed_min " + fmt(speed_min) + " exceeds speed_max " +
                     fmt(speed_max));
  if (movers > 0 && speed_max <= 0.0)
    throw InputError(where + ": generator parameters: movers need speed_max > 0");
  if (start_clear + goal_clear + 4.0 * block > length - 2.0)
    throw InputError(where + ": generator parameters: length " + fmt(length) +
                     " m leaves no obstacle zone after start_clear and goal_clear");
  if (width < 2.0 * block)
    throw InputError(where + ": generator parameters: width " + fmt(width) + " m is less than two blocks");
}

Scenario generate_corridor(const CorridorParams& params, std::uint64_t seed) {
  params.validate();
  PlacementBudget budget;
  return place_with_retries(
      route_scene("corridor", seed, {1.0, 0.0}, {params.length - 1.0, 0.0}, params.block, params.time_limit, params.length),
      kMaxSceneAttempts,
      [&](Rng& rng, Scenario& s) { return try_place(params, rng, s, budget); }, "lower density or movers, or widen the corridor");
}

double segment_box_entry(Vec2 a, Vec2 b, const OrientedBox& box) {
  double t0 = 0.0, t1 = 0.0;
  if (!line_box_interval(a, b - a, box, t0, t1)) return -1.0;
  t0 = std::max(t0, 0.0);
  return t0 <= std::min(t1, 1.0) ? t0 : -1.0;
}

bool occluded_from(const Scenario& s, const Pose& pose, int i) {
  const Vec2 target = s.obstacles[static_cast<std::size_t>(i)].box.c;
  const double own = segment_box_entry(pose.p, target, s.obstacles[static_cast<std::size_t>(i)].box);
  for (std::size_t j = 0; j < s.obstacles.size(); ++j) {
    if (static_cast<int>(j) == i) continue;
    const double f = segment_box_entry(pose.p, target, s.obstacles[j].box);
    if (f >= 0.0 && f <= own) return true;
  }
  return false;
}

bool passage_exists(const Scenario& s, double x0, double x1, double y0, double y1, double resolution) {
  const double inflate = 0.5 * s.robot.width;
  const int nx = static_cast<int>(std::ceil((x1 - x0) / resolution));
  const int ny = static_cast<int>(std::ceil((y1 - y0) / resolution));
  if (nx <= 0 || ny <= 0 || static_cast<long long>(nx) * ny > 50'000'000LL)
    throw InputError("passage check: grid of " + std::to_string(nx) + " x " + std::to_string(ny) +
                     " cells is empty or too large");
  auto centre = [&](int ix, int iy) { return Vec2{x0 + (ix + 0.5) * resolution, y0 + (iy + 0.5) * resolution}; };
  // Occupancy: obstacles and the corridor's edges, inflated by the robot's half-width.
  // Each obstacle marks only the cells of its bounding box grown by `inflate`: a cell centre
  // outside that box is farther than `inflate` from the obstacle, so the result is the same as
  // testing every cell against every obstacle, at a cost linear in cells plus obstacle areas.
  std::vector<char> blocked(static_cast<std::size_t>(nx) * ny, 0);
  for (int ix = 0; ix < nx; ++ix)
    for (int iy = 0; iy < ny; ++iy) {
      const Vec2 c = centre(ix, iy);
      blocked[static_cast<std::size_t>(ix) * ny + iy] = c.y - y0 < inflate || y1 - c.y < inflate;
    }
  for (const auto& o : s.obstacles) {
    const Vec2 h = o.box.half();
    const double ex = std::abs(std::cos(o.box.yaw)) * h.x + std::abs(std::sin(o.box.yaw)) * h.y + inflate;
    const double ey = std::abs(std::sin(o.box.yaw)) * h.x + std::abs(std::cos(o.box.yaw)) * h.y + inflate;
    if (!std::isfinite(ex) || !std::isfinite(ey) || !std::isfinite(o.box.c.x) || !std::isfinite(o.box.c.y)) continue;
    // Cell index of a coordinate, clamped in floating point before the conversion.
    auto cell = [&](double v, double origin, int n) {
      return static_cast<int>(std::clamp(std::floor((v - origin) / resolution), -1.0, static_cast<double>(n)));
    };
    const int ix0 = std::max(0, cell(o.box.c.x - ex, x0, nx)), ix1 = std::min(nx - 1, cell(o.box.c.x + ex, x0, nx));
    const int iy0 = std::max(0, cell(o.box.c.y - ey, y0, ny)), iy1 = std::min(ny - 1, cell(o.box.c.y + ey, y0, ny));
    for (int ix = ix0; ix <= ix1; ++ix)
      for (int iy = iy0; iy <= iy1; ++iy) {
        char& b = blocked[static_cast<std::size_t>(ix) * ny + iy];
        if (!b && o.box.distance_to(centre(ix, iy)) < inflate) b = 1;
      }
  }
  auto cell_of = [&](Vec2 p, int& ix, int& iy) {
    ix = static_cast<int>(std::floor((p.x - x0) / resolution));
    iy = static_cast<int>(std::floor((p.y - y0) / resolution));
    return ix >= 0 && ix < nx && iy >= 0 && iy < ny;
  };
  int sx, sy, gx, gy;
  if (!cell_of(s.robot.start.p, sx, sy) || !cell_of(s.robot.goal, gx, gy)) return false;
  if (blocked[static_cast<std::size_t>(sx) * ny + sy] || blocked[static_cast<std::size_t>(gx) * ny + gy]) return false;
  // Breadth-first search, 4-connected.
  std::vector<char> seen(blocked.size(), 0);
  std::deque<std::pair<int, int>> queue{{sx, sy}};
  seen[static_cast<std::size_t>(sx) * ny + sy] = 1;
  const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
  while (!queue.empty()) {
    const auto [cx, cy] = queue.front();
    queue.pop_front();
    if (cx == gx && cy == gy) return true;
    for (int k = 0; k < 4; ++k) {
      const int ax = cx + dx[k], ay = cy + dy[k];
      if (ax < 0 || ax >= nx || ay < 0 || ay >= ny) continue;
      const std::size_t idx = static_cast<std::size_t>(ax) * ny + ay;
      if (blocked[idx] || seen[idx]) continue;
      seen[idx] = 1;
      queue.emplace_back(ax, ay);
    }
  }
  return false;
}

}  // namespace occnav
