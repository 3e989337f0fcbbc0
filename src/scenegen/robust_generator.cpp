#include "occnav/scenegen/robust_generator.hpp"

#include <algorithm>
#include <cmath>

#include "generator_parts.hpp"
#include "occnav/core/rng.hpp"
#include "occnav/scenario/loader.hpp"
#include "occnav/scenegen/generator.hpp"

namespace occnav {

namespace {

using namespace generator_parts;

constexpr int kMaxSceneAttempts = 300;  // whole-scene retries before giving up
constexpr int kMaxTries = 60;           // placement tries per obstacle
constexpr double kDeg = kPi / 180.0;

// Arc-length parametrisation of a polyline: point, tangent and left normal at arc length s, and
// boxes placed in the path frame (s along, d to the left).
class PathFrame {
 public:
  explicit PathFrame(std::vector<Vec2> pts) : pts_(std::move(pts)) {
    cum_.push_back(0.0);
    for (std::size_t i = 1; i < pts_.size(); ++i) cum_.push_back(cum_.back() + distance(pts_[i - 1], pts_[i]));
  }
  double length() const { return cum_.back(); }
  Vec2 point(double s) const {
    const std::size_t i = segment(s);
    const double f = (std::clamp(s, 0.0, length()) - cum_[i]) / (cum_[i + 1] - cum_[i]);
    return pts_[i] + (pts_[i + 1] - pts_[i]) * f;
  }
  double heading(double s) const {
    const std::size_t i = segment(s);
    const Vec2 d = pts_[i + 1] - pts_[i];
    return std::atan2(d.y, d.x);
  }
  Vec2 at(double s, double d) const { return point(s) + rotate(Vec2{0.0, d}, heading(s)); }
  OrientedBox box(double s, double d, Vec2 size, double extra_yaw = 0.0) const {
    return OrientedBox{at(s, d), size, wrap_angle(heading(s) + extra_yaw)};
  }
  const std::vector<Vec2>& points() const { return pts_; }

 private:
  std::size_t segment(double s) const {
    std::size_t i = 0;
    while (i + 2 < pts_.size() && cum_[i + 1] < s) ++i;
    return i;
  }
  std::vector<Vec2> pts_;
  std::vector<double> cum_;
};

// One scene under construction, in the frame it is built in (start at the origin heading +x).
struct Build {
  Build(Scenario& scene, Rng& r, const RobustParams& params, PlacementBudget& b)
      : s(scene), rng(r), p(params), budget(b) {}
  Scenario& s;
  Rng& rng;
  const RobustParams& p;
  PlacementBudget& budget;
  std::vector<ObstacleSpec> statics, movers;
  std::vector<OrientedBox> keep_clear;  // mover sweeps, the start and goal surroundings
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;  // passage-check bounds

  double u(double lo, double hi) { return rng.uniform(lo, hi); }
  int count(int lo, int hi) { return lo + static_cast<int>(rng.below(static_cast<std::uint64_t>(hi - lo + 1))); }
  double sign() { return rng.uniform() < 0.5 ? 1.0 : -1.0; }

  bool free(const OrientedBox& b, double gap) {
    if (!clear_of(b, statics, gap, budget) || !clear_of(b, movers, gap)) return false;
    return std::all_of(keep_clear.begin(), keep_clear.end(),
                       [&](const OrientedBox& k) { return box_distance(k, b) >= gap; });
  }
  // Adds a static box when it keeps `gap` from everything placed; returns whether it did.
  bool add(const OrientedBox& b, const std::string& name = "", double gap = -1.0) {
    if (!free(b, gap < 0.0 ? p.gap : gap)) return false;
    ObstacleSpec o;
    o.name = name;
    o.box = b;
    o.where.file = "<generated>";
    statics.push_back(std::move(o));
    return true;
  }
  // A wall: a thin box from a to b.
  void wall(Vec2 a, Vec2 b, double thickness, const std::string& name = "") {
    const Vec2 d = b - a;
    ObstacleSpec o;
    o.name = name;
    o.box = OrientedBox{(a + b) * 0.5, {norm(d), thickness}, std::atan2(d.y, d.x)};
    o.where.file = "<generated>";
    statics.push_back(std::move(o));
  }
  // Keeps a disc-like square of half-size r around the start and the goal free of obstacles.
  void keep_ends_clear(double r) {
    keep_clear.push_back(OrientedBox{s.robot.start.p, {2 * r, 2 * r}, s.robot.start.theta});
    keep_clear.push_back(OrientedBox{s.robot.goal, {2 * r, 2 * r}, 0.0});
  }
  // Blocks scattered beside the path: arc length in [s0, s1], lateral |d| in [d_in, d_out]
  // (box edges), edges in [e0, e1], yaw jitter ±jitter, up to `n` blocks.
  void scatter(const PathFrame& f, int n, double s0, double s1, double d_in, double d_out, double e0, double e1,
               double jitter) {
    for (int b = 0; b < n; ++b)
      for (int k = 0; k < kMaxTries; ++k) {
        const Vec2 size{u(e0, e1), u(e0, e1)};
        const double r = 0.5 * norm(size);
        if (d_out - d_in < 2.0 * r) break;
        const double d = sign() * u(d_in + r, d_out - r);
        if (add(f.box(u(s0, s1), d, size, u(-jitter, jitter)))) break;
      }
  }
  // A hidden crossing at arc length s on `side` of the path: an occluder (edge e_o, near edge
  // `offset` from the path) and right behind it, further along, a mover that the ray from the start
  // meets only after the occluder; triggered within `trigger`, it crosses the path along the
  // normal at `speed` and stops at the mirror position. Returns whether it was placed.
  bool hidden_crossing(const PathFrame& f, double s_o, double side, double offset, double e_o, double e_m,
                       double behind, double speed, double trigger, ObstacleSpec* occluder_out = nullptr) {
    const double d = side * (offset + 0.5 * e_o);
    const double s_m = s_o + 0.5 * e_o + behind + 0.5 * e_m;
    if (s_m + 0.5 * e_m > f.length() - 3.0) return false;
    const OrientedBox occ = f.box(s_o, d, {e_o, e_o});
    const double d_m = side * (offset + 0.5 * e_m);
    ObstacleSpec mover;
    mover.box = f.box(s_m, d_m, {e_m, e_m});
    mover.where.file = "<generated>";
    LateralMotion m;
    m.trigger_distance = trigger;
    m.velocity = -side * speed;
    m.travel = 2.0 * std::abs(d_m);
    mover.motion = m;
    const OrientedBox swept = f.box(s_m, d_m - side * 0.5 * m.travel, {e_m, e_m + m.travel});
    if (!free(occ, p.gap) || !free(swept, p.gap) || box_distance(occ, swept) < p.gap) return false;
    // Hidden: the ray from the start to the mover's centre enters the occluder first.
    if (segment_box_entry(s.robot.start.p, mover.box.c, occ) < 0.0) return false;
    ObstacleSpec o;
    o.box = occ;
    o.where.file = "<generated>";
    if (occluder_out) *occluder_out = o;
    statics.push_back(o);
    movers.push_back(mover);
    keep_clear.push_back(swept);
    return true;
  }
  // Up to n hidden crossings at arc lengths in [s0, s1], at least `spacing` apart.
  void crossings(const PathFrame& f, int n, double s0, double s1, double spacing, double speed_lo = 0.5,
                 double speed_hi = 1.2, double trig_lo = 2.0, double trig_hi = 3.0) {
    std::vector<double> used;
    for (int c = 0; c < n; ++c)
      for (int k = 0; k < kMaxTries; ++k) {
        const double s_o = u(s0, s1);
        if (std::any_of(used.begin(), used.end(), [&](double x) { return std::abs(x - s_o) < spacing; })) continue;
        if (hidden_crossing(f, s_o, sign(), u(0.7, 1.4), u(1.2, 2.0), u(0.7, 1.5), u(0.4, 1.0), u(speed_lo, speed_hi),
                            u(trig_lo, trig_hi))) {
          used.push_back(s_o);
          break;
        }
      }
  }
  // Passage bounds: the bounding box of the path grown by `margin` (and of the start bay).
  void bounds_around(const PathFrame& f, double margin) {
    x0 = y0 = 1e300;
    x1 = y1 = -1e300;
    for (const Vec2& q : f.points()) {
      x0 = std::min(x0, q.x - margin), x1 = std::max(x1, q.x + margin);
      y0 = std::min(y0, q.y - margin), y1 = std::max(y1, q.y + margin);
    }
  }
};

void set_route(Build& b, const std::vector<Vec2>& pts) {
  b.s.reference_path = pts;
  b.s.robot.start = Pose{pts.front(), std::atan2(pts[1].y - pts[0].y, pts[1].x - pts[0].x)};
  b.s.robot.goal = pts.back();
}

std::vector<Vec2> arc_points(Vec2 centre, double radius, double a0, double a1, double step) {
  std::vector<Vec2> out;
  const int n = std::max(2, static_cast<int>(std::ceil(std::abs(a1 - a0) / step)));
  for (int i = 0; i <= n; ++i) out.push_back(centre + unit(a0 + (a1 - a0) * i / n) * radius);
  return out;
}

// ---- the kinds (each returns false when this attempt's draws do not give a scene) -------------

bool kind_arc(Build& b) {
  const double R = b.u(12.0, 30.0), sweep = b.u(60.0, 160.0) * kDeg, dir = b.sign();
  // Centre (0, dir·R); the start (0, 0) heading +x.
  auto pts = arc_points({0.0, dir * R}, R, -dir * kPi / 2, -dir * kPi / 2 + dir * sweep, 4.0 * kDeg);
  set_route(b, pts);
  const PathFrame f(pts);
  const double lane = b.u(2.0, 3.5);
  b.keep_ends_clear(2.0);
  b.crossings(f, b.count(0, 2), 8.0, f.length() - 6.0, 8.0);
  const int n = static_cast<int>(b.u(0.10, 0.20) * f.length() * 2.0 * 6.0 / 2.25);
  b.scatter(f, n, 3.0, f.length(), lane, lane + 6.0, 1.0, 2.0, 0.4);
  b.bounds_around(f, lane + 7.0);
  return true;
}

bool kind_l_turn(Build& b) {
  const double L1 = b.u(14.0, 24.0), L2 = b.u(12.0, 20.0), dir = b.sign(), w = b.u(2.0, 3.0);
  set_route(b, {{0.0, 0.0}, {L1, 0.0}, {L1, dir * L2}});
  const PathFrame f(b.s.reference_path);
  // The building fills the inside of the corner, w from both legs.
  const double bx = b.u(8.0, L1 - 3.0), by = b.u(0.6 * L2, L2 + 4.0);
  const OrientedBox building{{L1 - w - 0.5 * bx, dir * (w + 0.5 * by)}, {bx, by}, 0.0};
  if (segment_box_entry(b.s.robot.start.p, b.s.robot.goal, building) < 0.0) return false;
  if (!b.add(building, "building")) return false;
  b.keep_ends_clear(2.0);
  if (b.rng.uniform() < 0.6) {  // the outer walls of the street
    const double t = 0.2, o = w + b.u(0.5, 2.0);
    b.wall({-3.0, -dir * o}, {L1 + o, -dir * o}, t, "outer-wall-1");
    b.wall({L1 + o, -dir * o}, {L1 + o, dir * (L2 + 3.0)}, t, "outer-wall-2");
  }
  b.crossings(f, b.count(0, 1), L1 + 4.0, f.length() - 5.0, 6.0);
  b.scatter(f, b.count(3, 8), 3.0, f.length(), 1.2, w + 2.0, 0.6, 1.4, 0.5);
  b.bounds_around(f, w + 3.0);
  return true;
}

bool kind_chicane(Build& b) {
  const double W = b.u(5.0, 8.0), t = 0.2;
  const int n = b.count(2, 4);
  const double spacing = b.u(6.0, 10.0), x_first = b.u(7.0, 10.0);
  const double L = x_first + (n - 1) * spacing + b.u(7.0, 12.0);
  set_route(b, {{0.0, 0.0}, {L, 0.0}});
  b.keep_ends_clear(1.5);
  b.wall({-2.0, 0.5 * W + 0.5 * t}, {L + 2.0, 0.5 * W + 0.5 * t}, t, "wall-left");
  b.wall({-2.0, -0.5 * W - 0.5 * t}, {L + 2.0, -0.5 * W - 0.5 * t}, t, "wall-right");
  double side = b.sign();
  for (int k = 0; k < n; ++k, side = -side) {
    const double gap = b.u(2.0, 2.8), thick = b.u(0.2, 0.4), reach = W - gap;
    b.wall({x_first + k * spacing, side * 0.5 * W}, {x_first + k * spacing, side * (0.5 * W - reach)}, thick,
           "board-" + std::to_string(k + 1));
  }
  b.x0 = -1.0, b.x1 = L + 1.0, b.y0 = -0.5 * W, b.y1 = 0.5 * W;
  return true;
}

bool kind_gap(Build& b) {
  const int n = b.count(1, 2);
  const double x_first = b.u(8.0, 12.0), spacing = b.u(8.0, 12.0), half = b.u(8.0, 12.0), t = 0.3;
  const double L = x_first + (n - 1) * spacing + b.u(8.0, 12.0);
  set_route(b, {{0.0, 0.0}, {L, 0.0}});
  const PathFrame f(b.s.reference_path);
  b.keep_ends_clear(2.0);
  for (int k = 0; k < n; ++k) {
    const double x = x_first + k * spacing, width = b.u(2.0, 2.5), c = b.u(-2.0, 2.0);
    b.wall({x, -half}, {x, c - 0.5 * width}, t, "wall-" + std::to_string(k + 1) + "a");
    b.wall({x, c + 0.5 * width}, {x, half}, t, "wall-" + std::to_string(k + 1) + "b");
  }
  b.scatter(f, b.count(2, 6), 2.0, L, 2.0, half - 0.5, 0.8, 1.6, 0.5);
  b.x0 = -1.0, b.x1 = L + 1.0, b.y0 = -half, b.y1 = half;
  return true;
}

bool kind_parking(Build& b) {
  const double A = b.u(5.5, 7.0), pitch = b.u(2.5, 2.8), car_l = b.u(4.5, 5.0), car_w = b.u(1.8, 2.0);
  const int bays = b.count(10, 15);
  const double x_first = b.u(3.0, 5.0), L = x_first + bays * pitch + b.u(4.0, 8.0);
  set_route(b, {{0.0, 0.0}, {L, 0.0}});
  b.keep_ends_clear(1.0);
  std::vector<std::vector<bool>> parked(2, std::vector<bool>(static_cast<std::size_t>(bays)));
  for (int row = 0; row < 2; ++row) {
    const double side = row == 0 ? 1.0 : -1.0;
    for (int k = 0; k < bays; ++k) {
      if (b.rng.uniform() >= 0.8) continue;  // an empty bay
      const double jitter = b.u(-0.25, 0.25), yaw = b.u(-4.0, 4.0) * kDeg;
      parked[row][k] = b.add(
          OrientedBox{{x_first + (k + 0.5) * pitch, side * (0.5 * A + 0.5 * car_l + jitter)}, {car_w, car_l}, yaw}, "",
          0.1);
    }
    b.wall({-1.0, side * (0.5 * A + car_l + 0.6)}, {L + 1.0, side * (0.5 * A + car_l + 0.6)}, 0.2);
  }
  // Pedestrians hidden in the gaps between two parked cars; they cross the aisle.
  const int peds = b.count(1, 2);
  for (int k = 0, placed = 0; k < kMaxTries && placed < peds; ++k) {
    const int row = static_cast<int>(b.rng.below(2)), i = 1 + static_cast<int>(b.rng.below(bays - 2));
    if (!parked[row][i - 1] || !parked[row][i]) continue;
    const double side = row == 0 ? 1.0 : -1.0, e = b.u(0.4, 0.6);
    ObstacleSpec ped;
    ped.box = OrientedBox{{x_first + i * pitch, side * (0.5 * A + b.u(0.3, 1.0))}, {e, e}, 0.0};
    ped.where.file = "<generated>";
    LateralMotion m;
    m.trigger_distance = b.u(2.5, 4.0);
    m.velocity = -side * b.u(0.8, 1.4);
    m.travel = std::abs(ped.box.c.y) + 0.5 * A - 0.5 - 0.5 * e;  // stops in the aisle, short of the far row
    ped.motion = m;
    const OrientedBox swept{{ped.box.c.x, ped.box.c.y - side * 0.5 * m.travel}, {e, e + m.travel}, 0.0};
    if (!clear_of(swept, b.statics, 0.05) || !clear_of(swept, b.movers, b.p.gap)) continue;
    // Hidden from the start by a parked car: the ray to its centre meets a car first.
    const double own = segment_box_entry(b.s.robot.start.p, ped.box.c, ped.box);
    if (!std::any_of(b.statics.begin(), b.statics.end(), [&](const ObstacleSpec& car) {
          const double f = segment_box_entry(b.s.robot.start.p, ped.box.c, car.box);
          return f >= 0.0 && f <= own;
        }))
      continue;
    b.movers.push_back(ped);
    ++placed;
  }
  b.x0 = -1.0, b.x1 = L + 1.0, b.y0 = -0.5 * A - car_l, b.y1 = 0.5 * A + car_l;
  return true;
}

bool kind_walls(Build& b) {
  const double x_in = b.u(4.0, 8.0), Lw = b.u(15.0, 35.0), w = b.u(1.5, 3.0), t = b.u(0.15, 0.3);
  const double L = x_in + Lw + b.u(6.0, 12.0);
  set_route(b, {{0.0, 0.0}, {L, 0.0}});
  const PathFrame f(b.s.reference_path);
  b.keep_ends_clear(1.5);
  for (double side : {1.0, -1.0}) {
    // Each side wall in 1–3 pieces with door openings of 1–3 m between them.
    const int pieces = b.count(1, 3);
    double x = x_in;
    const double piece = Lw / pieces;
    for (int k = 0; k < pieces; ++k) {
      const double door = k + 1 < pieces ? b.u(1.0, 3.0) : 0.0;
      b.wall({x, side * (w + 0.5 * t)}, {x + piece - door, side * (w + 0.5 * t)}, t);
      x += piece;
    }
  }
  // Slender boards, rotated arbitrarily, before, beside and after the walled stretch.
  for (int k = 0, placed = 0, want = b.count(3, 7); k < kMaxTries * want && placed < want; ++k) {
    const Vec2 c{b.u(2.0, L), b.u(-9.0, 9.0)};
    const bool inside = c.x > x_in - 1.0 && c.x < x_in + Lw + 1.0 && std::abs(c.y) < w + 1.0;
    if (inside) continue;
    if (b.add(OrientedBox{c, {b.u(3.0, 6.0), b.u(0.15, 0.3)}, b.u(-kPi, kPi)})) ++placed;
  }
  b.x0 = -1.0, b.x1 = L + 1.0, b.y0 = -10.0, b.y1 = 10.0;
  return true;
}

bool kind_clutter(Build& b) {
  const double L = b.u(25.0, 40.0), H = b.u(7.0, 10.0), density = b.u(0.15, 0.25);
  set_route(b, {{0.0, 0.0}, {L, 0.0}});
  const PathFrame f(b.s.reference_path);
  b.keep_ends_clear(b.u(2.5, 3.5));
  b.crossings(f, b.count(0, 2), 6.0, L - 6.0, 8.0);
  double area = 0.0;
  const double target = density * L * 2.0 * H;
  for (int k = 0; k < 40 * kMaxTries && area < target; ++k) {
    const double e = b.u(0.4, 2.0), aspect = b.u(1.0, 3.0);
    const Vec2 size{e * aspect, e};
    if (b.add(OrientedBox{{b.u(0.0, L), b.u(-H, H)}, size, b.u(-kPi, kPi)})) area += size.x * size.y;
  }
  b.x0 = -2.0, b.x1 = L + 2.0, b.y0 = -H, b.y1 = H;
  return true;
}

bool kind_long_route(Build& b) {
  const double L = b.u(150.0, 170.0);
  const int legs = b.count(4, 6);
  std::vector<Vec2> pts{{0.0, 0.0}};
  double heading = 0.0;
  for (int k = 0; k < legs; ++k) {
    if (k > 0) heading = std::clamp(heading + b.u(-25.0, 25.0) * kDeg, -40.0 * kDeg, 40.0 * kDeg);
    pts.push_back(pts.back() + unit(heading) * (L / legs));
  }
  set_route(b, pts);
  const PathFrame f(pts);
  b.keep_ends_clear(2.0);
  b.crossings(f, b.count(3, 5), 10.0, f.length() - 8.0, 20.0);
  b.scatter(f, static_cast<int>(0.04 * f.length() * 14.0 / 2.25), 4.0, f.length(), 2.5, 10.0, 1.0, 2.0, 0.3);
  b.bounds_around(f, 11.0);
  return true;
}

bool kind_hairpin(Build& b) {
  const double L = b.u(15.0, 25.0), r = b.u(2.5, 4.0), dir = b.sign(), xg = b.u(2.0, 6.0), t = b.u(0.2, 0.5);
  std::vector<Vec2> pts{{0.0, 0.0}, {L, 0.0}};
  auto turn = arc_points({L, dir * r}, r, -dir * kPi / 2, -dir * kPi / 2 + dir * kPi, 15.0 * kDeg);
  pts.insert(pts.end(), turn.begin() + 1, turn.end());
  pts.push_back({xg, dir * 2.0 * r});
  set_route(b, pts);
  const PathFrame f(pts);
  b.keep_ends_clear(0.8);
  b.wall({-3.0, dir * r}, {L, dir * r}, t, "divider");
  const double w = b.u(1.5, 3.0);
  if (b.rng.uniform() < 0.5) {
    b.wall({-3.0, -dir * w}, {L + r + w, -dir * w}, 0.2, "outer-1");
    b.wall({L + r + w, -dir * w}, {L + r + w, dir * (2 * r + w)}, 0.2, "outer-2");
    b.wall({-3.0, dir * (2 * r + w)}, {L + r + w, dir * (2 * r + w)}, 0.2, "outer-3");
  }
  b.scatter(f, b.count(0, 4), 4.0, f.length() - 2.0, 1.0, w - 0.3, 0.5, 0.9, 0.5);
  b.bounds_around(f, w + 0.5);
  return true;
}

bool kind_facing_block(Build& b) {
  // A bay of width bw open behind the robot; its end wall ahead at distance ahead of the front.
  const double bw = b.u(1.8, 2.6), ahead = b.u(0.4, 1.0), depth = b.s.robot.length + ahead + b.u(0.5, 1.5);
  const double lx = b.s.robot.length;
  const double gy = b.sign() * b.u(4.0, 10.0), gx = -depth - 2.0 - b.u(4.0, 8.0);
  set_route(b, {{0.0, 0.0}, {-depth, 0.0}, {-depth - 2.0, 0.5 * gy}, {gx, gy}});
  b.s.robot.start.theta = 0.0;  // facing the end wall, not along the path
  b.s.robot.min_speed = -b.u(0.5, 1.0) * std::min(1.0, b.s.robot.max_speed);
  const double xf = 0.5 * lx + ahead;  // the end wall's near face
  b.wall({xf + 0.15, -0.5 * bw - 0.3}, {xf + 0.15, 0.5 * bw + 0.3}, 0.3, "bay-end");
  b.wall({xf + 0.3, 0.5 * bw + 0.1}, {xf - depth, 0.5 * bw + 0.1}, 0.2, "bay-left");
  b.wall({xf + 0.3, -0.5 * bw - 0.1}, {xf - depth, -0.5 * bw - 0.1}, 0.2, "bay-right");
  b.keep_clear.push_back(OrientedBox{{0.0, 0.0}, {lx + 0.2, bw - 0.1}, 0.0});
  const PathFrame f(b.s.reference_path);
  b.keep_clear.push_back(OrientedBox{b.s.robot.goal, {3.0, 3.0}, 0.0});
  b.scatter(f, b.count(2, 6), depth + 2.0, f.length() - 2.0, 1.5, 6.0, 0.8, 1.5, 0.5);
  b.x0 = gx - 6.0, b.x1 = xf + 2.0, b.y0 = std::min(0.0, gy) - 6.0, b.y1 = std::max(0.0, gy) + 6.0;
  return true;
}

bool kind_narrow_view(Build& b) {
  // A large block beside the route; the route turns around its far corner.
  const double a = b.u(5.0, 9.0), B = b.u(2.0, 4.0), c = b.u(0.8, 1.4), tcorner = b.u(1.2, 2.0), dir = b.sign();
  const double turn = b.u(60.0, 120.0) * kDeg, leg = b.u(8.0, 12.0);
  const Vec2 corner{a + B + tcorner, 0.0};
  set_route(b, {{0.0, 0.0}, corner, corner + unit(dir * turn) * leg});
  const PathFrame f(b.s.reference_path);
  b.s.sensor.fov = b.u(40.0, 70.0) * kDeg;
  b.s.sensor.range = b.u(8.0, 12.0);
  b.keep_ends_clear(1.5);
  b.add(OrientedBox{{a + 0.5 * B, dir * (c + 0.5 * B)}, {B, B}, 0.0}, "corner-block");
  b.scatter(f, b.count(2, 6), 2.0, f.length(), 1.5, 6.0, 0.6, 1.5, 0.5);
  b.bounds_around(f, 7.0);
  return true;
}

bool kind_crossing(Build& b) {
  const double L = b.u(30.0, 45.0);
  set_route(b, {{0.0, 0.0}, {L, 0.0}});
  const PathFrame f(b.s.reference_path);
  b.keep_ends_clear(2.0);
  b.crossings(f, b.count(2, 3), 7.0, L - 6.0, 7.0, 0.4, 1.4, 1.5, 3.5);
  b.scatter(f, b.count(4, 12), 2.0, L, 2.5, 9.0, 1.0, 2.0, 0.3);
  b.bounds_around(f, 10.0);
  return true;
}

bool kind_slalom(Build& b) {
  const double spacing = b.u(4.0, 7.0), x_first = b.u(6.0, 9.0);
  const int n = b.count(4, 7);
  const double L = x_first + (n - 1) * spacing + b.u(6.0, 10.0);
  set_route(b, {{0.0, 0.0}, {L, 0.0}});
  b.keep_ends_clear(1.5);
  double side = b.sign();
  for (int k = 0; k < n; ++k, side = -side) {
    const double e = b.u(0.5, 1.2);
    b.add(OrientedBox{{x_first + k * spacing, side * b.u(0.0, 1.0)}, {e, e}, b.u(0.0, kPi / 2)});
  }
  const double half = b.u(3.0, 4.5);
  if (b.rng.uniform() < 0.5) {
    b.wall({-2.0, half}, {L + 2.0, half}, 0.2, "wall-left");
    b.wall({-2.0, -half}, {L + 2.0, -half}, 0.2, "wall-right");
  }
  b.x0 = -1.0, b.x1 = L + 1.0, b.y0 = -half, b.y1 = half;
  return true;
}

using KindFn = bool (*)(Build&);
const std::vector<std::pair<std::string, KindFn>>& kind_table() {
  static const std::vector<std::pair<std::string, KindFn>> kTable{
      {"arc", kind_arc},           {"l_turn", kind_l_turn},
      {"chicane", kind_chicane},   {"gap", kind_gap},
      {"parking", kind_parking},   {"walls", kind_walls},
      {"clutter", kind_clutter},   {"long_route", kind_long_route},
      {"hairpin", kind_hairpin},   {"facing_block", kind_facing_block},
      {"narrow_view", kind_narrow_view}, {"crossing", kind_crossing},
      {"slalom", kind_slalom},
  };
  return kTable;
}

// The robot, sensor and control-rate variants.
void draw_variants(Rng& rng, Scenario& s) {
  const double r = rng.uniform();
  RobotSpec& robot = s.robot;
  if (r < 0.15) {  // small and slow
    robot.length = 0.5, robot.width = 0.3, robot.wheelbase = 0.32, robot.max_speed = 1.0, robot.v_ref = 0.7;
    robot.goal_tolerance = 0.3;
  } else if (r < 0.30) {  // large
    robot.length = 1.6, robot.width = 0.9, robot.wheelbase = 1.1, robot.max_speed = 3.0, robot.v_ref = 2.2;
    robot.max_accel = 1.5, robot.max_decel = 3.0, robot.goal_tolerance = 0.8;
  } else if (r < 0.40) {  // fast
    robot.max_speed = 4.5, robot.v_ref = 3.5, robot.max_accel = 3.0, robot.max_decel = 5.0;
  }
  const double q = rng.uniform();
  if (q < 0.15) s.sensor.fov = rng.uniform(50.0, 80.0) * kDeg;
  else if (q < 0.30) s.sensor.range = rng.uniform(5.0, 7.0);
  const double c = rng.uniform();
  if (c < 0.15) s.sim.control_rate = 5.0;
  else if (c < 0.30) s.sim.control_rate = 20.0;
}

// Rotates the scene by `yaw` about the origin, then shifts it by `shift`.
void transform(Scenario& s, double yaw, Vec2 shift) {
  auto tf = [&](Vec2 p) { return rotate(p, yaw) + shift; };
  s.robot.start = Pose{tf(s.robot.start.p), wrap_angle(s.robot.start.theta + yaw)};
  s.robot.goal = tf(s.robot.goal);
  for (auto& q : s.reference_path) q = tf(q);
  for (auto& o : s.obstacles) {
    o.box.c = tf(o.box.c);
    o.box.yaw = wrap_angle(o.box.yaw + yaw);
  }
}

double path_length(const std::vector<Vec2>& pts) {
  double L = 0.0;
  for (std::size_t i = 1; i < pts.size(); ++i) L += distance(pts[i - 1], pts[i]);
  return L;
}

}  // namespace

const std::vector<std::string>& robust_kinds() {
  static const std::vector<std::string> kNames = [] {
    std::vector<std::string> v;
    for (const auto& [name, fn] : kind_table()) v.push_back(name);
    return v;
  }();
  return kNames;
}

std::string robust_kind_for(const RobustParams& params, std::uint64_t seed) {
  if (params.kind != "any") return params.kind;
  const auto& k = robust_kinds();
  return k[static_cast<std::size_t>((seed + k.size() - 1) % k.size())];
}

void RobustParams::set(const std::string& key, const std::string& text, const std::string& where) {
  if (key == "kind") {
    const auto& k = robust_kinds();
    if (text != "any" && std::find(k.begin(), k.end(), text) == k.end()) {
      std::string known = "any";
      for (const auto& n : k) known += ", " + n;
      throw InputError(where + ": generator parameter 'kind': unknown kind '" + text + "' (known: " + known + ")");
    }
    kind = text;
    return;
  }
  if (key == "variants") {
    variants = parse_bool(key, text, where);
    return;
  }
  const double v = parse_number(key, text, where);
  if (key == "gap") {
    check_range(key, v, 0.0, 0.4, where);  // below the smallest occluder-to-mover spacing
    gap = v;
  } else if (key == "time_limit") {
    check_range(key, v, 0.0, 3600.0, where);
    time_limit = v;
  } else {
    throw InputError(where + ": unknown generator parameter '" + key +
                     "' for family robust (known: kind, variants, gap, time_limit)");
  }
}

void RobustParams::validate(const std::string& where) const {
  const auto& k = robust_kinds();
  if (kind != "any" && std::find(k.begin(), k.end(), kind) == k.end())
    throw InputError(where + ": generator parameter 'kind': unknown kind '" + kind + "'");
}

Scenario generate_robust(const RobustParams& params, std::uint64_t seed) {
  params.validate();
  const std::string kind = robust_kind_for(params, seed);
  KindFn build_kind = nullptr;
  for (const auto& [name, fn] : kind_table())
    if (name == kind) build_kind = fn;
  PlacementBudget budget;
  for (int attempt = 0; attempt < kMaxSceneAttempts; ++attempt) {
    Rng rng(derive_seed(seed, static_cast<std::uint64_t>(attempt)));
    Scenario s;
    s.name = "robust-" + std::to_string(seed) + "-" + kind;
    s.seed = seed;
    if (params.variants) draw_variants(rng, s);
    Build b(s, rng, params, budget);
    if (!build_kind(b)) continue;
    // Frame: as built, heading west, or an arbitrary angle; then a shift.
    double yaw = 0.0;
    Vec2 shift{0.0, 0.0};
    if (params.variants) {
      const double f = rng.uniform();
      yaw = f < 0.5 ? 0.0 : f < 0.7 ? kPi : rng.uniform(-kPi, kPi);
      if (f >= 0.5) shift = {rng.uniform(-50.0, 50.0), rng.uniform(-50.0, 50.0)};
    }
    assign_obstacles(s, std::move(b.statics), std::move(b.movers));
    if (!scene_is_acceptable(s, b.x0, b.x1, b.y0, b.y1)) continue;
    const double L = path_length(s.reference_path);
    s.sim.time_limit = params.time_limit > 0.0 ? params.time_limit
                                               : std::ceil(2.5 * L / s.robot.v_ref + 15.0);
    transform(s, yaw, shift);
    try {
      validate_scenario(s);
    } catch (const InputError&) {
      continue;
    }
    return s;
  }
  throw InputError("generator: no valid robust scene of kind " + kind + " for seed " + std::to_string(seed) +
                   " after " + std::to_string(kMaxSceneAttempts) + " attempts");
}

}  // namespace occnav
