// The frame the lateral metrics are measured in: the reference path with its corners rounded.
//
// A polyline's tangent jumps at every corner, and so does the projection of a point inside a
// corner (from the end of one leg to the middle of the next). Lateral velocity measured against
// that tangent jumps with it: a robot driving smoothly around an L-shaped route would report a
// lateral acceleration of tens of m/s² at the corner, which is the frame's, not the robot's.
//
// PathFrame replaces each corner by a circular arc (a fillet) of radius `corner_radius`, tangent
// to both legs; where a leg is too short for that radius, the arc starts at the leg's middle and
// its radius shrinks to fit. The closest point of this rounded path is unique and moves
// continuously for every point nearer to the path than the arcs' radius, so its tangent turns
// smoothly. On a straight path, or on a straight part away from the corners, the tangent is the
// leg's unit direction exactly (the same double values project_on_path gives), so straight-route
// metrics are bit-for-bit those of the polyline frame.
#pragma once

#include <vector>

#include "occnav/core/geometry.hpp"

namespace occnav {

class PathFrame {
 public:
  // Corner arcs of radius 2 m: larger than the turning radius of every robot in the shipped
  // scenes, and small beside their leg lengths.
  static constexpr double kDefaultCornerRadius = 2.0;

  PathFrame() = default;
  explicit PathFrame(const std::vector<Vec2>& path, double corner_radius = kDefaultCornerRadius);

  // Unit tangent of the rounded path at the point closest to `p` ((1, 0) for a path of fewer
  // than two distinct points). The end legs extend past the path's ends.
  Vec2 tangent(Vec2 p) const;

  // The rounded path as a polyline: each leg's ends, and each arc drawn as chords spanning at most
  // `max_chord_angle` rad (its ends are the legs' ends exactly). Repeated points are dropped; empty
  // for a path of fewer than two distinct points. A reversal (a turn of π) is cut where the
  // shorter leg's half ends, as the fillet rule above does.
  std::vector<Vec2> polyline(double max_chord_angle) const;

 private:
  struct Leg {  // a straight piece between two arcs (or the path's ends)
    Vec2 a, b, t;
    double len = 0.0;
    bool open_start = false, open_end = false;  // extends past the path's first / last point
    int arc_after = -1;                         // index into arcs_ of the fillet after it, or −1
  };
  struct Arc {
    Vec2 centre, from, to;  // from / to: the radial directions (unit) at the arc's ends
    double radius = 0.0;
    double turn = 1.0;  // +1 counter-clockwise (left turn), −1 clockwise
  };
  std::vector<Leg> legs_;
  std::vector<Arc> arcs_;
};

}  // namespace occnav
