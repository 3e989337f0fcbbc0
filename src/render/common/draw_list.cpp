#include "occnav/render/draw_list.hpp"

#include <algorithm>
#include <cmath>

#include "font.hpp"

namespace occnav {

namespace {

// Segments used for a full circle of radius r px: enough that the chord error stays under
// ~0.15 px, at least 16.
int circle_segments(double r) {
  const double n = kPi / std::acos(std::max(-1.0, 1.0 - 0.15 / std::max(r, 0.5)));
  return std::clamp(static_cast<int>(std::ceil(n)), 16, 256);
}

// Clips the segment a–b to the box [lo, hi] (Liang–Barsky); false when nothing of it is inside or
// a point is not finite.
bool clip_segment(Vec2& a, Vec2& b, Vec2 lo, Vec2 hi) {
  if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y)) return false;
  double t0 = 0.0, t1 = 1.0;
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a.x - lo.x, hi.x - a.x, a.y - lo.y, hi.y - a.y};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return false;
      continue;
    }
    const double r = q[k] / p[k];
    if (p[k] < 0.0) t0 = std::max(t0, r);
    else t1 = std::min(t1, r);
    if (t0 > t1) return false;
  }
  const Vec2 a0 = a;
  if (t1 < 1.0) b = {a0.x + t1 * dx, a0.y + t1 * dy};
  if (t0 > 0.0) a = {a0.x + t0 * dx, a0.y + t0 * dy};
  return true;
}

}  // namespace

void DrawList::push(const DrawVertex& v, bool text) {
  if (batches_.empty() || batches_.back().text != text)
    batches_.push_back({text, static_cast<std::uint32_t>(vertices_.size()), 0});
  vertices_.push_back(v);
  ++batches_.back().count;
}

void DrawList::triangle(Vec2 a, Vec2 b, Vec2 c, Rgba color) {
  for (Vec2 p : {a, b, c}) push({static_cast<float>(p.x), static_cast<float>(p.y), 0.f, 0.f, color}, false);
}

void DrawList::convex_polygon(std::span<const Vec2> pts, Rgba color) {
  for (std::size_t i = 1; i + 1 < pts.size(); ++i) triangle(pts[0], pts[i], pts[i + 1], color);
}

void DrawList::rect(Vec2 tl, Vec2 br, Rgba color) {
  triangle(tl, {br.x, tl.y}, br, color);
  triangle(tl, br, {tl.x, br.y}, color);
}

void DrawList::disc(Vec2 c, double r, Rgba color) {
  const int n = circle_segments(r);
  Vec2 prev = c + Vec2{r, 0.0};
  for (int i = 1; i <= n; ++i) {
    const Vec2 p = c + unit(2.0 * kPi * i / n) * r;
    triangle(c, prev, p, color);
    prev = p;
  }
}

void DrawList::polyline(std::span<const Vec2> pts_in, double width, Rgba color, bool closed) {
  // Drop repeated points: they have no direction.
  std::vector<Vec2> pts;
  pts.reserve(pts_in.size());
  for (Vec2 p : pts_in)
    if (pts.empty() || squared_norm(p - pts.back()) > 1e-8) pts.push_back(p);
  if (closed && pts.size() > 2 && squared_norm(pts.front() - pts.back()) <= 1e-8) pts.pop_back();
  const std::size_t n = pts.size();
  if (n < 2) return;
  const double hw = 0.5 * width;
  // Offset of each vertex: the mitre of its two segments' normals, limited to 3 half widths.
  auto seg_normal = [&](std::size_t i) {  // normal of segment i → i+1
    const Vec2 d = pts[(i + 1) % n] - pts[i];
    return perp(d / norm(d));
  };
  std::vector<Vec2> offset(n);
  for (std::size_t i = 0; i < n; ++i) {
    const bool has_prev = closed || i > 0;
    const bool has_next = closed || i + 1 < n;
    const Vec2 n_prev = has_prev ? seg_normal((i + n - 1) % n) : seg_normal(i);
    const Vec2 n_next = has_next ? seg_normal(i) : n_prev;
    Vec2 m = n_prev + n_next;
    const double len = norm(m);
    if (len < 1e-6) {
      offset[i] = n_next * hw;
      continue;
    }
    m = m / len;
    const double c = std::max(dot(m, n_next), 1.0 / 3.0);
    offset[i] = m * (hw / c);
  }
  const std::size_t segs = closed ? n : n - 1;
  for (std::size_t i = 0; i < segs; ++i) {
    const std::size_t j = (i + 1) % n;
    const Vec2 a0 = pts[i] + offset[i], a1 = pts[i] - offset[i];
    const Vec2 b0 = pts[j] + offset[j], b1 = pts[j] - offset[j];
    triangle(a0, a1, b1, color);
    triangle(a0, b1, b0, color);
  }
}

void DrawList::dashed_polyline(std::span<const Vec2> pts, double width, Rgba color, double dash, double gap) {
  std::vector<Vec2> piece;
  bool on = true;
  double left = dash;  // length left in the current dash or gap, px
  // Only the part of each segment near the image is dashed, so the number of dashes is bounded
  // by the image size however far the points lie outside it (a huge zoom, a far pose).
  const double margin = 2.0 * (dash + gap) + width + 2.0;
  const Vec2 box_lo{-margin, -margin}, box_hi{width_ + margin, height_ + margin};
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    Vec2 a = pts[i];
    Vec2 b = pts[i + 1];
    if (!clip_segment(a, b, box_lo, box_hi)) {
      if (on && piece.size() >= 2) polyline(piece, width, color);
      piece.clear();
      continue;
    }
    if (!(a.x == pts[i].x && a.y == pts[i].y) && on && !piece.empty()) {
      if (piece.size() >= 2) polyline(piece, width, color);
      piece.clear();
    }
    double seg = distance(a, b);
    if (on && piece.empty()) piece.push_back(a);
    while (seg > left) {
      const Vec2 cut = a + (b - a) * (left / seg);
      if (on) {
        piece.push_back(cut);
        polyline(piece, width, color);
        piece.clear();
      } else {
        piece.push_back(cut);
      }
      seg -= left;
      a = cut;
      on = !on;
      left = on ? dash : gap;
      if (!on) piece.clear();
    }
    left -= seg;
    if (on) piece.push_back(b);
    if (!(b.x == pts[i + 1].x && b.y == pts[i + 1].y)) {  // left the image: end the piece here
      if (on && piece.size() >= 2) polyline(piece, width, color);
      piece.clear();
    }
  }
  if (on && piece.size() >= 2) polyline(piece, width, color);
}

void DrawList::circle_outline(Vec2 c, double r, double width, Rgba color) {
  const int n = circle_segments(r);
  std::vector<Vec2> pts(n);
  for (int i = 0; i < n; ++i) pts[i] = c + unit(2.0 * kPi * i / n) * r;
  polyline(pts, width, color, true);
}

void DrawList::arrow(Vec2 from, Vec2 to, double width, double head, Rgba color) {
  const double len = distance(from, to);
  if (len < 1e-6) return;
  const Vec2 d = (to - from) / len;
  head = std::min(head, 0.6 * len);
  const Vec2 base = to - d * head;
  const Vec2 shaft[2] = {from, base + d * (0.2 * head)};
  polyline(shaft, width, color);
  const Vec2 side = perp(d) * (0.45 * head);
  triangle(to, base + side, base - side, color);
}

double DrawList::text(std::string_view s, Vec2 origin, double size, Rgba color) {
  using namespace render_detail;
  const double k = size / kFontAtlas.pixel_size;
  const float iw = 1.0f / static_cast<float>(kFontAtlas.width);
  const float ih = 1.0f / static_cast<float>(kFontAtlas.height);
  double pen = origin.x;
  for (std::size_t i = 0; i < s.size();) {
    const GlyphInfo& g = glyph(next_codepoint(s.data(), s.size(), i));
    if (g.w > 0 && g.h > 0) {
      const auto x0 = static_cast<float>(pen + g.bearing_x * k);
      const auto y0 = static_cast<float>(origin.y - g.bearing_y * k);
      const auto x1 = static_cast<float>(x0 + g.w * k);
      const auto y1 = static_cast<float>(y0 + g.h * k);
      const float u0 = g.x * iw, v0 = g.y * ih, u1 = (g.x + g.w) * iw, v1 = (g.y + g.h) * ih;
      const DrawVertex q[4] = {{x0, y0, u0, v0, color}, {x1, y0, u1, v0, color},
                               {x1, y1, u1, v1, color}, {x0, y1, u0, v1, color}};
      for (int idx : {0, 1, 2, 0, 2, 3}) push(q[idx], true);
    }
    pen += g.advance / 64.0 * k;
  }
  return pen - origin.x;
}

double DrawList::text_width(std::string_view s, double size) {
  using namespace render_detail;
  double w = 0.0;
  for (std::size_t i = 0; i < s.size();) w += glyph(next_codepoint(s.data(), s.size(), i)).advance / 64.0;
  return w * size / kFontAtlas.pixel_size;
}

double DrawList::text_ascent(double size) {
  return render_detail::kFontAtlas.ascender * size / render_detail::kFontAtlas.pixel_size;
}
double DrawList::text_descent(double size) {
  return render_detail::kFontAtlas.descender * size / render_detail::kFontAtlas.pixel_size;
}

}  // namespace occnav
