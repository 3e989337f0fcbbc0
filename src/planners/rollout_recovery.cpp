// Recovery by a feasible roll-out; see rollout_recovery.hpp.
#include "occnav/planners/rollout_recovery.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace occnav::branch {
namespace {

// Roll-out states of eq. (Hkin) from s(0): s(1) … s(N) into `states`.
void positions(const solver::ProblemSpec& p, const std::vector<solver::Input>& u, std::vector<solver::State>& states) {
  states.resize(u.size());
  double x = p.s0(0), y = p.s0(1), th = p.s0(2);
  for (std::size_t k = 0; k < u.size(); ++k) {
    x += p.dt * u[k](0) * std::cos(th);
    y += p.dt * u[k](0) * std::sin(th);
    th += p.dt * u[k](1);
    states[k] = solver::State(x, y, th);
  }
}

// With `obstacles_only`, the visible obstacles' circles (eq. Gobs) alone, not the risk circles;
// with `static_only` too, only those that do not move (vel = 0).
double margin_of(const solver::ProblemSpec& p, const std::vector<solver::State>& states,
                 const std::vector<solver::Input>& u, bool obstacles_only = false, bool static_only = false) {
  double m = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < states.size(); ++k) {
    const int j = static_cast<int>(k) + 1;  // state s(j), as in the solver's constraints
    const solver::State& s = states[k];
    const double cth = std::cos(s(2)), sth = std::sin(s(2));
    for (int z = 0; z < p.n_branches; ++z) {
      const solver::BranchSpec& b = p.branches[static_cast<std::size_t>(z)];
      const int circles = obstacles_only ? b.n_obstacles : b.n_circles();
      for (int i = 0; i < circles; ++i) {
        const solver::MovingCircle& c = b.circles[static_cast<std::size_t>(i)];
        if (static_only && !c.vel.isZero()) continue;
        const Eigen::Vector2d ck = c.centre_at(j, p.dt);
        double sigma = 0.0;
        m = std::min(m, (c.body_point(s.head<2>(), cth, sth, ck, &sigma) - ck).norm() - c.radius_at(j, p.dt, u[k](0)));
      }
    }
  }
  return m;
}

// Speed profile: from v0 to v_c at the acceleration limit, held until `move` steps, then braking
// to 0 at the same limit.
void speed_profile(double v0, double v_c, double a_dt, int move, int n, std::vector<double>& v) {
  v.assign(static_cast<std::size_t>(n), 0.0);
  double cur = v0;
  for (int k = 0; k < n; ++k) {
    const double want = k < move ? v_c : 0.0;
    cur = want > cur ? std::min(want, cur + a_dt) : std::max(want, cur - a_dt);
    v[static_cast<std::size_t>(k)] = cur;
  }
}

// Calls visit() for every candidate of the header's set, in a fixed order, with its inputs in
// `trial` and its states s(1) … s(N) in `states`.
template <class Visit>
void for_each_candidate(const solver::ProblemSpec& p, double v0, double v_ref, double a_dt, std::vector<double>& speeds,
                        std::vector<solver::Input>& trial, std::vector<solver::State>& states, Visit&& visit) {
  const int n = p.horizon;
  const double kmax = p.limits.kappa_max;
  trial.resize(static_cast<std::size_t>(n));
  for (const double frac : {0.5, 0.25}) {
    const double v_c = std::max(p.limits.v_min, frac * v_ref);
    for (const int move : {n / 2, n / 4}) {
      if (move < 1) continue;
      speed_profile(v0, v_c, a_dt, move, n, speeds);
      for (int ia = -4; ia <= 4; ++ia)
        for (int ib = -4; ib <= 4; ++ib) {
          const double ka = 0.25 * ia * kmax, kb = 0.25 * ib * kmax;
          for (int k = 0; k < n; ++k) {
            const double vk = speeds[static_cast<std::size_t>(k)];
            trial[static_cast<std::size_t>(k)] = solver::Input(vk, (2 * k < move ? ka : kb) * vk);
          }
          positions(p, trial, states);
          visit();
        }
    }
  }
}

}  // namespace

double rollout_margin(const solver::ProblemSpec& p, const std::vector<solver::Input>& u) {
  std::vector<solver::State> pos;
  positions(p, u, pos);
  return margin_of(p, pos, u);
}

bool RolloutSearch::best(const solver::ProblemSpec& p, bool allow_escape, Rollout& out) {
  const int n = p.horizon;
  if (n <= 1 || p.n_branches <= 0) return false;
  const Eigen::Vector2d g = p.branches[0].guidance;
  // |Δv| per step: the problem's bound, or (none given) a stop from v_max within 4 steps.
  const double a_dt = p.limits.a_max > 0.0 ? p.limits.a_max * p.dt : 0.25 * p.limits.v_max;
  const double v0 = std::clamp(p.u_prev(0), p.limits.v_min, p.limits.v_max);
  const double v_ref = std::min(p.v_ref, p.limits.v_max);
  // Progress: the least end distance, below the robot's own; escape: the largest margin > 0.
  double best_end = (p.s0.head<2>() - g).norm() - 1e-3, best_margin = 0.0;
  bool progress = false, escape = false;
  double escape_end = 0.0;
  for_each_candidate(p, v0, v_ref, a_dt, speeds_, trial_, positions_, [&] {
    const double end = (positions_.back().head<2>() - g).norm();
    const bool may_progress = end < best_end;
    const bool may_escape = allow_escape && !progress;
    if (!may_progress && !may_escape) return;
    const double margin = margin_of(p, positions_, trial_);
    if (margin < 0.0) return;  // violates eq. (Gobs) or (Grisk)
    if (may_progress) {
      best_end = end;
      progress = true;
      out.inputs = trial_;
      out.end_distance = end;
    } else if (margin > best_margin) {
      best_margin = margin;
      escape = true;
      escape_ = trial_;
      escape_end = end;
    }
  });
  if (progress) return true;
  if (escape) {
    out.inputs = escape_;
    out.end_distance = escape_end;
    return true;
  }
  return evade(p, a_dt, v0, v_ref, out);
}

bool RolloutSearch::evade(const solver::ProblemSpec& p, double a_dt, double v0, double v_ref, Rollout& out) {
  const int n = p.horizon;
  const Eigen::Vector2d g = p.branches[0].guidance;
  // Braking to a stop straight ahead, what the planner does otherwise.
  trial_.resize(static_cast<std::size_t>(n));
  speed_profile(v0, 0.0, a_dt, 0, n, speeds_);
  for (int k = 0; k < n; ++k) trial_[static_cast<std::size_t>(k)] = solver::Input(speeds_[static_cast<std::size_t>(k)], 0.0);
  positions(p, trial_, positions_);
  const double stand = margin_of(p, positions_, trial_, true);
  if (stand >= 0.0) return false;  // no visible obstacle reaches the braking robot
  // A candidate is taken only if it keeps clear of every static obstacle (margin ≥ 0) and does
  // better than the stop against the visible obstacles: evading a mover never means driving into a
  // block.
  double best = stand, best_end = 0.0;
  bool found = false;
  for_each_candidate(p, v0, v_ref, a_dt, speeds_, trial_, positions_, [&] {
    const double m = margin_of(p, positions_, trial_, true);
    if (m > best && margin_of(p, positions_, trial_, true, true) >= 0.0) {
      best = m;
      found = true;
      escape_ = trial_;
      best_end = (positions_.back().head<2>() - g).norm();
    }
  });
  if (!found) return false;  // `out` untouched
  out.inputs = escape_;
  out.end_distance = best_end;
  return true;
}

bool best_feasible_rollout(const solver::ProblemSpec& p, Rollout& out, bool allow_escape) {
  RolloutSearch search;
  return search.best(p, allow_escape, out);
}

}  // namespace occnav::branch
