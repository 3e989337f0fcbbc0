// Seen space and blind hiding points; see seen_space.hpp.
#include "occnav/planning/seen_space.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "occnav/planning/hiding_room.hpp"

namespace occnav {
namespace {

constexpr std::int32_t kNoCell = std::numeric_limits<std::int32_t>::min();

inline std::int32_t wrap_index(std::int32_t i, int n) {
  if ((n & (n - 1)) == 0) return i & (n - 1);  // a power of two: the mask is the modulo (also below 0)
  const std::int32_t m = i % n;
  return m < 0 ? m + n : m;
}

bool full_view(double fov) { return fov >= 2.0 * kPi - 1e-9; }

}  // namespace

SeenSpace::SeenSpace(SeenSpaceParams p) : params_(p) {
  params_.cell = std::max(params_.cell, 0.05);
  params_.window = std::max(params_.window, 8);
  inv_cell_ = 1.0 / params_.cell;  // exact for a power-of-two cell such as the default 0.5 m
}

void SeenSpace::clear() {
  // The grid is allocated by the first update() (a planner with blind points off never needs it).
  if (!cells_.empty()) std::fill(cells_.begin(), cells_.end(), Cell{kNoCell, kNoCell, kUnknown});
  seen_count_ = 0;
  looked_ = false;
}

inline std::int32_t SeenSpace::index_of(double x) const {
  // Clamped so that no coordinate converts out of range (the cells there alias, harmlessly);
  // floor by truncation and a correction (the same value as std::floor, without the call).
  const double q = std::clamp(x * inv_cell_, -1e9, 1e9);
  const auto t = static_cast<std::int32_t>(q);
  return static_cast<double>(t) > q ? t - 1 : t;
}

inline const SeenSpace::Cell& SeenSpace::slot(std::int32_t ix, std::int32_t iy) const {
  const int n = params_.window;
  return cells_[static_cast<std::size_t>(wrap_index(iy, n)) * static_cast<std::size_t>(n) +
                static_cast<std::size_t>(wrap_index(ix, n))];
}

inline SeenSpace::Cell& SeenSpace::slot(std::int32_t ix, std::int32_t iy) {
  return const_cast<Cell&>(static_cast<const SeenSpace&>(*this).slot(ix, iy));
}

std::uint8_t SeenSpace::state(std::int32_t ix, std::int32_t iy) const {
  if (cells_.empty()) return kUnknown;
  const Cell& c = slot(ix, iy);
  return c.ix == ix && c.iy == iy ? c.state : kUnknown;
}

bool SeenSpace::seen_cell(std::int32_t ix, std::int32_t iy) const { return state(ix, iy) == kSeen; }

inline void SeenSpace::mark(std::int32_t ix, std::int32_t iy, std::uint8_t st) {
  Cell& c = slot(ix, iy);
  if (c.ix != ix || c.iy != iy) {
    if (c.state == kSeen) --seen_count_;  // the old cell leaves the window
    c = Cell{ix, iy, kUnknown};
  }
  if (st <= c.state) return;
  if (st == kSeen) ++seen_count_;
  c.state = st;
}

bool SeenSpace::seen(Vec2 p) const { return seen_cell(index_of(p.x), index_of(p.y)); }

void SeenSpace::update(const Observation& obs) {
  const double range = obs.sensor.range;
  const double fov = std::min(obs.sensor.fov, 2.0 * kPi);
  if (full_view(fov) || !(range > 0.0) || !(fov > 0.0) || !std::isfinite(obs.pose.p.x) || !std::isfinite(obs.pose.p.y)) return;
  if (cells_.empty())
    cells_.assign(static_cast<std::size_t>(params_.window) * static_cast<std::size_t>(params_.window),
                  Cell{kNoCell, kNoCell, kUnknown});
  const Vec2 p = obs.pose.p;
  // Obstacles that can stop a ray within range.
  near_.clear();
  for (int k = 0; k < static_cast<int>(obs.obstacles.size()); ++k) {
    const VisibleObstacle& o = obs.obstacles[static_cast<std::size_t>(k)];
    if (distance(o.bound.c, p) <= range + o.bound.r) near_.push_back(k);
  }
  // Rays no farther apart than half a cell at the range; the window bounds the range marched.
  const double step = 0.5 * params_.cell;
  const double reach = std::min(range, 0.5 * params_.window * params_.cell - params_.cell);
  // The first update looks all around (the robot has stood at its start).
  const bool look_around = !looked_;
  looked_ = true;
  const double span = look_around ? 2.0 * kPi : fov;
  const int n_rays = std::max(2, static_cast<int>(std::ceil(span * reach / step)) + 1);
  for (int b = 0; b < n_rays; ++b) {
    const double phi = look_around ? obs.pose.theta + span * b / n_rays
                                   : obs.pose.theta - 0.5 * fov + fov * b / (n_rays - 1);
    const Vec2 d{std::cos(phi), std::sin(phi)};
    double depth = reach;
    for (int k : near_) {
      const VisibleObstacle& o = obs.obstacles[static_cast<std::size_t>(k)];
      // A ray that misses the bounding circle, or meets it only past `depth`, leaves depth as it is.
      const Vec2 w = o.bound.c - p;
      const double along = dot(w, d);
      if (along < -o.bound.r || along - o.bound.r > depth || std::abs(cross(d, w)) > o.bound.r) continue;
      depth = ray_obstacle_entry(p, d, o, 0.0, depth);
    }
    // Seen up to the first obstacle where the ray passes within a quarter cell of the cell's
    // centre (so a seen cell's centre is, to that tolerance, visible); in the obstacle's shadow
    // from there to the range.
    for (double s = 0.0; s <= reach; s += step) {
      const Vec2 q = p + d * s;
      const std::int32_t ix = index_of(q.x), iy = index_of(q.y);
      if (s > depth) {
        mark(ix, iy, kShadowed);
        continue;
      }
      const Vec2 w = Vec2{(ix + 0.5) * params_.cell, (iy + 0.5) * params_.cell} - p;
      if (std::abs(cross(d, w)) <= 0.25 * params_.cell && dot(w, d) <= depth) mark(ix, iy, kSeen);
    }
  }
}

namespace {

// Nearest first; ties by key (deterministic).
bool nearer(const BlindPoint& a, const BlindPoint& b) {
  if (a.distance != b.distance) return a.distance < b.distance;
  return a.key < b.key;
}

// A point at `rel` from the robot (`dist` = ‖rel‖) that a blind point may be at: within `reach`,
// not behind the robot's centre, and out of view (outside the view cone or beyond the range).
bool blind_spot(const Observation& obs, Vec2 heading, Vec2 rel, double dist, double fov, double reach) {
  if (dist > reach || dot(rel, heading) < 0.0) return false;
  const double bearing = std::abs(wrap_angle(std::atan2(rel.y, rel.x) - obs.pose.theta));
  return bearing > 0.5 * fov || dist > obs.sensor.range;
}

}  // namespace

void SeenSpace::blind_points(const Observation& obs, std::vector<BlindPoint>& out) const {
  out.clear();
  const double fov = std::min(obs.sensor.fov, 2.0 * kPi);
  if ((params_.points <= 0 && params_.remembered_points <= 0) || full_view(fov) || !std::isfinite(obs.pose.p.x) ||
      !std::isfinite(obs.pose.p.y))
    return;
  const Vec2 heading{std::cos(obs.pose.theta), std::sin(obs.pose.theta)};
  const double reach = std::min(params_.reach, 0.5 * params_.window * params_.cell - params_.cell);
  if (params_.points > 0) frontier_points(obs, heading, fov, reach, out);
  // Remembered obstacles of a mover's size out of view: any may start to move unseen.
  const std::size_t first = out.size();
  const double r_h = 0.5 * norm(obs.default_obstacle_size);
  const double side = kMoverSideSlack * std::max(obs.default_obstacle_size.x, obs.default_obstacle_size.y);
  for (const VisibleObstacle& o : obs.obstacles) {
    if (!o.remembered || o.bound.r > 2.0 * r_h) continue;
    if (params_.mover_sides && std::max(o.box.size.x, o.box.size.y) > side) continue;  // a board or wall piece
    const Vec2 rel = o.bound.c - obs.pose.p;
    const double dist = norm(rel);
    if (blind_spot(obs, heading, rel, dist, fov, reach)) out.push_back({o.bound.c, dist, kRememberedKey + o.id, o.bound.r});
  }
  std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end(), nearer);
  if (static_cast<int>(out.size() - first) > params_.remembered_points)
    out.resize(first + static_cast<std::size_t>(std::max(0, params_.remembered_points)));
}

void SeenSpace::frontier_points(const Observation& obs, Vec2 heading, double fov, double reach,
                                std::vector<BlindPoint>& out) const {
  const Vec2 p = obs.pose.p;
  const double r_in = 0.5 * std::min(obs.default_obstacle_size.x, obs.default_obstacle_size.y);
  const std::int32_t ix0 = index_of(p.x - reach), ix1 = index_of(p.x + reach);
  const std::int32_t iy0 = index_of(p.y - reach), iy1 = index_of(p.y + reach);
  candidates_.clear();
  for (std::int32_t iy = iy0; iy <= iy1; ++iy)
    for (std::int32_t ix = ix0; ix <= ix1; ++ix) {
      if (state(ix, iy) != kShadowed) continue;  // seen, or never even hidden from view
      // The frontier: a never-seen cell beside a seen one.
      if (!seen_cell(ix - 1, iy) && !seen_cell(ix + 1, iy) && !seen_cell(ix, iy - 1) && !seen_cell(ix, iy + 1)) continue;
      const Vec2 c{(ix + 0.5) * params_.cell, (iy + 0.5) * params_.cell};
      const double dist = norm(c - p);
      // In view, a frontier cell is a shadow or the range edge: the shadow regions' business.
      if (!blind_spot(obs, heading, c - p, dist, fov, reach)) continue;
      const std::int64_t key = (static_cast<std::int64_t>(ix & 0xFFF) << 12) | static_cast<std::int64_t>(iy & 0xFFF);
      candidates_.push_back({c, dist, key});
    }
  std::sort(candidates_.begin(), candidates_.end(), nearer);
  const double separation = 2.0 * r_in;
  for (const BlindPoint& cand : candidates_) {
    bool apart = true;
    for (const BlindPoint& q : out) apart = apart && distance(q.p, cand.p) >= separation;
    if (!apart) continue;
    // Room for a hidden obstacle, and an occluder close enough to hide behind.
    const double clearance = hiding_clearance(obs.obstacles, cand.p);
    if (clearance < r_in || clearance > r_in + params_.hide_distance * 2.0 * r_in) continue;
    out.push_back(cand);
    if (static_cast<int>(out.size()) >= params_.points) break;
  }
}

}  // namespace occnav
