// Set-up validation of the branch-MPC problem data, reported as an InputCheck (never thrown).
#include "occnav/solver/problem.hpp"

#include <initializer_list>
#include <sstream>
#include <string>

namespace occnav::solver {

namespace {

using Kind = InputCheck::Kind;

InputCheck issue(Kind kind, const char* field, double value, const char* requirement, int branch = -1,
                 int circle = -1, int component = -1) {
  InputCheck c;
  c.kind = kind;
  c.field = field;
  c.branch = branch;
  c.circle = circle;
  c.component = component;
  c.value = value;
  c.requirement = requirement;
  return c;
}

// `ok` is the acceptance test of the field; a rejected value is kNonFinite when it is NaN or ±inf,
// kOutOfRange otherwise.
InputCheck require(bool ok, const char* field, double value, const char* requirement, int branch = -1,
                   int circle = -1, int component = -1) {
  if (ok) return {};
  return issue(std::isfinite(value) ? Kind::kOutOfRange : Kind::kNonFinite, field, value, requirement, branch,
               circle, component);
}

// Every component of `v` finite.
template <class Vec>
InputCheck require_finite(const Vec& v, const char* field, int branch = -1, int circle = -1) {
  for (int i = 0; i < static_cast<int>(v.size()); ++i)
    if (!std::isfinite(v(i))) return issue(Kind::kNonFinite, field, v(i), "must be finite", branch, circle, i);
  return {};
}

InputCheck full(const BranchSpec& b) {
  return issue(Kind::kCapacityExceeded, "circles", b.n_circles(), "full: at most kMaxCirclesPerStep circles per branch");
}

}  // namespace

const char* to_string(InputCheck::Kind k) {
  switch (k) {
    case Kind::kOk: return "ok";
    case Kind::kNonFinite: return "non_finite";
    case Kind::kOutOfRange: return "out_of_range";
    case Kind::kCapacityExceeded: return "capacity_exceeded";
    case Kind::kOutOfOrder: return "out_of_order";
  }
  return "?";
}

std::string InputCheck::path() const {
  // Appended piece by piece (GCC 12 warns falsely on "[" + std::to_string(...)).
  std::string s;
  if (branch >= 0) s.append("branches[").append(std::to_string(branch)).append("].");
  if (circle >= 0) s.append("circles[").append(std::to_string(circle)).append("].");
  s.append(field);
  if (component >= 0) s.append("[").append(std::to_string(component)).append("]");
  return s;
}

std::string InputCheck::describe() const {
  if (ok()) return "solver: ok";
  std::ostringstream out;
  out.precision(17);
  out << "solver: " << path() << " = " << value << ": " << requirement << " (" << to_string(kind) << ")";
  return out.str();
}

InputCheck BranchSpec::add_obstacle(const MovingCircle& c) {
  if (n_risk > 0)
    return issue(Kind::kOutOfOrder, "n_risk", n_risk, "add obstacles before risk circles (n_risk must be 0)");
  if (n_circles() >= kMaxCirclesPerStep) return full(*this);
  circles[n_obstacles++] = c;
  return {};
}

InputCheck BranchSpec::add_risk(const Eigen::Vector2d& centre, double radius) {
  return add_risk(centre, radius, 0.0, 0.0);
}

InputCheck BranchSpec::add_risk(const Eigen::Vector2d& centre, double radius, double r_start, double growth) {
  MovingCircle c;
  c.c0 = centre;
  c.r = radius;
  c.r_start = r_start;
  c.growth = growth;
  return add_risk(c);
}

InputCheck BranchSpec::add_speed_risk(const Eigen::Vector2d& centre, double radius, double speed_gain,
                                      double speed_gain2) {
  MovingCircle c;
  c.c0 = centre;
  c.r = radius;
  c.speed_gain = speed_gain;
  c.speed_gain2 = speed_gain2;
  return add_risk(c);
}

InputCheck BranchSpec::add_risk(const MovingCircle& c) {
  if (n_circles() >= kMaxCirclesPerStep) return full(*this);
  circles[n_obstacles + n_risk++] = c;
  return {};
}

InputCheck ProblemSpec::validate() const {
  // Accepts exactly the data the solver can use; the checks run in declaration order and the first
  // failure is returned.
  const auto first = [](std::initializer_list<InputCheck> checks) {
    for (const InputCheck& c : checks)
      if (!c.ok()) return c;
    return InputCheck{};
  };
  InputCheck c;
  if (!(horizon >= 1)) return issue(Kind::kOutOfRange, "horizon", horizon, "must be >= 1 step");
  if (!(horizon <= kMaxHorizon)) return issue(Kind::kCapacityExceeded, "horizon", horizon, "must be <= kMaxHorizon");
  if (!(c = require(std::isfinite(dt) && dt > 0.0, "dt", dt, "must be finite and > 0 s")).ok()) return c;
  if (!(n_consensus >= 0 && n_consensus <= horizon))
    return issue(Kind::kOutOfRange, "n_consensus", n_consensus, "must be in [0, horizon]");
  if (!(n_branches >= 1)) return issue(Kind::kOutOfRange, "n_branches", n_branches, "must be >= 1");
  if (!(n_branches <= kMaxBranches))
    return issue(Kind::kCapacityExceeded, "n_branches", n_branches, "must be <= kMaxBranches");
  c = first({require_finite(s0, "s0"), require_finite(u_prev, "u_prev"),
             require(std::isfinite(v_ref), "v_ref", v_ref, "must be finite"),
             require(weights.w_acc >= 0, "weights.w_acc", weights.w_acc, "must be >= 0"),
             require(weights.w_vel >= 0, "weights.w_vel", weights.w_vel, "must be >= 0"),
             require(weights.w_guide >= 0, "weights.w_guide", weights.w_guide, "must be >= 0"),
             require(penalties.rho_kin > 0, "penalties.rho_kin", penalties.rho_kin, "must be > 0"),
             require(penalties.rho_obs > 0, "penalties.rho_obs", penalties.rho_obs, "must be > 0"),
             require(penalties.rho_risk > 0, "penalties.rho_risk", penalties.rho_risk, "must be > 0"),
             require(penalties.rho_input > 0, "penalties.rho_input", penalties.rho_input, "must be > 0"),
             // |ω| ≤ κ_max·v is linear only for v ≥ 0
             require(limits.v_min >= 0.0, "limits.v_min", limits.v_min, "must be >= 0 m/s"),
             require(limits.v_max > limits.v_min, "limits.v_max", limits.v_max, "must be > limits.v_min"),
             require(limits.kappa_max > 0.0 && std::isfinite(limits.kappa_max), "limits.kappa_max", limits.kappa_max,
                     "must be finite and > 0 1/m"),
             require(limits.a_max >= 0.0 && std::isfinite(limits.a_max), "limits.a_max", limits.a_max,
                     "must be finite and >= 0 m/s^2 (0 disables it)")});
  if (!c.ok()) return c;
  double weight_sum = 0.0;
  for (int z = 0; z < n_branches; ++z) {
    const BranchSpec& b = branches[z];
    if (!(b.n_obstacles >= 0)) return issue(Kind::kOutOfRange, "n_obstacles", b.n_obstacles, "must be >= 0", z);
    if (!(b.n_risk >= 0)) return issue(Kind::kOutOfRange, "n_risk", b.n_risk, "must be >= 0", z);
    const long long n_circles = static_cast<long long>(b.n_obstacles) + b.n_risk;  // no int overflow
    if (!(n_circles <= kMaxCirclesPerStep))
      return issue(Kind::kCapacityExceeded, "n_obstacles + n_risk", static_cast<double>(n_circles),
                   "must be <= kMaxCirclesPerStep", z);
    for (int j = 0; j < b.n_circles(); ++j) {
      const MovingCircle& m = b.circles[j];
      c = first({require_finite(m.c0, "c0", z, j), require_finite(m.vel, "vel", z, j),
                 require(std::isfinite(m.r) && m.r >= 0.0, "r", m.r, "must be finite and >= 0 m", z, j),
                 require(std::isfinite(m.r_start) && m.r_start >= 0.0, "r_start", m.r_start,
                         "must be finite and >= 0 m", z, j),
                 require(std::isfinite(m.growth) && m.growth >= 0.0, "growth", m.growth,
                         "must be finite and >= 0 m/s", z, j),
                 require(std::isfinite(m.speed_gain) && m.speed_gain >= 0.0, "speed_gain", m.speed_gain,
                         "must be finite and >= 0 s", z, j),
                 require(std::isfinite(m.speed_gain2) && m.speed_gain2 >= 0.0, "speed_gain2", m.speed_gain2,
                         "must be finite and >= 0 s^2/m", z, j),
                 require(std::isfinite(m.body_half_length) && m.body_half_length >= 0.0, "body_half_length",
                         m.body_half_length, "must be finite and >= 0 m", z, j),
                 require(std::isfinite(m.body_offset), "body_offset", m.body_offset, "must be finite", z, j),
                 require(m.last_step >= 1, "last_step", m.last_step, "must be >= 1", z, j),
                 require(m.stop_time >= 0.0, "stop_time", m.stop_time, "must be >= 0 s (+inf: never stops)", z, j)});
      if (!c.ok()) return c;
    }
    if (!(std::isfinite(b.keep_in_weight) && b.keep_in_weight >= 0.0))
      return issue(Kind::kOutOfRange, "keep_in_weight", b.keep_in_weight, "must be finite and >= 0", z);
    if (b.keep_in_weight > 0.0)
      for (int k = 0; k < horizon; ++k) {
        const BranchSpec::KeepInRow& row = b.keep_in[k];
        for (double v : {row.a.x(), row.a.y(), row.b})
          if (!std::isfinite(v)) return issue(Kind::kNonFinite, "keep_in[*] (a row's a or b)", v, "must be finite", z);
      }
    c = first({require_finite(b.guidance, "guidance", z),
               require(std::isfinite(b.consensus_weight) && b.consensus_weight >= 0.0, "consensus_weight",
                       b.consensus_weight, "must be finite and >= 0", z)});
    if (!c.ok()) return c;
    weight_sum += b.consensus_weight;
  }
  if (!(weight_sum > 0.0))
    return issue(Kind::kOutOfRange, "branches[*].consensus_weight", weight_sum, "must not all be 0 (their sum is this)");
  return {};
}

}  // namespace occnav::solver
