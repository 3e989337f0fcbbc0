// Occluded regions and visibility queries (paper Section IV-A-1); see occlusion.hpp.
#include "occnav/planning/occlusion.hpp"

#include <algorithm>
#include <cmath>

namespace occnav {

TangentLines tangent_lines(Vec2 rel_body, double r) {
  TangentLines t;
  t.distance = norm(rel_body);
  t.bearing = std::atan2(rel_body.y, rel_body.x);  // β
  if (t.distance <= r + kInsideTolerance) {
    // Inside (or on) the circle: every direction meets it, no cone.
    t.robot_inside = true;
    t.half_angle = 0.5 * kPi;
    t.length = 0.0;
  } else {
    // α = asin(r/d); tangent length √(d² − r²) is the first factor of eq. (centers) at i = 0.
    t.half_angle = std::asin(std::clamp(r / t.distance, 0.0, 1.0));
    t.length = std::sqrt(std::max(t.distance * t.distance - r * r, 0.0));
  }
  // Tangent line 1 (slope m1) at β + α, line 2 (slope m2) at β − α, eq. (m1/m2) as angles.
  t.angle[0] = wrap_angle(t.bearing + t.half_angle);
  t.angle[1] = wrap_angle(t.bearing - t.half_angle);
  return t;
}

std::optional<PaperSlopes> paper_slopes(Vec2 rel_body, double r) {
  const double x = rel_body.x, y = rel_body.y;
  const double disc = x * x + y * y - r * r;
  const double den = x * x - r * r;
  if (disc <= 0.0 || std::abs(den) <= 1e-12) return std::nullopt;
  const double root = std::sqrt(disc);
  // eq. (m1/m2)
  return PaperSlopes{(x * y + r * root) / den, (x * y - r * root) / den};
}

bool paper_region_contains(const PaperSlopes& m, Vec2 p) {
  // eq. (occluded region): A·x < 0, A = [−m1 1; m2 −1; −1 0].
  return (-m.m1 * p.x + p.y < 0.0) && (m.m2 * p.x - p.y < 0.0) && (-p.x < 0.0);
}

OccludedRegion make_occluded_region(const Pose& robot, const Circle& occluder, int obstacle_index,
                                    int obstacle_id) {
  OccludedRegion reg;
  reg.obstacle_index = obstacle_index;
  reg.obstacle_id = obstacle_id;
  reg.occluder = occluder;
  reg.apex = robot.p;
  reg.robot_heading = robot.theta;
  // Tangents in the body frame (x_rel, y_rel), then rotated to the world by R(θ).
  reg.lines = tangent_lines(to_body(robot, occluder.c), occluder.r);
  for (int j = 0; j < 2; ++j) {
    reg.direction[j] = unit(robot.theta + reg.lines.angle[j]);
    reg.tangent_point[j] = robot.p + reg.direction[j] * reg.lines.length;
  }
  return reg;
}

void box_pieces(const OrientedBox& box, double bound_r, std::vector<Circle>& out) {
  out.clear();
  const Vec2 h = box.half();
  const double long_half = std::max(h.x, h.y), short_half = std::min(h.x, h.y);
  const int n = short_half > 0.0 ? static_cast<int>(std::ceil(long_half / short_half - 1e-9)) : 1;
  if (n <= 1) {
    out.push_back({box.c, bound_r});
    return;
  }
  // n pieces of length 2·long_half/n along the long axis, each inside the circle through its corners.
  const double axis_angle = h.x >= h.y ? box.yaw : box.yaw + 0.5 * kPi;
  const Vec2 axis{std::cos(axis_angle), std::sin(axis_angle)};
  const double piece_half = long_half / n;
  const double r = std::hypot(piece_half, short_half);
  for (int i = 0; i < n; ++i) out.push_back({box.c + axis * (-long_half + (2 * i + 1) * piece_half), r});
}

void box_cover(const OrientedBox& box, double bound_r, std::vector<Circle>& out, CoverFill fill) {
  box_pieces(box, bound_r, out);
  const Vec2 h = box.half();
  if (!(h.x > 0.0 && h.y > 0.0)) return;
  // How far the pieces reach past the faces: a piece circle of half-lengths (a, b) reaches
  // r − min(a, b); the single bounding circle of a square reaches bound_r − its half-size.
  const double long_half = std::max(h.x, h.y), short_half = std::min(h.x, h.y);
  const double piece_half = long_half / static_cast<double>(out.size());
  const double reach = out.size() == 1 ? bound_r - short_half : out.front().r - std::min(piece_half, short_half);
  if (reach <= kCoverReach) return;
  // The grid: cells as square as the reach allows, split further while a corner circle reaches too far.
  const double c = kCoverReach / (std::sqrt(2.0) - 1.0);
  int nx = std::max(1, static_cast<int>(std::ceil(h.x / c - 1e-9)));
  int ny = std::max(1, static_cast<int>(std::ceil(h.y / c - 1e-9)));
  while (nx * ny < kCoverMaxCells) {
    const double cx = h.x / nx, cy = h.y / ny;
    if (std::hypot(cx, cy) - std::min(cx, cy) <= kCoverReach) break;
    if (cx >= cy) ++nx;
    else ++ny;
  }
  const double cx = h.x / nx, cy = h.y / ny, r = std::hypot(cx, cy);
  const Vec2 ax{std::cos(box.yaw), std::sin(box.yaw)}, ay{-ax.y, ax.x};
  out.clear();
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const bool boundary = i == 0 || j == 0 || i == nx - 1 || j == ny - 1;
      if (fill == CoverFill::kRing && !boundary) continue;
      out.push_back({box.c + ax * (-h.x + (2 * i + 1) * cx) + ay * (-h.y + (2 * j + 1) * cy), r});
    }
}

void obstacle_cover(const VisibleObstacle& o, std::vector<Circle>& out, CoverFill fill) {
  if (o.parts.empty()) {
    box_cover(o.box, o.bound.r, out, fill);
    return;
  }
  out.clear();
  thread_local std::vector<Circle> piece;
  for (const ObstaclePart& p : o.parts) {
    box_cover(p.box, p.bound_r, piece, fill);
    out.insert(out.end(), piece.begin(), piece.end());
  }
}

namespace {

// Keeps line j of `reg` only when every corner of `box` lies on the cone side of it (within 1 mm).
void mark_shadow_edges(const OrientedBox& box, OccludedRegion& reg) {
  const Vec2 h = box.half();
  const Vec2 ax{std::cos(box.yaw), std::sin(box.yaw)}, ay{-ax.y, ax.x};
  for (int j = 0; j < 2; ++j) {
    // Normal of line j pointing into the cone: line 0 is at β + α (cone on its right), line 1 at β − α.
    const Vec2 d = reg.direction[j];
    const Vec2 inward = j == 0 ? Vec2{d.y, -d.x} : Vec2{-d.y, d.x};
    bool edge = true;
    for (int sx = -1; sx <= 1 && edge; sx += 2)
      for (int sy = -1; sy <= 1 && edge; sy += 2) {
        const Vec2 corner = box.c + ax * (sx * h.x) + ay * (sy * h.y);
        edge = dot(corner - reg.apex, inward) >= -1e-3;
      }
    reg.line_used[j] = edge;
  }
}

}  // namespace

void select_occluded_regions(const Observation& obs, int max_regions, std::vector<OccludedRegion>& out) {
  out.clear();
  if (max_regions <= 0) return;
  const double half_fov = 0.5 * obs.sensor.fov;
  std::vector<Circle> cover;
  // One box (the obstacle's, or one part of another shape) and the circle that bounds it.
  const auto add_regions = [&](int k, int id, int part, const OrientedBox& box, const Circle& bound) {
    box_pieces(box, bound.r, cover);
    // A square: its bounding circle (the paper). An elongated box: the two end pieces, each with
    // the lines that are edges of the whole box's shadow.
    const int n = static_cast<int>(cover.size());
    for (int piece : {0, n - 1}) {
      OccludedRegion reg = make_occluded_region(obs.pose, n == 1 ? bound : cover[piece], k, id);
      reg.piece = 2 * part + (piece == 0 ? 0 : 1);
      const TangentLines& t = reg.lines;
      if (t.robot_inside) continue;                                        // rule (a)
      if (t.length >= obs.sensor.range) continue;                          // rule (b)
      if (std::abs(t.bearing) > t.half_angle + half_fov) continue;         // rule (c)
      if (n > 1) {
        mark_shadow_edges(box, reg);
        if (!reg.line_used[0] && !reg.line_used[1]) continue;
      }
      out.push_back(reg);
      if (n == 1) break;
    }
  };
  for (int k = 0; k < static_cast<int>(obs.obstacles.size()); ++k) {
    const VisibleObstacle& o = obs.obstacles[static_cast<std::size_t>(k)];
    if (o.parts.empty()) {
      add_regions(k, o.id, 0, o.box, o.bound);
      continue;
    }
    // Any other shape: every part is an occluder of its own (risk regions from any shape).
    for (int part = 0; part < static_cast<int>(o.parts.size()); ++part) {
      const ObstaclePart& p = o.parts[static_cast<std::size_t>(part)];
      add_regions(k, o.id, part, p.box, {p.box.c, p.bound_r});
    }
  }
  // Nearest first by centre distance; ties by id, then index (deterministic).
  std::sort(out.begin(), out.end(), [](const OccludedRegion& a, const OccludedRegion& b) {
    if (a.lines.distance != b.lines.distance) return a.lines.distance < b.lines.distance;
    if (a.obstacle_id != b.obstacle_id) return a.obstacle_id < b.obstacle_id;
    return a.obstacle_index < b.obstacle_index;
  });
  if (static_cast<int>(out.size()) > max_regions) out.resize(static_cast<std::size_t>(max_regions));
}

std::vector<OccludedRegion> select_occluded_regions(const Observation& obs, int max_regions) {
  std::vector<OccludedRegion> out;
  select_occluded_regions(obs, max_regions, out);
  return out;
}

bool point_in_occluded_region(const OccludedRegion& region, Vec2 p_world) {
  if (region.lines.robot_inside) return false;
  const Vec2 rel = p_world - region.apex;
  // Inside the cone between the tangent lines: |ψ − (θ + β)| ≤ α.
  const double psi = std::atan2(rel.y, rel.x);
  if (std::abs(wrap_angle(psi - region.robot_heading - region.lines.bearing)) > region.lines.half_angle) return false;
  // Behind the obstacle: the sight line to the point meets the occluder.
  return segment_hits_circle(region.apex, p_world, region.occluder);
}

bool is_point_visible(const Pose& robot, const SensorSpec& sensor, const std::vector<VisibleObstacle>& obstacles,
                      Vec2 p_world, int ignore_id) {
  const Vec2 rel = p_world - robot.p;
  // Range, then field of view around the heading.
  if (norm(rel) > sensor.range) return false;
  if (squared_norm(rel) > 0.0 && std::abs(wrap_angle(std::atan2(rel.y, rel.x) - robot.theta)) > 0.5 * sensor.fov)
    return false;
  // Sight line blocked by any visible obstacle's bounding circle.
  for (const VisibleObstacle& o : obstacles) {
    if (ignore_id >= 0 && o.id == ignore_id) continue;
    if (o.parts.empty()) {
      if (segment_hits_circle(robot.p, p_world, o.bound)) return false;
      continue;
    }
    for (const ObstaclePart& p : o.parts)
      if (segment_hits_circle(robot.p, p_world, {p.box.c, p.bound_r})) return false;
  }
  return true;
}

}  // namespace occnav
