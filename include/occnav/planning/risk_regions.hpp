// Risk regions (paper Section IV-A-2, eqs. centers and risk_radius): circles along the two
// tangent lines of each occluded region that over-approximate where a hidden obstacle moving at
// up to v_obs,max could come from during the horizon.
//
// For occluded region k, tangent line j ∈ {1, 2} and circle i = 0 … N_risk − 1:
//
//   centre  c = p + (i·d_risk + √(d_obs² − r_obs²)) · R·[cos φ_j; sin φ_j]         eq. (centers)
//   radius  r = ‖c − p‖ / (max(v, v_floor) + σ) · v_obs,max + r_obs              eq. (risk_radius)
//
// with φ_j the body-frame tangent angle (the paper's (1, m_j)/√(1 + m_j²), see occlusion.hpp) and
// R the rotation by the robot heading. Six departures from the printed equations, on purpose:
//
//   * Speed floor. Eq. (risk_radius) divides by the robot speed v; at rest the radius is
//     ‖c − p‖/σ·v_obs,max ≈ 10⁴·‖c − p‖ m. We use max(v, v_floor) in place of v (default
//     v_floor = 0.5 m/s, about a quarter of v_ref): a standing robot treats the hidden obstacle as
//     able to cover ‖c − p‖·v_obs,max/v_floor, conservative but finite.
//   * Cap. After the floor the radius is capped at r_max (default 4 m), so one far tangent point
//     cannot cover the whole scene.
//   * Reachable sets (RiskRegionParams::reachable, on by default): the radius grows along the
//     horizon, r(t_k) = min(r, r_obs + v_obs,max·t_k), instead of being r at every step.
//   * Reaction bound (RiskRegionParams::reaction_time > 0, with reachable sets): the radius stops
//     growing at r_obs + v_obs,max·T_r, where an obstacle seen T_r ago could have stopped the
//     robot (see the parameter).
//   * Hiding room (RiskRegionParams::hiding_room, off by default; hiding_room.hpp): circle i of a
//     line is centred not at i·d_risk past the tangent point but at the first point at or past it
//     where a hidden obstacle's centre can be (its inscribed disc overlaps no visible obstacle),
//     before the line enters another visible obstacle; a line with no such point has no circles,
//     and a region with none on either line is not one of the `regions` nearest (the next
//     candidate takes its place: keep_regions_with_room).
//   * Containment rule. A circle that already contains the robot makes its branch infeasible at
//     k = 0, where the state is fixed. The caller's constraint is ‖s(k) − c‖ ≥ r + r_robot +
//     margin; so each radius is shrunk to r ≤ ‖c − p‖ − (r_robot + containment_clearance), with
//     r_robot the robot's bounding radius and containment_clearance ≥ the caller's margin (with a
//     footprint shape, RiskRegionParams::body, its distance to c takes the place of
//     ‖c − p‖ − r_robot). If the
//     shrunk radius is below min_radius the circle is dropped. Shrinking (rather than dropping at
//     once) keeps the regions continuous as the robot approaches an occluder's edge.
//
// d_risk, the spacing of consecutive centres along a line, is not given in the paper: by default
// (d_risk = 0) it is the occluder's r_obs, so consecutive circles (radius ≥ r_obs before the
// containment rule) overlap and cover the line without gaps. r_obs in eq. (risk_radius) is the
// occluder's bounding radius, as printed (in the paper every obstacle is the same 1.5 m box).
//
// RADIUS CONVENTION: the returned radius is eq. (risk_radius) (after floor, cap, containment) and
// does NOT include the robot's bounding radius. The caller adds the robot's bounding radius + its
// safety margin, exactly as it does for visible obstacles' bounding circles.
//
// Per-branch use: compute the occluded regions once per step (select_occluded_regions), then call
// compute_risk_regions once per branch configuration (v_obs,max = 0.5, 1.0, …).
#pragma once

#include <vector>

#include "occnav/core/geometry.hpp"
#include "occnav/planning/footprint.hpp"
#include "occnav/planning/observation.hpp"
#include "occnav/planning/occlusion.hpp"
#include "occnav/planning/seen_space.hpp"

namespace occnav {

struct RiskRegionParams {
  int regions = 2;                     // nearest occluded regions used (paper: 2)
  int circles_per_line = 2;            // N_risk, circles per tangent line (paper: 2)
  double d_risk = 0.0;                 // spacing of consecutive centres, m; 0 = the occluder's r_obs
  double sigma = 1e-4;                 // regulariser σ of eq. (risk_radius), m/s (paper: 1e-4)
  double v_floor = 0.5;                // speed used in eq. (risk_radius) when v < v_floor, m/s
  double r_max = 4.0;                  // cap on the radius, m
  double containment_clearance = 0.2;  // kept clear beyond the robot's bounding radius, m (≥ caller's margin)
  // The robot's shape (footprint.hpp) in the caller's constraints: the containment rule keeps it
  // + containment_clearance free at k = 0. A zero radius: the bounding circle.
  BodyShape body;
  double min_radius = 0.1;             // circles shrunk below this are dropped, m
  // Time-indexed reachable sets (ours; false = the paper's circle at every step). With true, the
  // circle of step k has radius min(r, r_obs + v_obs,max·t_k): where a hidden obstacle leaving
  // the shadow at the tangent point at t = 0 can be at t_k = k·Δt, never larger than the paper's
  // arrival-time circle r of eq. (risk_radius). Near the robot the first steps are free, so a robot
  // standing beside an occluder can still move (measured: see README, risk-region deviations).
  bool reachable = true;
  // Reaction bound (ours; ≤ 0: off, the reachable sets above). With a reaction time T_r > 0 (and
  // reachable sets on) the radius stops growing at r_obs + v_obs,max·T_r: a hidden obstacle that
  // left the shadow more than T_r before step k was in view early enough for the replanning robot
  // to see it and brake to a stop (T_r = one control period + v_ref / max_decel, set by the
  // caller), after which the visible-obstacle constraint (eq. Gobs) keeps it clear; so at step k
  // only an obstacle that emerged within the last T_r can be where the robot is, at most
  // v_obs,max·T_r outside the shadow. This is passive safety under replanning (the robot is
  // stopped, or clear, when a hidden obstacle can reach it), weaker than the paper's circle, which
  // needs no reaction at all. See README, obstacle-dense scenes.
  double reaction_time = 0.0;
  // Braking regions (ours; risk_model = braking; replaces the radius of eq. risk_radius and the
  // reachable growth). Passive safety under replanning: a hidden obstacle still in the shadow is
  // seen once its centre leaves it (Assumption 1), at the latest by the next plan, braking_delay
  // T later; the robot then brakes at braking_decel a from its speed v to a stop. Until the robot
  // stands, the obstacle covers v_obs,max·(T + v/a) and the robot itself v·T + v²/(2a), so the
  // keep-out radius of a state driven into at speed v is
  //   r(v) = r_obs + v_obs,max·T + (v_obs,max/a + T)·v + v²/(2a)
  // (a robot that stands when the obstacle reaches it is not at fault). The constant part goes
  // through the cap and the containment rule like any radius; the speed terms become the
  // solver's MovingCircle::speed_gain (v_obs,max/a + T) and speed_gain2 (1/(2a)). A robot passes
  // close to an occluder only slowly, and a standing robot always satisfies the region.
  bool braking = false;
  double braking_delay = 0.1;  // T, s (the caller sets its control period)
  double braking_decel = 4.0;  // a, m/s² (the caller sets the robot's max_decel)
  // Hiding room (ours; false = the paper's centres at the tangent points, eq. centers): see above.
  // The struct's defaults are the paper's; the CMPC family's planner parameters turn the hiding
  // room and braking regions on (risk_hiding_room, risk_model; measured in the README, Planners).
  bool hiding_room = false;
  // Inscribed radius of the smallest hidden obstacle guarded against, m; ≤ 0: the occluder's own
  // (r_obs/√2, a square as large as the occluder: the paper's hidden obstacles are its blocks).
  double hidden_inscribed = 0.0;
  // Blind points (compute_blind_risk_regions; ours, off unless the planner asks for them):
  // frontier points' circles as reachable sets whatever the model, and their growth bound.
  bool blind_reachable = false;
  double blind_reaction_time = 0.0;  // > 0: frontier reachable sets stop growing after this, s
};

// One risk circle.
struct RiskCircle {
  Circle circle;            // world frame; radius excludes the robot's radius (see above)
  int region = 0;           // index into the occluded regions it came from
  int obstacle_id = -1;     // the occluder's VisibleObstacle::id
  int line = 0;             // 0 = tangent line 1 (slope m1, angle β + α), 1 = line 2 (m2, β − α)
  int index = 0;            // i in eq. (centers), 0 … N_risk − 1
  double paper_radius = 0;  // eq. (risk_radius) with the speed floor, before cap and containment, m
  double r_start = 0;       // radius at t = 0 (reachable sets: min(r_obs, circle.r)), m
  bool reaction_bounded = false;  // the reaction bound lowered circle.r
  double growth = 0;        // radius growth, m/s (reachable sets: v_obs,max; 0: fixed radius)
  bool capped = false;      // the cap r_max was applied
  bool shrunk = false;      // the containment rule reduced the radius
  double speed_gain = 0;    // braking regions: radius grows by speed_gain·v + speed_gain2·v², s
  double speed_gain2 = 0;   // s²/m
  std::int64_t blind_key = -1;  // a blind hiding point's cell (BlindPoint::key; region = −1), else −1
};

// Risk circles for the given occluded regions and one assumed hidden-obstacle speed v_obs_max
// (m/s, ≥ 0). Uses obs.pose, obs.v and obs.robot->bounding_radius() (0 if obs.robot is null).
// Only the first params.regions entries of `regions` are used. Fills `out` (cleared first,
// capacity reused), ordered by region, then line, then i; dropped circles are absent.
void compute_risk_regions(const Observation& obs, const std::vector<OccludedRegion>& regions, double v_obs_max,
                          const RiskRegionParams& params, std::vector<RiskCircle>& out);

// Hiding room (hiding_room.hpp) of every candidate in `regions` (ordered nearest first, as
// select_occluded_regions returns them), keeping, in order, the first params.regions candidates
// that have room on a used line; fills each kept region's room_* fields. Uses obs.obstacles and
// obs.sensor.range (the search along a line ends at the sensor range).
void keep_regions_with_room(const Observation& obs, const RiskRegionParams& params, std::vector<OccludedRegion>& regions);

// The occluded regions the risk circles come from, shared by every branch: the nearest
// params.regions (select_occluded_regions); with the hiding room, the nearest params.regions of
// up to kRoomCandidates candidates that have room (keep_regions_with_room). `out` is cleared first.
inline constexpr int kRoomCandidates = 32;
void select_risk_regions(const Observation& obs, const RiskRegionParams& params, std::vector<OccludedRegion>& out);

// Convenience: selects the regions (select_risk_regions) and computes the circles, allocating.
std::vector<RiskCircle> compute_risk_regions(const Observation& obs, double v_obs_max,
                                             const RiskRegionParams& params = {});

// Eq. (risk_radius) alone, with the speed floor: dist / (max(v, v_floor) + σ) · v_obs_max + r_obs.
double risk_radius(double dist, double v, double v_obs_max, double r_obs, const RiskRegionParams& params);

// Risk circles at blind hiding points (seen_space.hpp) for one v_obs_max, appended to `out`
// (region = −1, line = 0, index = the point's rank, blind_key = its key). Each is centred at the
// point and starts from the hidden obstacle's bounding radius r_h (the point's own radius for a
// remembered obstacle, else ‖observation default_obstacle_size‖/2, in place of eq. risk_radius's
// r_obs), bounded by eq. (risk_radius) with the speed floor, the cap r_max and the containment
// rule (so a standing robot is never inside one); circles shrunk below min_radius are dropped.
//   * A frontier point with blind_reachable: a reachable set growing at v_obs,max from r_h, and
//     with blind_reaction_time T_r > 0 growing at most to r_h + v_obs,max·T_r (as the reaction
//     model of the shadow regions: a hidden obstacle heading for the robot's path ahead enters the
//     view cone on its way, in time to be seen and braked for). Without blind_reachable: the
//     shadow regions' model (braking, reachable or fixed).
//   * A remembered obstacle: a reachable set without the reaction bound (out of view it is not
//     seen when it starts), or a fixed circle when neither reachable flag is set.
void compute_blind_risk_regions(const Observation& obs, const std::vector<BlindPoint>& points, double v_obs_max,
                                const RiskRegionParams& params, std::vector<RiskCircle>& out);

}  // namespace occnav
