// Small geometric value types shared by every layer: 2-D vectors, poses, circles and oriented
// boxes. World frame: x forward along the usual route, y to the left, angles counter-clockwise
// in radians. Everything here is a plain value with no invariants beyond what the comment says.
#pragma once

#include <cmath>
#include <numbers>

namespace occnav {

inline constexpr double kPi = std::numbers::pi;

// A point or a vector in the plane, metres (or m/s, m/s² where the name says so).
struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  constexpr Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  constexpr Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  constexpr Vec2 operator-() const { return {-x, -y}; }
  constexpr Vec2 operator*(double s) const { return {x * s, y * s}; }
  constexpr Vec2 operator/(double s) const { return {x / s, y / s}; }
  constexpr Vec2& operator+=(Vec2 o) { x += o.x; y += o.y; return *this; }
  constexpr Vec2& operator-=(Vec2 o) { x -= o.x; y -= o.y; return *this; }
  constexpr bool operator==(const Vec2&) const = default;
};
constexpr Vec2 operator*(double s, Vec2 v) { return v * s; }
constexpr double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
constexpr double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double norm(Vec2 a) { return std::hypot(a.x, a.y); }
constexpr double squared_norm(Vec2 a) { return a.x * a.x + a.y * a.y; }
inline double distance(Vec2 a, Vec2 b) { return norm(a - b); }
// Unit vector at angle `a` (rad).
inline Vec2 unit(double a) { return {std::cos(a), std::sin(a)}; }
// `v` rotated counter-clockwise by `a` (rad).
inline Vec2 rotate(Vec2 v, double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}
// Left normal (v rotated by +90°).
constexpr Vec2 perp(Vec2 v) { return {-v.y, v.x}; }
inline bool is_finite(Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }

// Wraps an angle to (-π, π].
inline double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * kPi);
  return a <= -kPi ? a + 2.0 * kPi : a;
}

// Planar pose: position (m) and heading θ (rad).
struct Pose {
  Vec2 p;
  double theta = 0.0;
  constexpr bool operator==(const Pose&) const = default;
};

// World point of a point given in the frame of `pose`.
inline Vec2 to_world(const Pose& pose, Vec2 p_body) { return pose.p + rotate(p_body, pose.theta); }
// Point of the frame of `pose` for a world point.
inline Vec2 to_body(const Pose& pose, Vec2 p_world) { return rotate(p_world - pose.p, -pose.theta); }

// Circle: centre (m) and radius (m).
struct Circle {
  Vec2 c;
  double r = 0.0;
};

// Rectangle of full size `size` (m) centred at `c`, rotated by `yaw` (rad).
struct OrientedBox {
  Vec2 c;
  Vec2 size;        // full extents along the box's own x and y, m
  double yaw = 0.0; // rad

  Vec2 half() const { return size * 0.5; }
  // Radius of the smallest circle around the box centre that contains it (half diagonal), m.
  double bounding_radius() const { return 0.5 * std::hypot(size.x, size.y); }
  Circle bounding_circle() const { return {c, bounding_radius()}; }
  // The four corners, counter-clockwise from (+x, +y) of the box frame.
  void corners(Vec2 out[4]) const {
    const Vec2 h = half();
    const Vec2 local[4] = {{h.x, h.y}, {-h.x, h.y}, {-h.x, -h.y}, {h.x, -h.y}};
    for (int i = 0; i < 4; ++i) out[i] = c + rotate(local[i], yaw);
  }
  // True when `p` lies inside or on the box.
  bool contains(Vec2 p) const {
    const Vec2 q = rotate(p - c, -yaw);
    const Vec2 h = half();
    return std::abs(q.x) <= h.x && std::abs(q.y) <= h.y;
  }
  // Euclidean distance from `p` to the box (0 inside), m.
  double distance_to(Vec2 p) const {
    const Vec2 q = rotate(p - c, -yaw);
    const Vec2 h = half();
    const double dx = std::max(std::abs(q.x) - h.x, 0.0);
    const double dy = std::max(std::abs(q.y) - h.y, 0.0);
    return std::hypot(dx, dy);
  }
};

// True when two oriented boxes overlap (separating-axis test; touching counts as overlap).
bool boxes_overlap(const OrientedBox& a, const OrientedBox& b);
// Smallest distance between two oriented boxes, 0 when they overlap, m.
double box_distance(const OrientedBox& a, const OrientedBox& b);
// Distance from point `p` to segment [a, b], m.
double point_segment_distance(Vec2 p, Vec2 a, Vec2 b);
// True when segment [a, b] intersects the circle.
bool segment_hits_circle(Vec2 a, Vec2 b, const Circle& c);
// The parameter interval [t0, t1] of the line o + t·d inside the box (slab test in the box
// frame); false, with t0 > t1, when the line misses it. d need not be a unit vector.
bool line_box_interval(Vec2 o, Vec2 d, const OrientedBox& box, double& t0, double& t1);

}  // namespace occnav
