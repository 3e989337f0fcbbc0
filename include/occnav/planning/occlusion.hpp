// Occluded regions (paper Section IV-A-1, eqs. m1/m2 and occluded region) and visibility queries.
//
// For a visible obstacle with bounding circle (centre at distance d from the robot, radius r),
// the occluded region is the cone between the two tangent lines drawn from the robot's centre to
// the circle, behind the obstacle. The paper writes the tangent lines as y = m1·x and y = m2·x in
// the body frame (eq. m1/m2); those slopes are singular when a tangent is vertical in the body
// frame (x_rel² = r²) and their direction vector (1, m)/√(1+m²) points the wrong way for a tangent
// with negative body-frame x. We therefore carry the same lines as ANGLES,
//
//     β = atan2(y_rel, x_rel),  α = asin(r / d),  tangent angles β + α (line 1, slope m1) and
//     β − α (line 2, slope m2),
//
// which are regular everywhere d > r, and provide the paper's slopes only for testing.
//
// Selection rule (select_occluded_regions): among the visible obstacles, an obstacle makes a
// candidate region when
//   (a) the robot is outside its bounding circle (d > r + kInsideTolerance; otherwise there is no
//       cone, the robot is in collision with the circle and the obstacle constraint handles it),
//   (b) the shadow starts within sensor range (tangent length √(d² − r²) < sensor.range), so it
//       hides something the robot could otherwise have seen, and
//   (c) its cone [β − α, β + α] overlaps the field of view [−fov/2, fov/2] around the heading
//       (the area ahead; always true for obstacles visible under Assumption 1, checked anyway).
// Candidates are ordered by centre distance d (ties: smaller obstacle id, then index), and the
// first `max_regions` are kept (paper: the two nearest occluded regions).
#pragma once

#include <optional>
#include <vector>

#include "occnav/core/geometry.hpp"
#include "occnav/planning/observation.hpp"
#include "occnav/scenario/scenario.hpp"

namespace occnav {

// Robot centres closer than r + kInsideTolerance to an occluder's centre count as inside it, m.
inline constexpr double kInsideTolerance = 1e-9;

// The two tangent lines from the robot to one circle, in the robot's body frame.
struct TangentLines {
  double bearing = 0.0;         // β = atan2(y_rel, x_rel), body frame, rad
  double half_angle = 0.0;      // α = asin(r / d), rad (π/2 when d ≤ r)
  double angle[2] = {0.0, 0.0}; // [0] = β + α (slope m1), [1] = β − α (slope m2), body frame, rad
  double distance = 0.0;        // d = ‖(x_rel, y_rel)‖, m
  double length = 0.0;          // √(d² − r²): robot centre to each tangent point, m (0 if d ≤ r)
  bool robot_inside = false;    // d ≤ r + kInsideTolerance: no cone exists
};

// Tangent lines from the origin to a circle of radius `r` centred at `rel_body` (body frame).
// Always finite; when the origin is inside the circle, `robot_inside` is set, α = π/2 and
// length = 0.
TangentLines tangent_lines(Vec2 rel_body, double r);

// The paper's slopes, eq. (m1/m2): m1 = (x·y + r·√(x²+y²−r²)) / (x² − r²), m2 likewise with −.
// m1 = tan(β + α), m2 = tan(β − α). Returns nullopt when x² − r² is (near) zero (a vertical
// tangent, |x² − r²| ≤ 1e-12) or the origin is inside the circle. For tests and documentation
// only; the planner uses the angles.
struct PaperSlopes {
  double m1 = 0.0;
  double m2 = 0.0;
};
std::optional<PaperSlopes> paper_slopes(Vec2 rel_body, double r);

// The paper's set membership, eq. (occluded region): A·x < 0 with A = [−m1 1; m2 −1; −1 0],
// i.e. m2·x < y < m1·x and x > 0, for a body-frame point. Valid only when both tangents point
// forward (x_rel > r); the exact test is point_in_occluded_region().
bool paper_region_contains(const PaperSlopes& m, Vec2 p_body);

// One occluded region: apex at the robot, bounded by two tangent lines, behind the occluder.
struct OccludedRegion {
  int obstacle_index = -1;     // index into Observation::obstacles
  int obstacle_id = -1;        // VisibleObstacle::id
  // Which piece of the obstacle the occluder circle is: 2·part + end, with part the index into
  // VisibleObstacle::parts (0 for a box) and end 0 for the first cover piece (or the bounding
  // circle of a square), 1 for the last. With obstacle_id, the region's identity across steps.
  int piece = 0;
  Circle occluder;             // occluder's bounding circle, world frame (r = r_obs)
  Vec2 apex;                   // robot centre p = (p_x, p_y), world frame
  double robot_heading = 0.0;  // θ used for the body frame (the paper's R), rad
  TangentLines lines;          // body frame
  Vec2 direction[2];           // world unit vectors along tangent lines 1 and 2 (R·[cos; sin])
  Vec2 tangent_point[2];       // world tangent points, apex + length·direction[j]
  // Line j bounds the shadow of the whole obstacle. Always both for a box that is its bounding
  // circle's only cover circle (a square); for an elongated box each end piece of its cover
  // (box_cover) gives a region whose line is kept only when the whole box lies on the cone side
  // of it: that line is a true edge of the box's shadow, the other runs along the box.
  bool line_used[2] = {true, true};
  // Hiding room (hiding_room.hpp), filled by keep_regions_with_room: per line, the distance from
  // the apex of the first point where a hidden obstacle's centre can be (−1: none) and where the
  // line enters a visible obstacle (the search ends there). room_known is false until then.
  // The rays searched: for an obstacle that is a box, the true edges of its shadow (from the
  // apex through the box's outermost corners on each side); otherwise the tangent lines.
  bool room_known = false;
  Vec2 room_dir[2];
  double room_start[2] = {0.0, 0.0};  // distance from the apex to the corner (or tangent point), m
  double room_first[2] = {-1.0, -1.0};
  double room_stop[2] = {0.0, 0.0};

  // World angle of tangent line j (θ + lines.angle[j]), wrapped to (−π, π], rad.
  double world_angle(int j) const { return wrap_angle(robot_heading + lines.angle[j]); }
};

// Circles whose union contains `box`, along its long axis: one circle of radius `bound_r` (the
// bounding circle) when the box is at most as long as it is wide (a square, as the paper's
// blocks); otherwise n = ⌈long half-extent / short half-extent⌉ equal pieces along the long
// axis, each covered by the circle through its corners (radius hypot(long/n, short) ≤ √2·short
// half-extent), so a 30 m × 0.5 m wall becomes 60 circles of 0.35 m instead of one of 15 m.
// Ordered along the long axis; `out` is cleared. The occluded regions use these pieces (their
// two end pieces bound the box's shadow).
void box_pieces(const OrientedBox& box, double bound_r, std::vector<Circle>& out);

// How far a cover circle may reach past the box's faces before box_cover splits the box into a
// grid instead of the long-axis pieces, m.
inline constexpr double kCoverReach = 0.5;
// Most cells of a grid cover (a larger box keeps a coarser grid, reaching further out).
inline constexpr int kCoverMaxCells = 4096;
// Which cells of a grid cover are returned: the ring along the faces (enough to keep a path
// that starts outside the box out of it: the solver's constraints), or every cell (a point test
// inside the box too: the guidance's free-space test).
enum class CoverFill { kRing, kFull };

// Circles whose union contains the band along the faces of `box` (with CoverFill::kFull, the whole
// box), each reaching at most kCoverReach past the faces when the grid is used. When the circles
// of box_pieces reach at most kCoverReach past the faces (squares up to 2.41 m, walls, boards,
// cars), they are the cover. Otherwise (buildings, thick slabs, large squares: two pieces of a
// 14.5 × 11.8 m building are circles of 6.9 m reaching 3.3 m past its ends) the box is split into
// nx × ny cells, starting from nx = ⌈hx / c⌉, ny = ⌈hy / c⌉ with c = kCoverReach / (√2 − 1) (a
// square cell of half-size c reaches exactly kCoverReach), and the axis of the larger cell
// half-size is split once more while the circle through a cell's corners, radius
// r = hypot(hx/nx, hy/ny), reaches r − min(hx/nx, hy/ny) > kCoverReach past a face; each cell's
// circle is returned, x-major from the box's (−hx, −hy) corner, only the boundary cells with
// kRing. The ring is 2·min(hx/nx, hy/ny) thick at least, so a path sampled at steps shorter than
// that cannot cross it.
void box_cover(const OrientedBox& box, double bound_r, std::vector<Circle>& out, CoverFill fill = CoverFill::kRing);
// Circles whose union contains a visible obstacle: box_cover of its box, or, for another shape,
// box_cover of each of its parts in order (a circle part is its own single circle). `out` is
// cleared.
void obstacle_cover(const VisibleObstacle& o, std::vector<Circle>& out, CoverFill fill = CoverFill::kRing);

// Builds the region for one circle seen from `robot` (whatever the selection rule says).
// Precondition for a meaningful cone: !tangent_lines(...).robot_inside; otherwise the region is
// returned with lines.robot_inside set and contains no point.
OccludedRegion make_occluded_region(const Pose& robot, const Circle& occluder, int obstacle_index = -1,
                                    int obstacle_id = -1);

// Fills `out` (cleared first, capacity reused) with the nearest `max_regions` occluded regions of
// the observation's visible obstacles under the selection rule above (paper: max_regions = 2).
void select_occluded_regions(const Observation& obs, int max_regions, std::vector<OccludedRegion>& out);
// Convenience form that allocates.
std::vector<OccludedRegion> select_occluded_regions(const Observation& obs, int max_regions);

// True when the world point lies in the region: inside the angular cone [β − α, β + α] around the
// occluder AND the segment from the apex to the point meets the occluder's circle (so the point
// is behind the near arc, or inside the circle itself). False for a region with robot_inside.
bool point_in_occluded_region(const OccludedRegion& region, Vec2 p_world);

// True when the point is within the sensor's range (‖p − robot‖ ≤ range) and field of view
// (|wrap(atan2 − θ)| ≤ fov/2) and the segment from the robot's centre to it touches no visible
// obstacle's bounding circle (Assumption 1's ray test, with circles; an obstacle of another
// shape: any of its parts' circles). A point inside a visible
// obstacle's circle is therefore not visible. `ignore_id` (≥ 0) skips the obstacle with that id,
// e.g. to ask whether an obstacle's own centre is visible.
bool is_point_visible(const Pose& robot, const SensorSpec& sensor, const std::vector<VisibleObstacle>& obstacles,
                      Vec2 p_world, int ignore_id = -1);

}  // namespace occnav
