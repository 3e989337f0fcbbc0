// Set-up validation of the branch-MPC problem data.
#include "occnav/solver/problem.hpp"

#include <stdexcept>
#include <string>

namespace occnav::solver {

namespace {
[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument("solver::ProblemSpec: " + what); }
bool finite2(const Eigen::Vector2d& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }
}  // namespace

void BranchSpec::add_obstacle(const MovingCircle& c) {
  if (n_risk > 0) throw std::invalid_argument("solver::BranchSpec: add obstacles before risk circles");
  if (n_circles() >= kMaxCirclesPerStep)
    throw std::invalid_argument("solver::BranchSpec: more than kMaxCirclesPerStep = " +
                                std::to_string(kMaxCirclesPerStep) + " circles");
  circles[n_obstacles++] = c;
}

void BranchSpec::add_risk(const Eigen::Vector2d& centre, double radius) {
  if (n_circles() >= kMaxCirclesPerStep)
    throw std::invalid_argument("solver::BranchSpec: more than kMaxCirclesPerStep = " +
                                std::to_string(kMaxCirclesPerStep) + " circles");
  MovingCircle c;
  c.c0 = centre;
  c.r = radius;
  circles[n_obstacles + n_risk++] = c;
}

void BranchSpec::add_risk(const Eigen::Vector2d& centre, double radius, double r_start, double growth) {
  add_risk(centre, radius);
  MovingCircle& c = circles[n_obstacles + n_risk - 1];
  c.r_start = r_start;
  c.growth = growth;
}

void ProblemSpec::validate() const {
  if (!(horizon >= 1 && horizon <= kMaxHorizon)) fail("horizon = " + std::to_string(horizon) + " outside [1, " + std::to_string(kMaxHorizon) + "]");
  if (!(std::isfinite(dt) && dt > 0.0)) fail("dt = " + std::to_string(dt) + " must be > 0 s");
  if (!(n_consensus >= 0 && n_consensus <= horizon)) fail("n_consensus = " + std::to_string(n_consensus) + " outside [0, horizon]");
  if (!(n_branches >= 1 && n_branches <= kMaxBranches)) fail("n_branches = " + std::to_string(n_branches) + " outside [1, " + std::to_string(kMaxBranches) + "]");
  if (!(s0.allFinite() && u_prev.allFinite())) fail("s0 or u_prev not finite");
  if (!(std::isfinite(v_ref))) fail("v_ref not finite");
  if (!(weights.w_acc >= 0 && weights.w_vel >= 0 && weights.w_guide >= 0)) fail("cost weights must be ≥ 0");
  if (!(penalties.rho_kin > 0 && penalties.rho_obs > 0 && penalties.rho_risk > 0 && penalties.rho_input > 0)) fail("penalties ρ must be > 0");
  if (!(limits.v_min >= 0.0 && limits.v_max > limits.v_min)) fail("input limits need 0 ≤ v_min < v_max (|ω| ≤ κ_max·v is linear only for v ≥ 0)");
  if (!(limits.kappa_max > 0.0 && std::isfinite(limits.kappa_max))) fail("kappa_max must be > 0");
  if (!(limits.a_max >= 0.0 && std::isfinite(limits.a_max))) fail("a_max must be ≥ 0 (0 disables it)");
  double weight_sum = 0.0;
  for (int z = 0; z < n_branches; ++z) {
    const BranchSpec& b = branches[z];
    const auto name = [z] { return "branch " + std::to_string(z) + ": "; };  // built only on failure
    if (!(b.n_obstacles >= 0 && b.n_risk >= 0 && b.n_circles() <= kMaxCirclesPerStep)) fail(name() + "circle counts out of range");
    for (int j = 0; j < b.n_circles(); ++j)
      if (!(finite2(b.circles[j].c0) && finite2(b.circles[j].vel) && std::isfinite(b.circles[j].r) &&
            b.circles[j].r >= 0.0 && std::isfinite(b.circles[j].r_start) && b.circles[j].r_start >= 0.0 &&
            std::isfinite(b.circles[j].growth) && b.circles[j].growth >= 0.0))
        fail(name() + "circle " + std::to_string(j) + " not finite or negative radius or growth");
    if (!(finite2(b.guidance))) fail(name() + "guidance point not finite");
    if (!(std::isfinite(b.consensus_weight) && b.consensus_weight >= 0.0)) fail(name() + "consensus_weight must be ≥ 0");
    weight_sum += b.consensus_weight;
  }
  if (!(weight_sum > 0.0)) fail("consensus weights sum to 0");
}

}  // namespace occnav::solver
