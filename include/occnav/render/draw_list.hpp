// A renderer-independent list of coloured triangles and text quads in pixel coordinates
// (x right, y down, origin at the image's top-left corner). The scene code turns a recorded step
// into a DrawList; a Renderer back end only has to rasterise triangles, some of them textured
// with the glyph atlas. Later primitives are drawn over earlier ones, alpha-blended.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "occnav/core/geometry.hpp"
#include "occnav/render/image.hpp"

namespace occnav {

struct DrawVertex {
  float x = 0.0f, y = 0.0f;  // px
  float u = 0.0f, v = 0.0f;  // glyph-atlas texture coordinates (text batches only)
  Rgba color;
};

// A run of consecutive triangles with the same kind.
struct DrawBatch {
  bool text = false;         // textured with the glyph atlas (alpha = coverage × colour alpha)
  std::uint32_t first = 0;   // first vertex
  std::uint32_t count = 0;   // vertex count, a multiple of 3
};

class DrawList {
 public:
  DrawList(int width, int height, Rgba background) : width_(width), height_(height), background_(background) {}

  int width() const { return width_; }
  int height() const { return height_; }
  Rgba background() const { return background_; }
  const std::vector<DrawVertex>& vertices() const { return vertices_; }
  const std::vector<DrawBatch>& batches() const { return batches_; }

  void triangle(Vec2 a, Vec2 b, Vec2 c, Rgba color);
  // Filled convex polygon (fan from its first vertex).
  void convex_polygon(std::span<const Vec2> pts, Rgba color);
  void rect(Vec2 top_left, Vec2 bottom_right, Rgba color);
  void disc(Vec2 c, double r, Rgba color);
  // A stroked polyline `width` px wide with mitred joins (limited), optionally closed.
  void polyline(std::span<const Vec2> pts, double width, Rgba color, bool closed = false);
  // The same, cut into dashes of `dash` px separated by `gap` px.
  void dashed_polyline(std::span<const Vec2> pts, double width, Rgba color, double dash, double gap);
  void circle_outline(Vec2 c, double r, double width, Rgba color);
  // An arrow from `from` to `to` with a filled head `head` px long.
  void arrow(Vec2 from, Vec2 to, double width, double head, Rgba color);

  // Text in DejaVu Sans, `size` px em, left end of the baseline at `origin`. UTF-8; glyphs outside
  // the built-in set are drawn as '?'. Returns the advance (text width), px.
  double text(std::string_view utf8, Vec2 origin, double size, Rgba color);
  // Width of `utf8` at `size` px, px (no drawing).
  static double text_width(std::string_view utf8, double size);
  // Ascent and descent of the font at `size` px (both positive), px.
  static double text_ascent(double size);
  static double text_descent(double size);

 private:
  void push(const DrawVertex& v, bool text);

  int width_, height_;
  Rgba background_;
  std::vector<DrawVertex> vertices_;
  std::vector<DrawBatch> batches_;
};

}  // namespace occnav
