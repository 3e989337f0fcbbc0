// Risk regions along the tangent lines of occluded regions (paper Section IV-A-2); see
// risk_regions.hpp for the speed floor, cap and containment rule.
#include "occnav/planning/risk_regions.hpp"

#include "occnav/planning/hiding_room.hpp"

#include <algorithm>
#include <cmath>

namespace occnav {

double risk_radius(double dist, double v, double v_obs_max, double r_obs, const RiskRegionParams& params) {
  // Speed floor in place of v: the printed formula explodes at rest.
  const double v_eff = std::max(v, params.v_floor);
  // eq. (risk_radius)
  return dist / (v_eff + params.sigma) * v_obs_max + r_obs;
}

namespace {

double hidden_inscribed(const RiskRegionParams& params, double r_obs) {
  return params.hidden_inscribed > 0.0 ? params.hidden_inscribed : r_obs / std::sqrt(2.0);
}

// Lowers r to `bound` (if above it) and sets `flag`.
void bound_radius(double& r, double bound, bool& flag) {
  if (r > bound) {
    r = bound;
    flag = true;
  }
}

// Containment rule: the largest radius of a circle at `c` that keeps the robot's bounding radius
// (or its shape) + clearance free at k = 0; `dist` = ‖c − p‖.
double contained_radius(const Observation& obs, const RiskRegionParams& params, Vec2 c, double dist) {
  const double r_robot = obs.robot != nullptr ? obs.robot->bounding_radius() : 0.0;
  return params.body.radius > 0.0 ? params.body.distance(obs.pose, c) - params.containment_clearance
                                  : dist - (r_robot + params.containment_clearance);
}

}  // namespace

void keep_regions_with_room(const Observation& obs, const RiskRegionParams& params, std::vector<OccludedRegion>& regions) {
  std::size_t kept = 0;
  for (std::size_t k = 0; k < regions.size() && static_cast<int>(kept) < params.regions; ++k) {
    OccludedRegion& reg = regions[k];
    if (reg.lines.robot_inside) continue;
    const double r_in = hidden_inscribed(params, reg.occluder.r);
    set_shadow_rays(obs, reg);
    bool any = false;
    for (int j = 0; j < 2; ++j) {
      const double from = reg.room_start[j];
      const double until = std::max(obs.sensor.range, from + kHidingStep);
      reg.room_first[j] = -1.0;
      reg.room_stop[j] = from;
      if (!reg.line_used[j]) continue;
      reg.room_stop[j] = hiding_line_stop(reg, j, obs.obstacles, from, until);
      reg.room_first[j] = next_hiding_point(reg, j, obs.obstacles, r_in, from, reg.room_stop[j]);
      any = any || reg.room_first[j] >= 0.0;
    }
    reg.room_known = true;
    if (any) regions[kept++] = reg;
  }
  regions.resize(kept);
}

void compute_risk_regions(const Observation& obs, const std::vector<OccludedRegion>& regions, double v_obs_max,
                          const RiskRegionParams& params, std::vector<RiskCircle>& out) {
  out.clear();
  const int n_regions = std::min(params.regions, static_cast<int>(regions.size()));
  for (int k = 0; k < n_regions; ++k) {
    const OccludedRegion& reg = regions[static_cast<std::size_t>(k)];
    if (reg.lines.robot_inside) continue;
    const double r_obs = reg.occluder.r;
    const double d_risk = params.d_risk > 0.0 ? params.d_risk : r_obs;
    const bool room = params.hiding_room && reg.room_known;
    const double r_in = hidden_inscribed(params, r_obs);
    for (int j = 0; j < 2; ++j) {
      if (!reg.line_used[j]) continue;  // runs along an elongated occluder (occlusion.hpp)
      double along_prev = -1.0;
      for (int i = 0; i < params.circles_per_line; ++i) {
        RiskCircle rc;
        rc.region = k;
        rc.obstacle_id = reg.obstacle_id;
        rc.line = j;
        rc.index = i;
        // eq. (centers): (i·d_risk + √(d_obs² − r_obs²)) · R·(unit tangent direction j) + p;
        // with the hiding room, the first point at or past it where a hidden centre fits.
        double along = i * d_risk + reg.lines.length;
        Vec2 dir = reg.direction[j];
        if (room) {
          dir = reg.room_dir[j];
          along = i == 0 ? reg.room_first[j]
                         : next_hiding_point(reg, j, obs.obstacles, r_in, along_prev + d_risk, reg.room_stop[j]);
          if (along < 0.0) break;  // no room further along this line
          along_prev = along;
        }
        rc.circle.c = reg.apex + dir * along;
        // eq. (risk_radius), with the speed floor; ‖c − p‖ = along.
        const double dist = distance(rc.circle.c, reg.apex);
        rc.paper_radius = risk_radius(dist, obs.v, v_obs_max, r_obs, params);
        // Braking regions: the constant part r_obs + v_obs,max·T; the speed terms go to the solver.
        const double a = std::max(params.braking_decel, 1e-6);
        double r = params.braking ? r_obs + v_obs_max * params.braking_delay : rc.paper_radius;
        // Cap.
        bound_radius(r, params.r_max, rc.capped);
        // Reaction bound: an obstacle that emerged more than T_r before step k was seen in time.
        if (!params.braking && params.reachable && params.reaction_time > 0.0 && v_obs_max > 0.0)
          bound_radius(r, r_obs + v_obs_max * params.reaction_time, rc.reaction_bounded);
        // Containment rule: keep the robot's bounding radius (or its shape) + clearance free at
        // k = 0.
        bound_radius(r, contained_radius(obs, params, rc.circle.c, dist), rc.shrunk);
        if (r < params.min_radius) continue;  // nothing meaningful left: drop
        rc.circle.r = r;
        if (params.braking) {
          rc.r_start = r;
          rc.growth = 0.0;
          rc.speed_gain = v_obs_max / a + params.braking_delay;
          rc.speed_gain2 = 1.0 / (2.0 * a);
        } else if (params.reachable && v_obs_max > 0.0) {
          rc.r_start = std::min(r_obs, r);
          rc.growth = v_obs_max;
        } else {
          rc.r_start = r;
          rc.growth = 0.0;
        }
        out.push_back(rc);
      }
    }
  }
}

void compute_blind_risk_regions(const Observation& obs, const std::vector<BlindPoint>& points, double v_obs_max,
                                const RiskRegionParams& params, std::vector<RiskCircle>& out) {
  if (!(v_obs_max > 0.0)) return;
  const double r_default = 0.5 * norm(obs.default_obstacle_size);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double r_h = points[i].radius > 0.0 ? points[i].radius : r_default;
    RiskCircle rc;
    rc.region = -1;
    rc.index = static_cast<int>(i);
    rc.blind_key = points[i].key;
    rc.circle.c = points[i].p;
    const double dist = distance(rc.circle.c, obs.pose.p);
    rc.paper_radius = risk_radius(dist, obs.v, v_obs_max, r_h, params);
    const double a = std::max(params.braking_decel, 1e-6);
    const bool remembered = points[i].key >= kRememberedKey;
    // A remembered obstacle out of view is not seen if it starts: a reachable set, never bounded.
    const bool braking = params.braking && !params.blind_reachable && !remembered;
    double r = braking ? r_h + v_obs_max * params.braking_delay : rc.paper_radius;
    bound_radius(r, params.r_max, rc.capped);
    if (!braking && !remembered && params.blind_reaction_time > 0.0)
      bound_radius(r, r_h + v_obs_max * params.blind_reaction_time, rc.reaction_bounded);
    bound_radius(r, contained_radius(obs, params, rc.circle.c, dist), rc.shrunk);
    if (r < params.min_radius) continue;
    rc.circle.r = r;
    if (braking) {
      rc.r_start = r;
      rc.speed_gain = v_obs_max / a + params.braking_delay;
      rc.speed_gain2 = 1.0 / (2.0 * a);
    } else if (params.reachable || params.blind_reachable) {
      rc.r_start = std::min(r_h, r);
      rc.growth = v_obs_max;
    } else {
      rc.r_start = r;
    }
    out.push_back(rc);
  }
}

void select_risk_regions(const Observation& obs, const RiskRegionParams& params, std::vector<OccludedRegion>& out) {
  if (!params.hiding_room) {
    select_occluded_regions(obs, params.regions, out);
    return;
  }
  select_occluded_regions(obs, kRoomCandidates, out);
  keep_regions_with_room(obs, params, out);
}

std::vector<RiskCircle> compute_risk_regions(const Observation& obs, double v_obs_max, const RiskRegionParams& params) {
  std::vector<OccludedRegion> regions;
  select_risk_regions(obs, params, regions);
  std::vector<RiskCircle> out;
  compute_risk_regions(obs, regions, v_obs_max, params, out);
  return out;
}

}  // namespace occnav
