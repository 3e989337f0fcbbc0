// Composes a snapshot (paper Fig. 3 style) as a DrawList: world layers first, bottom to top, then
// the overlays (time, scale bar, legend) in pixel space.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "occnav/render/obstacle_shape.hpp"
#include "occnav/render/renderer.hpp"
#include "occnav/scenario/path_frame.hpp"

namespace occnav {

namespace palette {
Rgba branch_color(int i) {
  static constexpr Rgba kColors[] = {{31, 119, 180, 255}, {214, 39, 40, 255},  {255, 127, 14, 255},
                                     {148, 103, 189, 255}, {140, 86, 75, 255}, {227, 119, 194, 255},
                                     {188, 189, 34, 255}, {23, 190, 207, 255}};
  return kColors[((i % 8) + 8) % 8];
}
}  // namespace palette

namespace {

constexpr Rgba kText{20, 20, 20, 255};
constexpr Rgba kGrid{238, 238, 238, 255};
constexpr Rgba kReference{200, 200, 200, 255};
constexpr Rgba kVisibleEdge{45, 45, 45, 255};
constexpr Rgba kHiddenEdge{160, 160, 160, 255};
constexpr Rgba kPanel{255, 255, 255, 225};
constexpr Rgba kPanelEdge{120, 120, 120, 255};
constexpr Rgba kGoal{40, 40, 40, 255};

Rgba with_alpha(Rgba c, int a) { return {c.r, c.g, c.b, static_cast<std::uint8_t>(std::clamp(a, 0, 255))}; }

// World (m, y up) to pixels (y down).
struct View {
  Vec2 center;
  double scale = 1.0;  // px per m
  double w = 0.0, h = 0.0;
  Vec2 px(Vec2 p) const { return {(p.x - center.x) * scale + 0.5 * w, 0.5 * h - (p.y - center.y) * scale}; }
  Vec2 world(Vec2 q) const { return {(q.x - 0.5 * w) / scale + center.x, (0.5 * h - q.y) / scale + center.y}; }
};

View make_view(const SnapshotScene& scene, const RenderOptions& o) {
  View v;
  v.w = o.width;
  v.h = o.height;
  if (o.view) {
    v.center = o.view->center;
    v.scale = o.width / o.view->width;
    return v;
  }
  // Follow the robot, looking ahead along the reference path.
  Vec2 ahead{std::cos(scene.step.pose.theta), std::sin(scene.step.pose.theta)};
  if (scene.scenario.reference_path.size() >= 2)
    ahead = PathFrame(scene.scenario.reference_path).tangent(scene.step.pose.p);
  v.center = scene.step.pose.p + ahead * (o.follow_ahead * o.follow_extent);
  v.scale = std::min(o.width, o.height) / o.follow_extent;
  return v;
}

std::vector<Vec2> to_px(const View& v, std::span<const Vec2> pts) {
  std::vector<Vec2> out(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) out[i] = v.px(pts[i]);
  return out;
}

void box_px(const View& v, const OrientedBox& b, Vec2 out[4]) {
  b.corners(out);
  for (int i = 0; i < 4; ++i) out[i] = v.px(out[i]);
}

// "2 m", "0.5 m".
std::string metres(double m) {
  char buf[32];
  if (m >= 1.0) std::snprintf(buf, sizeof buf, "%.0f m", m);
  else std::snprintf(buf, sizeof buf, "%.1f m", m);
  return buf;
}

// Sizes of lines, text and panels for this image.
struct Style {
  double ui;       // unit: 1 at 900 px
  double line;     // base line width, px
  double font;     // text size, px
};
Style make_style(const RenderOptions& o) {
  Style s;
  s.ui = std::clamp(std::min(o.width, o.height) / 900.0, 0.3, 4.0) * o.text_scale;
  s.line = std::max(1.0, 1.8 * s.ui);
  s.font = std::max(9.0, 17.0 * s.ui);
  return s;
}

enum class Swatch { kRobot, kBox, kShade, kLine, kDashed, kCircle, kArrow };
struct LegendEntry {
  Swatch kind;
  Rgba color;
  Rgba edge;
  std::string label;
  double weight = 1.3;  // line swatches: width in base line widths
};

void draw_swatch(DrawList& dl, const LegendEntry& e, Vec2 tl, double sw, double sh, const Style& st) {
  const Vec2 mid{tl.x + 0.5 * sw, tl.y + 0.5 * sh};
  switch (e.kind) {
    case Swatch::kRobot: {
      const Vec2 a{tl.x + 0.1 * sw, mid.y - 0.28 * sh}, b{tl.x + 0.9 * sw, mid.y + 0.28 * sh};
      dl.rect(a, b, e.color);
      const Vec2 r[4] = {a, {b.x, a.y}, b, {a.x, b.y}};
      dl.polyline(r, std::max(1.0, 0.6 * st.line), e.edge, true);
      const double ww = 0.18 * sw, wh = 0.14 * sh;
      for (double fx : {0.25, 0.75})
        for (double fy : {a.y, b.y}) {
          const Vec2 c{tl.x + fx * sw, fy};
          dl.rect({c.x - ww / 2, c.y - wh / 2}, {c.x + ww / 2, c.y + wh / 2}, palette::kWheel);
        }
      break;
    }
    case Swatch::kBox:
    case Swatch::kShade: {
      const Vec2 a{tl.x + 0.2 * sw, tl.y + 0.1 * sh}, b{tl.x + 0.8 * sw, tl.y + 0.9 * sh};
      dl.rect(a, b, e.color);
      if (e.kind == Swatch::kBox) {
        const Vec2 r[4] = {a, {b.x, a.y}, b, {a.x, b.y}};
        dl.polyline(r, std::max(1.0, 0.6 * st.line), e.edge, true);
      }
      break;
    }
    case Swatch::kLine:
    case Swatch::kDashed: {
      const Vec2 seg[2] = {{tl.x, mid.y}, {tl.x + sw, mid.y}};
      if (e.kind == Swatch::kLine) dl.polyline(seg, e.weight * st.line, e.color);
      else dl.dashed_polyline(seg, 1.1 * st.line, e.color, 6.0 * st.ui + 3, 4.0 * st.ui + 2);
      break;
    }
    case Swatch::kCircle:
      dl.disc(mid, 0.42 * sh, e.color);
      dl.circle_outline(mid, 0.42 * sh, std::max(1.0, 0.6 * st.line), e.edge);
      break;
    case Swatch::kArrow:
      dl.arrow({tl.x, mid.y}, {tl.x + sw, mid.y}, 1.2 * st.line, 0.45 * sh + 3, e.color);
      break;
  }
}

// One obstacle as its shape (a box, a circle, a convex polygon, a wall's thick segments), filled
// and outlined. `spec` is null when the step has more obstacles than the scenario: its box then.
void draw_obstacle(DrawList& dl, const View& v, const ObstacleSpec* spec, const RecordedObstacle& ob, Rgba fill,
                   Rgba edge, double edge_width) {
  if (!spec || spec->shape.kind == ShapeSpec::Kind::kBox) {
    Vec2 q[4];
    box_px(v, ob.box, q);
    dl.convex_polygon(q, fill);
    dl.polyline(q, edge_width, edge, true);
    return;
  }
  std::vector<ShapePiece> pieces;
  shape_pieces(*spec, shape_origin_from_bounds(*spec, ob.box), pieces);
  if (spec->shape.kind == ShapeSpec::Kind::kWall) {
    // Every segment's outline first, then every fill over them: the overlapping segments at the
    // joints read as one band, outlined outside only.
    for (const ShapePiece& p : pieces) dl.polyline(to_px(v, p.polygon), edge_width, edge, true);
    for (const ShapePiece& p : pieces) dl.convex_polygon(to_px(v, p.polygon), fill);
    return;
  }
  for (const ShapePiece& p : pieces) {
    if (p.is_circle) {
      dl.disc(v.px(p.circle.c), p.circle.r * v.scale, fill);
      dl.circle_outline(v.px(p.circle.c), p.circle.r * v.scale, edge_width, edge);
    } else {
      const std::vector<Vec2> q = to_px(v, p.polygon);
      dl.convex_polygon(q, fill);
      dl.polyline(q, edge_width, edge, true);
    }
  }
}

// Where an obstacle's name goes and the room it has there, m: the box's centre and its smaller
// side; a circle's centre and 0.7 of its diameter; a polygon's vertex mean and 0.6 of its box's
// smaller side; a wall's longest segment's middle and its thickness.
void label_place(const ObstacleSpec* spec, const RecordedObstacle& ob, Vec2& at, double& room) {
  at = ob.box.c;
  room = std::min(ob.box.size.x, ob.box.size.y);
  if (!spec || spec->shape.kind == ShapeSpec::Kind::kBox) return;
  at = shape_reference_point(*spec, shape_origin_from_bounds(*spec, ob.box));
  switch (spec->shape.kind) {
    case ShapeSpec::Kind::kCircle: room = 1.4 * spec->shape.radius; break;
    case ShapeSpec::Kind::kPolygon: room *= 0.6; break;
    default: room = spec->shape.thickness; break;
  }
}

// A white panel with a thin border.
void panel(DrawList& dl, Vec2 tl, Vec2 br, const Style& st) {
  dl.rect(tl, br, kPanel);
  const Vec2 r[4] = {tl, {br.x, tl.y}, br, {tl.x, br.y}};
  dl.polyline(r, std::max(1.0, 0.5 * st.line), kPanelEdge, true);
}

}  // namespace

DrawList compose_snapshot(const SnapshotScene& scene, const RenderOptions& o) {
  DrawList dl(o.width, o.height, palette::kBackground);
  const View v = make_view(scene, o);
  const Style st = make_style(o);
  const RecordedStep& step = scene.step;
  const Plan& plan = step.plan;
  const RobotSpec& robot = scene.scenario.robot;

  // Faint metre grid (2 m or 5 m when zoomed out).
  if (o.grid) {
    double pitch = 1.0;
    while (pitch * v.scale < 24.0 && pitch < 1e12) pitch *= (pitch == 1.0 ? 2.0 : 2.5);
    const Vec2 lo = v.world({0.0, static_cast<double>(o.height)}), hi = v.world({static_cast<double>(o.width), 0.0});
    // Lines counted by an integer index (x += pitch stops advancing far from the origin), at
    // most one per 24 px, so the cost depends on the image size only.
    const double kx0 = std::ceil(lo.x / pitch), ky0 = std::ceil(lo.y / pitch);
    const double nx = std::floor(hi.x / pitch) - kx0, ny = std::floor(hi.y / pitch) - ky0;
    const double max_lines = o.width / 24.0 + o.height / 24.0 + 2.0;
    if (std::isfinite(nx) && std::isfinite(ny) && nx >= 0.0 && ny >= 0.0 && nx <= max_lines && ny <= max_lines) {
      for (int k = 0; k <= static_cast<int>(nx); ++k) {
        const double X = v.px({(kx0 + k) * pitch, 0.0}).x;
        dl.rect({X - 0.5, 0.0}, {X + 0.5, static_cast<double>(o.height)}, kGrid);
      }
      for (int k = 0; k <= static_cast<int>(ny); ++k) {
        const double Y = v.px({0.0, (ky0 + k) * pitch}).y;
        dl.rect({0.0, Y - 0.5}, {static_cast<double>(o.width), Y + 0.5}, kGrid);
      }
    }
  }

  // Reference path.
  if (o.reference_path && scene.scenario.reference_path.size() >= 2)
    dl.polyline(to_px(v, scene.scenario.reference_path), std::max(1.0, 0.8 * st.line), kReference);

  // Occluded regions (eq. occluded region): the cone between the tangent lines, beyond the
  // occluder, out to its range.
  for (const OccludedRegionRecord& r : plan.occluded_regions) {
    double lo = r.angle_lo, span = wrap_angle(r.angle_hi - r.angle_lo);
    if (span < 0.0) {
      lo = r.angle_hi;
      span = -span;
    }
    const double d = distance(r.apex, r.occluder.c);
    const double near = std::sqrt(std::max(d * d - r.occluder.r * r.occluder.r, 0.0));
    const double range = r.range > 0.0 ? r.range : scene.scenario.sensor.range;
    if (range <= near || span <= 0.0) continue;
    std::vector<Vec2> poly;
    poly.push_back(v.px(r.apex + unit(lo) * near));
    const int n = std::max(2, static_cast<int>(std::ceil(span / 0.03)));
    for (int i = 0; i <= n; ++i) poly.push_back(v.px(r.apex + unit(lo + span * i / n) * range));
    poly.push_back(v.px(r.apex + unit(lo + span) * near));
    dl.convex_polygon(poly, palette::kOccluded);
  }

  // Risk regions (eqs. centers, risk_radius), translucent in their branch's colour.
  for (const RiskRegionRecord& r : plan.risk_regions) {
    const Rgba c = palette::branch_color(r.branch);
    dl.disc(v.px(r.circle.c), r.circle.r * v.scale, with_alpha(c, 34));
    dl.circle_outline(v.px(r.circle.c), r.circle.r * v.scale, std::max(1.0, 0.6 * st.line), with_alpha(c, 170));
  }

  // Obstacles: hidden ones light grey below, visible ones dark grey.
  const auto spec_of = [&](std::size_t i) {
    return i < scene.scenario.obstacles.size() ? &scene.scenario.obstacles[i] : nullptr;
  };
  for (int pass = 0; pass < 2; ++pass)
    for (std::size_t i = 0; i < step.obstacles.size(); ++i) {
      const RecordedObstacle& ob = step.obstacles[i];
      if (ob.visible != (pass == 1)) continue;
      draw_obstacle(dl, v, spec_of(i), ob, ob.visible ? palette::kVisibleObstacle : palette::kHiddenObstacle,
                    ob.visible ? kVisibleEdge : kHiddenEdge, std::max(1.0, 0.6 * st.line));
    }

  // Obstacle names (the scenario's, e.g. "Obs3" as in the paper's Fig. 3), centred on each shape.
  if (o.obstacle_labels) {
    const double size = std::max(9.0, 0.75 * st.font);
    for (std::size_t i = 0; i < step.obstacles.size() && i < scene.scenario.obstacles.size(); ++i) {
      const std::string& name = scene.scenario.obstacles[i].name;
      const RecordedObstacle& ob = step.obstacles[i];
      const double w = DrawList::text_width(name, size);
      Vec2 at;
      double room = 0.0;
      label_place(spec_of(i), ob, at, room);
      if (name.empty() || w > 0.95 * room * v.scale) continue;  // would not fit
      const Vec2 c = v.px(at);
      const double baseline = c.y + 0.5 * (DrawList::text_ascent(size) - DrawList::text_descent(size));
      dl.text(name, {std::round(c.x - 0.5 * w), std::round(baseline)}, size,
              ob.visible ? Rgba{245, 245, 245, 255} : Rgba{105, 105, 105, 255});
    }
  }

  // Goal: tolerance circle and a cross.
  {
    const Vec2 g = v.px(robot.goal);
    const double r = std::max(robot.goal_tolerance * v.scale, 4.0 * st.ui);
    dl.circle_outline(g, r, std::max(1.0, 0.7 * st.line), kGoal);
    const double c = 0.5 * r;
    const Vec2 a1[2] = {{g.x - c, g.y - c}, {g.x + c, g.y + c}}, a2[2] = {{g.x - c, g.y + c}, {g.x + c, g.y - c}};
    dl.polyline(a1, std::max(1.0, 0.7 * st.line), kGoal);
    dl.polyline(a2, std::max(1.0, 0.7 * st.line), kGoal);
  }

  // Driven path, guidance path and point.
  if (scene.driven_path.size() >= 2) dl.polyline(to_px(v, scene.driven_path), 1.1 * st.line, palette::kDriven);
  if (plan.guidance_path.size() >= 2)
    dl.dashed_polyline(to_px(v, plan.guidance_path), 1.1 * st.line, palette::kGuidance, 6.0 * st.ui + 3,
                       4.0 * st.ui + 2);

  // Branch trajectories, each in its colour, then the shared consensus segment in green on top.
  for (std::size_t b = 0; b < plan.branches.size(); ++b) {
    std::vector<Vec2> pts;
    for (const Pose& s : plan.branches[b].states) pts.push_back(v.px(s.p));
    dl.polyline(pts, 1.3 * st.line, palette::branch_color(static_cast<int>(b)));
  }
  if (plan.consensus_steps > 0 && !plan.branches.empty()) {
    const auto& states = plan.branches[plan.executed_branch < static_cast<int>(plan.branches.size())
                                           ? std::max(plan.executed_branch, 0)
                                           : 0]
                             .states;
    std::vector<Vec2> pts;
    for (int k = 0; k <= plan.consensus_steps && k < static_cast<int>(states.size()); ++k)
      pts.push_back(v.px(states[k].p));
    dl.polyline(pts, 1.9 * st.line, palette::kConsensus);
  }
  if (plan.guidance_path.size() >= 2 || plan.guidance_point != Vec2{}) {
    if (is_finite(plan.guidance_point) && !plan.guidance_path.empty()) {
      dl.circle_outline(v.px(plan.guidance_point), 3.5 * st.ui + 2, std::max(1.0, 0.8 * st.line), palette::kGuidance);
    }
  }

  // The robot: orange body, black wheels (front ones steered), velocity arrow.
  {
    const Pose& pose = step.pose;
    const OrientedBox body{pose.p, {robot.length, robot.width}, pose.theta};
    Vec2 q[4];
    box_px(v, body, q);
    dl.convex_polygon(q, palette::kRobot);
    dl.polyline(q, std::max(1.0, 0.6 * st.line), palette::kRobotEdge, true);
    const double wheel_len = std::min(0.22 * robot.length, 0.45 * robot.wheelbase);
    const double wheel_w = 0.22 * robot.width;
    for (int axle = 0; axle < 2; ++axle) {
      const double x = (axle == 0 ? -0.5 : 0.5) * robot.wheelbase;
      const double yaw = pose.theta + (axle == 1 ? step.steer : 0.0);
      for (double side : {-1.0, 1.0}) {
        const Vec2 c = to_world(pose, {x, side * (0.5 * robot.width - 0.15 * wheel_w)});
        Vec2 w[4];
        box_px(v, OrientedBox{c, {wheel_len, wheel_w}, yaw}, w);
        dl.convex_polygon(w, palette::kWheel);
      }
    }
    if (norm(step.velocity) > 0.05)
      dl.arrow(v.px(pose.p), v.px(pose.p + step.velocity * o.velocity_arrow_s), 1.2 * st.line, 10.0 * st.ui + 4,
               palette::kDriven);
  }

  // ---- overlays, in pixels ----
  const double pad = 0.5 * st.font;
  const double asc = DrawList::text_ascent(st.font), desc = DrawList::text_descent(st.font);

  // Time, top left.
  if (o.time_label) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "t = %.1f s", step.t);
    const double size = 1.15 * st.font;
    const double w = DrawList::text_width(buf, size);
    const Vec2 tl{pad, pad};
    const double h = DrawList::text_ascent(size) + DrawList::text_descent(size) + pad;
    panel(dl, tl, {tl.x + w + pad * 2, tl.y + h}, st);
    dl.text(buf, {std::round(tl.x + pad), std::round(tl.y + 0.5 * pad + DrawList::text_ascent(size))}, size, kText);
  }

  // Scale bar, bottom left: a round length near a sixth of the width.
  if (o.scale_bar) {
    const double target = o.width / 6.0 / v.scale;
    double len = 0.1;
    for (double c : {0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0})
      if (c <= target) len = c;
    const double bar = len * v.scale, thick = std::max(2.0, 3.0 * st.ui);
    const std::string label = metres(len);
    const double lw = DrawList::text_width(label, st.font);
    const double box_w = std::max(bar, lw) + 2 * pad;
    const double box_h = asc + desc + thick + 1.5 * pad + 3 * st.ui;
    const Vec2 tl{pad, o.height - pad - box_h};
    panel(dl, tl, {tl.x + box_w, tl.y + box_h}, st);
    const double x0 = tl.x + 0.5 * (box_w - bar), y = tl.y + box_h - pad - thick;
    dl.rect({x0, y}, {x0 + bar, y + thick}, kText);
    dl.rect({x0, y - 2 * thick}, {x0 + std::max(1.0, 0.5 * thick), y + thick}, kText);
    dl.rect({x0 + bar - std::max(1.0, 0.5 * thick), y - 2 * thick}, {x0 + bar, y + thick}, kText);
    dl.text(label, {std::round(tl.x + 0.5 * (box_w - lw)), std::round(y - 2 * thick - desc - 1)}, st.font, kText);
  }

  // Legend, top right: only what this frame shows.
  if (o.legend) {
    std::vector<LegendEntry> entries;
    entries.push_back({Swatch::kRobot, palette::kRobot, palette::kRobotEdge, "robot"});
    const bool any_visible = std::any_of(step.obstacles.begin(), step.obstacles.end(), [](auto& ob) { return ob.visible; });
    const bool any_hidden = std::any_of(step.obstacles.begin(), step.obstacles.end(), [](auto& ob) { return !ob.visible; });
    if (any_visible) entries.push_back({Swatch::kBox, palette::kVisibleObstacle, kVisibleEdge, "visible obstacle"});
    if (any_hidden) entries.push_back({Swatch::kBox, palette::kHiddenObstacle, kHiddenEdge, "hidden obstacle"});
    if (!plan.occluded_regions.empty())
      entries.push_back({Swatch::kShade, with_alpha(palette::kOccluded, 90), {}, "occluded region"});
    if (!plan.risk_regions.empty()) {
      const Rgba c = palette::branch_color(plan.risk_regions.front().branch);
      entries.push_back({Swatch::kCircle, with_alpha(c, 50), with_alpha(c, 190), "risk regions (branch colour)"});
    }
    for (std::size_t b = 0; b < plan.branches.size(); ++b) {
      const std::string& label = plan.branches[b].label;
      entries.push_back({Swatch::kLine, palette::branch_color(static_cast<int>(b)), {},
                         label.empty() ? "trajectory " + std::to_string(b) : "trajectory (" + label + ")", 1.3});
    }
    if (plan.consensus_steps > 0 && !plan.branches.empty())
      entries.push_back({Swatch::kLine, palette::kConsensus, {}, "consensus segment", 1.9});
    if (plan.guidance_path.size() >= 2) entries.push_back({Swatch::kDashed, palette::kGuidance, {}, "guidance path"});
    if (scene.driven_path.size() >= 2)
      entries.push_back({Swatch::kLine, palette::kDriven, {}, "driven path", 1.1});
    char vbuf[48];
    std::snprintf(vbuf, sizeof vbuf, "velocity (%.3g s)", o.velocity_arrow_s);
    entries.push_back({Swatch::kArrow, palette::kDriven, {}, vbuf});

    // A little smaller than the other text, so it hides less.
    const double font = std::max(9.0, 0.85 * st.font);
    const double asc_l = DrawList::text_ascent(font), desc_l = DrawList::text_descent(font);
    const double row = 1.45 * font, sw = 2.2 * font, gap = 0.5 * font;
    double text_w = 0.0;
    for (const auto& e : entries) text_w = std::max(text_w, DrawList::text_width(e.label, font));
    const double box_w = pad + sw + gap + text_w + pad, box_h = pad + row * entries.size() + pad * 0.6;
    // The right-hand corner that hides less of the scene (the left ones hold the time and scale).
    std::vector<Vec2> content;
    {
      Vec2 q[4];
      box_px(v, OrientedBox{step.pose.p, {robot.length, robot.width}, step.pose.theta}, q);
      for (int k = 0; k < 8; ++k) content.push_back(q[k % 4]);  // the robot counts double
      for (const RecordedObstacle& ob : step.obstacles) {
        box_px(v, ob.box, q);
        content.insert(content.end(), q, q + 4);
        content.push_back(v.px(ob.box.c));
      }
      for (const PlannedTrajectory& b : plan.branches)
        for (const Pose& s : b.states) content.push_back(v.px(s.p));
    }
    const auto hidden = [&](Vec2 tl) {
      return std::count_if(content.begin(), content.end(), [&](Vec2 p) {
        return p.x >= tl.x && p.x <= tl.x + box_w && p.y >= tl.y && p.y <= tl.y + box_h;
      });
    };
    Vec2 tl{o.width - pad - box_w, pad};
    const Vec2 bottom{o.width - pad - box_w, o.height - pad - box_h};
    if (hidden(bottom) < hidden(tl)) tl = bottom;
    panel(dl, tl, {tl.x + box_w, tl.y + box_h}, st);
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const double y = tl.y + pad + row * i;
      draw_swatch(dl, entries[i], {tl.x + pad, y + 0.15 * row}, sw, 0.7 * row, st);
      const double baseline = y + 0.5 * row + 0.5 * (asc_l - desc_l);
      dl.text(entries[i].label, {std::round(tl.x + pad + sw + gap), std::round(baseline)}, font, kText);
    }
  }
  return dl;
}

}  // namespace occnav
