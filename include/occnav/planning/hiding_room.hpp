// Hiding room along the tangent lines of an occluded region: where the centre of a hidden
// obstacle can actually be, given the obstacles the robot sees.
//
// Eq. (centers) puts the first risk circle of a line at the tangent point, as if a hidden
// obstacle's centre could sit right there. In an obstacle-dense place it often cannot: the
// tangent point lies on the occluder's bounding circle (a hidden obstacle centred there would
// overlap the occluder), and behind a block of a row the line runs through gaps narrower than any
// hidden obstacle and then into the next block. The risk regions then close a lane through which
// no hidden obstacle can come.
//
// The rays: a point on the tangent line of the occluder's bounding circle is not hidden by the
// occluder's box (the line misses the box), so for a box the search runs along the true edges of
// its shadow instead, the rays from the robot through the box's outermost corners (set by
// keep_regions_with_room in OccludedRegion::room_dir / room_start); for other shapes along the
// tangent lines.
//
// A hidden obstacle is assumed to contain a disc of radius r_in around its centre (its inscribed
// radius: the paper assumes hidden obstacles as large as the occluder, so by default r_in is the
// occluder's inscribed radius). Its centre can be at a point q only when that disc overlaps no
// visible obstacle. Walking along tangent line j from the tangent point outward:
//
//   * `stop`: the line enters a visible obstacle (its interior, over a positive length). Beyond it
//     the line lies in that obstacle's own shadow, which is that obstacle's occluded region, not
//     this one's; the walk ends there.
//   * the first hiding point: the first q before `stop` with clearance(q) ≥ r_in, where
//     clearance(q) is the distance from q to the nearest visible obstacle. The search steps by
//     max(r_in − clearance(q), δ): clearance is 1-Lipschitz along the line, so no point with
//     room is stepped over (to within δ = 1 cm).
//
// Which shapes block: boxes (exact distance), circle parts (exact), parts that are exact boxes
// (wall segments). Other convex parts (polygons) are ignored — treated as free space — so they
// can only add risk circles, never remove them.
#pragma once

#include <vector>

#include "occnav/planning/observation.hpp"
#include "occnav/planning/occlusion.hpp"

namespace occnav {

// Distance along the tangent line below which the search stops stepping, m.
inline constexpr double kHidingStep = 0.01;

// Sets region.room_dir / room_start: for a box obstacle whose bounding circle is the region's
// occluder (obs.obstacles[region.obstacle_index]), the rays from the apex through the box's
// outermost corners on the side of tangent line 1 (counter-clockwise) and line 2; otherwise the
// tangent lines from their tangent points.
void set_shadow_rays(const Observation& obs, OccludedRegion& region);

// Distance from `p` to the nearest visible obstacle that blocks a hidden centre (see above), m;
// +inf when there is none. 0 inside one.
double hiding_clearance(const std::vector<VisibleObstacle>& obstacles, Vec2 p);

// Distance along the ray o + t·d (|d| = 1) at which it first enters one of `obstacles` (the
// shapes that block, above) over a positive length, at or after `from`; `until` when it enters
// none before `until`.
double ray_obstacle_entry(Vec2 o, Vec2 d, const std::vector<VisibleObstacle>& obstacles, double from, double until);
// The same for one obstacle.
double ray_obstacle_entry(Vec2 o, Vec2 d, const VisibleObstacle& obstacle, double from, double until);

// ray_obstacle_entry from the region's apex along ray j (OccludedRegion::room_dir).
double hiding_line_stop(const OccludedRegion& region, int j, const std::vector<VisibleObstacle>& obstacles,
                        double from, double until);

// The first distance a ∈ [from, stop) from the apex along ray j whose point has clearance ≥ r_in;
// −1 when there is none.
double next_hiding_point(const OccludedRegion& region, int j, const std::vector<VisibleObstacle>& obstacles,
                         double r_in, double from, double stop);

}  // namespace occnav
