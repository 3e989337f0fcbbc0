#include "occnav/render/obstacle_shape.hpp"

namespace occnav {

Pose shape_origin_from_bounds(const ObstacleSpec& o, const OrientedBox& bounds) {
  Vec2 offset, size;
  shape_local_bounds(o.shape, o.box.size, offset, size);
  // shape_bounds puts the box centre at to_world(origin, offset), with the origin's yaw.
  return {bounds.c - rotate(offset, bounds.yaw), bounds.yaw};
}

void shape_pieces_in_bounds_frame(const ObstacleSpec& o, std::vector<ShapePiece>& out) {
  Vec2 offset, size;
  shape_local_bounds(o.shape, o.box.size, offset, size);
  shape_pieces(o, Pose{-offset, 0.0}, out);
}

}  // namespace occnav
