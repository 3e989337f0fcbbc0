// Obstacle shapes for drawing. A recorded step keeps each obstacle's bounding box (the
// simulator's shape_bounds: centred on the shape's extents, turned by the obstacle's yaw); the
// snapshots and the replay draw the shape itself, found again from that box.
#pragma once

#include <vector>

#include "occnav/scenario/shape.hpp"

namespace occnav {

// The origin pose of obstacle `o` whose bounding box, as shape_bounds(o, origin) gives it, is
// `bounds` (a box shape: its centre and yaw).
Pose shape_origin_from_bounds(const ObstacleSpec& o, const OrientedBox& bounds);

// The shape's convex pieces (shape_pieces) placed in the frame of its bounding box: the box's
// centre at (0, 0), its yaw 0. A piece at point q of that frame is at
// bounds.c + rotate(q, bounds.yaw) in the world.
void shape_pieces_in_bounds_frame(const ObstacleSpec& o, std::vector<ShapePiece>& out);

}  // namespace occnav
