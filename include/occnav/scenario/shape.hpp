// Geometry of obstacle shapes (format 2): a shape is split into convex pieces in the world frame
// (a box, a circle, a convex polygon, or one box per wall segment), which the simulator turns into
// Box2D fixtures, the checks into overlap and distance tests, perception into sight-line targets
// and the planners into circle covers (box_cover of each piece's bounding box).
#pragma once

#include <vector>

#include "occnav/core/geometry.hpp"
#include "occnav/scenario/scenario.hpp"

namespace occnav {

// One convex piece of an obstacle, world frame.
struct ShapePiece {
  bool is_circle = false;
  Circle circle;                // when is_circle
  std::vector<Vec2> polygon;    // otherwise: convex, counter-clockwise (a box: its 4 corners)
  OrientedBox box;              // the piece's bounding box (a circle: the square around it)
  double bound_r = 0.0;         // radius of the circle around box.c containing the piece
};

// The obstacle's origin pose in the file: centre (box) or origin (other shapes) and yaw.
inline Pose obstacle_origin(const ObstacleSpec& o) { return {o.box.c, o.box.yaw}; }

// Pieces of obstacle `o` with its origin at `at` (appended to `out` after clearing it).
void shape_pieces(const ObstacleSpec& o, const Pose& at, std::vector<ShapePiece>& out);
// Bounding box of the shape with its origin at `at`: axis-aligned in the obstacle's frame. A box
// shape gives {at.p, o.box.size, at.theta}.
OrientedBox shape_bounds(const ObstacleSpec& o, const Pose& at);
// Extents of the shape in its own frame: centre offset from the origin and full size (what the
// loader stores in `o.box.size` for a non-box shape).
void shape_local_bounds(const ShapeSpec& shape, Vec2 box_size, Vec2& offset, Vec2& size);
// The point the centre visibility rule aims at (see VisibilityRule), world frame.
Vec2 shape_reference_point(const ObstacleSpec& o, const Pose& at);
// Sight-line targets of the boundary visibility rule: every polygon piece's vertices and edge
// midpoints and 8 points around every circle, each pulled 2% toward its piece's centre so that
// the ray to it meets the piece (a wall: its segments' end and middle points on the axis).
void shape_boundary_samples(const ObstacleSpec& o, const Pose& at, std::vector<Vec2>& out);

// Tests against a set of pieces (touching counts as overlap).
bool pieces_contain(const std::vector<ShapePiece>& pieces, Vec2 p);
double pieces_point_distance(const std::vector<ShapePiece>& pieces, Vec2 p);
bool pieces_overlap_box(const std::vector<ShapePiece>& pieces, const OrientedBox& box);
double pieces_box_distance(const std::vector<ShapePiece>& pieces, const OrientedBox& box);

// Convex polygon helpers (vertices in order, either orientation unless stated).
double polygon_signed_area(const std::vector<Vec2>& v);  // > 0 counter-clockwise
// True when the polygon is strictly convex and counter-clockwise (no three collinear vertices).
bool polygon_is_convex_ccw(const std::vector<Vec2>& v);
bool convex_contains(const std::vector<Vec2>& ccw, Vec2 p);
// Convex hull, counter-clockwise, collinear points dropped (Andrew's monotone chain).
std::vector<Vec2> convex_hull(std::vector<Vec2> points);

}  // namespace occnav
