// The stacked CMPC NLP and its Ipopt adapter (see the header for the formulation).
#include "support/ipopt_oracle.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <IpoptConfig.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace occnav::oracle {

using solver::kIpx;
using solver::kIpy;
using solver::kItheta;
using solver::kIv;
using solver::kIw;
using solver::kNx;
using solver::StageVec;

// ---- set-up: rows, Jacobian and Hessian structure ----

CmpcNlp::CmpcNlp(const solver::ProblemSpec& p) : p_(p) {
  if (const solver::InputCheck check = p_.validate(); !check.ok()) throw std::invalid_argument(check.describe());
  const int n = p_.horizon, nb = p_.n_branches;
  n_ = nb * n * kNx;
  use_consensus_ = nb >= 2 && p_.n_consensus > 0;

  double weight_sum = 0.0;
  for (int z = 0; z < nb; ++z) weight_sum += p_.branches[z].consensus_weight;
  weight_.resize(nb);
  for (int z = 0; z < nb; ++z) weight_[z] = p_.branches[z].consensus_weight / weight_sum;

  // Rows, branch by branch and stage by stage, then the consensus rows.
  for (int z = 0; z < nb; ++z)
    for (int k = 0; k < n; ++k) {
      for (int i = 0; i < 3; ++i) rows_.push_back({RowKind::kKinematics, z, k, i});
      for (int j = 0; j < p_.branches[z].n_circles(); ++j) rows_.push_back({RowKind::kCircle, z, k, j});
      rows_.push_back({RowKind::kCurvature, z, k, 0});
      rows_.push_back({RowKind::kCurvature, z, k, 1});
      if (p_.limits.a_max > 0.0) rows_.push_back({RowKind::kAccel, z, k, 0});
    }
  if (use_consensus_) {
    const StageVec mask = solver::consensus_mask(p_);
    for (int z = 1; z < nb; ++z)
      for (int k = 0; k < p_.n_consensus; ++k)
        for (int i = 0; i < kNx; ++i)
          if (mask(i) != 0.0) rows_.push_back({RowKind::kConsensus, z, k, i});
  }

  // Jacobian structure: one pass of the value walk at x = 0 (the pattern does not depend on x).
  const std::vector<double> zero(n_, 0.0);
  walk_jacobian(zero.data(), [&](int r, int c, double) {
    jac_rows_.push_back(r);
    jac_cols_.push_back(c);
  });

  // Hessian structure per branch: every stage has its 5 diagonal entries and (θ, px), (θ, py),
  // (py, px) of its own circle rows (a robot axis segment, MovingCircle::body_half_length); stage
  // k ≥ 1 has those
  // plus (v_k, v_{k−1}), (ω_k, ω_{k−1}) from C_acc and (v_k, θ_k) from the kinematic rows of stage k
  // (θ_k is a variable of stage k−1). The θ_k diagonal carries ∂²/∂θ² of those rows.
  for (int z = 0; z < nb; ++z)
    for (int k = 0; k < n; ++k) {
      for (int i = 0; i < kNx; ++i) {
        hess_rows_.push_back(index(z, k, i));
        hess_cols_.push_back(index(z, k, i));
      }
      hess_rows_.push_back(index(z, k, kItheta));
      hess_cols_.push_back(index(z, k, kIpx));
      hess_rows_.push_back(index(z, k, kItheta));
      hess_cols_.push_back(index(z, k, kIpy));
      hess_rows_.push_back(index(z, k, kIpy));
      hess_cols_.push_back(index(z, k, kIpx));
      if (k > 0) {
        hess_rows_.push_back(index(z, k, kIv));
        hess_cols_.push_back(index(z, k - 1, kIv));
        hess_rows_.push_back(index(z, k, kIw));
        hess_cols_.push_back(index(z, k - 1, kIw));
        hess_rows_.push_back(index(z, k, kIv));
        hess_cols_.push_back(index(z, k - 1, kItheta));
      }
    }
}

// Entries 0–4: the diagonal; 5, 6, 7: (θ, px), (θ, py), (py, px); 8, 9, 10 (stage ≥ 1): (v, v_prev),
// (ω, ω_prev), (v, θ_prev), in the order pushed above.
int CmpcNlp::hess_slot(int branch, int stage, int entry) const {
  const int per_branch = 11 * p_.horizon - 3;
  return branch * per_branch + (stage == 0 ? entry : 8 + 11 * (stage - 1) + entry);
}

void CmpcNlp::bounds(double* xl, double* xu, double* gl, double* gu) const {
  for (int i = 0; i < n_; ++i) {
    const bool is_v = i % kNx == kIv;
    xl[i] = is_v ? p_.limits.v_min : -kInfinity;  // input-limit rows 0–1 as bounds
    xu[i] = is_v ? p_.limits.v_max : kInfinity;
  }
  const double da = p_.limits.a_max * p_.dt;
  for (int r = 0; r < n_constraints(); ++r) {
    switch (rows_[r].kind) {
      case RowKind::kKinematics:
      case RowKind::kConsensus: gl[r] = 0.0; gu[r] = 0.0; break;
      case RowKind::kCircle:
      case RowKind::kCurvature: gl[r] = -kInfinity; gu[r] = 0.0; break;
      case RowKind::kAccel: gl[r] = -da; gu[r] = da; break;
    }
  }
}

// ---- objective, eq. (cost) ----

double CmpcNlp::branch_cost(int z, const double* x) const {
  const int n = p_.horizon;
  const double c_acc = p_.weights.w_acc / (p_.dt * p_.dt);
  double j = 0.0;
  for (int k = 0; k < n; ++k) {
    const double* xk = x + index(z, k, 0);
    const double ev = xk[kIv] - p_.v_ref;
    j += p_.weights.w_vel * ev * ev;
    for (int i = 0; i < solver::kNu; ++i) {
      const double before = k > 0 ? x[index(z, k - 1, i)] : p_.u_prev(i);
      const double du = xk[i] - before;
      j += c_acc * du * du;
    }
  }
  const double gx = x[index(z, n - 1, kIpx)] - p_.branches[z].guidance.x();
  const double gy = x[index(z, n - 1, kIpy)] - p_.branches[z].guidance.y();
  return j + p_.weights.w_guide * (gx * gx + gy * gy) + keep_in_cost(z, x);
}

// C_keep (problem.hpp): w·max(0, aᵀp(k+1) + b)² per state; its value at the row.
double CmpcNlp::keep_in_excess(int z, int k, const double* x) const {
  const solver::BranchSpec::KeepInRow& row = p_.branches[z].keep_in[k];
  return std::max(0.0, row.a.x() * x[index(z, k, kIpx)] + row.a.y() * x[index(z, k, kIpy)] + row.b);
}

double CmpcNlp::keep_in_cost(int z, const double* x) const {
  const double w = p_.branches[z].keep_in_weight;
  if (!(w > 0.0)) return 0.0;
  double j = 0.0;
  for (int k = 0; k < p_.horizon; ++k) {
    const double g = keep_in_excess(z, k, x);
    j += w * g * g;
  }
  return j;
}

double CmpcNlp::objective(const double* x) const {
  double j = 0.0;
  for (int z = 0; z < p_.n_branches; ++z) j += weight_[z] * branch_cost(z, x);
  return j;
}

void CmpcNlp::objective_gradient(const double* x, double* grad) const {
  const int n = p_.horizon;
  const double c_acc = p_.weights.w_acc / (p_.dt * p_.dt);
  std::fill(grad, grad + n_, 0.0);
  for (int z = 0; z < p_.n_branches; ++z) {
    const double wz = weight_[z];
    for (int k = 0; k < n; ++k) {
      grad[index(z, k, kIv)] += wz * 2.0 * p_.weights.w_vel * (x[index(z, k, kIv)] - p_.v_ref);
      for (int i = 0; i < solver::kNu; ++i) {
        const double before = k > 0 ? x[index(z, k - 1, i)] : p_.u_prev(i);
        const double g = wz * 2.0 * c_acc * (x[index(z, k, i)] - before);
        grad[index(z, k, i)] += g;
        if (k > 0) grad[index(z, k - 1, i)] -= g;
      }
    }
    grad[index(z, n - 1, kIpx)] += wz * 2.0 * p_.weights.w_guide * (x[index(z, n - 1, kIpx)] - p_.branches[z].guidance.x());
    grad[index(z, n - 1, kIpy)] += wz * 2.0 * p_.weights.w_guide * (x[index(z, n - 1, kIpy)] - p_.branches[z].guidance.y());
    const double w = p_.branches[z].keep_in_weight;
    if (w > 0.0)
      for (int k = 0; k < n; ++k) {
        const double g = keep_in_excess(z, k, x);
        const Eigen::Vector2d& a = p_.branches[z].keep_in[k].a;
        grad[index(z, k, kIpx)] += wz * 2.0 * w * g * a.x();
        grad[index(z, k, kIpy)] += wz * 2.0 * w * g * a.y();
      }
  }
}

// ---- constraints ----

void CmpcNlp::constraints(const double* x, double* g) const {
  const double dt = p_.dt, kappa = p_.limits.kappa_max;
  for (int r = 0; r < n_constraints(); ++r) {
    const Row& row = rows_[r];
    const int z = row.branch, k = row.stage;
    const double* xk = x + index(z, k, 0);
    switch (row.kind) {
      case RowKind::kKinematics: {  // eq. (Hkin): s(k+1) − f(s(k), u(k))
        const double px = k > 0 ? x[index(z, k - 1, kIpx)] : p_.s0(0);
        const double py = k > 0 ? x[index(z, k - 1, kIpy)] : p_.s0(1);
        const double th = k > 0 ? x[index(z, k - 1, kItheta)] : p_.s0(2);
        if (row.component == 0) g[r] = xk[kIpx] - px - xk[kIv] * dt * std::cos(th);
        else if (row.component == 1) g[r] = xk[kIpy] - py - xk[kIv] * dt * std::sin(th);
        else g[r] = xk[kItheta] - th - xk[kIw] * dt;
        break;
      }
      case RowKind::kCircle: {  // eqs. (Gobs), (Grisk): r(k+1)² − ‖p − c(k+1)‖²
        const solver::MovingCircle& c = p_.branches[z].circles[row.component];
        const Eigen::Vector2d ck = c.centre_at(k + 1, dt);
        // A braking region's radius grows with the speed driven into the state (stage k's v).
        const double rk = c.radius_at(k + 1, dt, xk[kIv]);
        double sigma = 0.0;
        const Eigen::Vector2d q =
            c.body_point(Eigen::Vector2d(xk[kIpx], xk[kIpy]), std::cos(xk[kItheta]), std::sin(xk[kItheta]), ck, &sigma);
        const double dx = q.x() - ck.x(), dy = q.y() - ck.y();
        g[r] = rk * rk - (dx * dx + dy * dy);
        break;
      }
      case RowKind::kCurvature:
        g[r] = (row.component == 0 ? xk[kIw] : -xk[kIw]) - kappa * xk[kIv];
        break;
      case RowKind::kAccel:
        g[r] = xk[kIv] - (k > 0 ? x[index(z, k - 1, kIv)] : p_.u_prev(0));
        break;
      case RowKind::kConsensus:
        g[r] = xk[row.component] - x[index(0, k, row.component)];
        break;
    }
  }
}

template <class Emit>
void CmpcNlp::walk_jacobian(const double* x, Emit&& emit) const {
  const double dt = p_.dt, kappa = p_.limits.kappa_max;
  for (int r = 0; r < n_constraints(); ++r) {
    const Row& row = rows_[r];
    const int z = row.branch, k = row.stage;
    const double* xk = x + index(z, k, 0);
    switch (row.kind) {
      case RowKind::kKinematics: {
        const double th = k > 0 ? x[index(z, k - 1, kItheta)] : p_.s0(2);
        const double v = xk[kIv], c = std::cos(th), s = std::sin(th);
        if (row.component == 0) {
          emit(r, index(z, k, kIv), -dt * c);
          emit(r, index(z, k, kIpx), 1.0);
          if (k > 0) {
            emit(r, index(z, k - 1, kIpx), -1.0);
            emit(r, index(z, k - 1, kItheta), v * dt * s);
          }
        } else if (row.component == 1) {
          emit(r, index(z, k, kIv), -dt * s);
          emit(r, index(z, k, kIpy), 1.0);
          if (k > 0) {
            emit(r, index(z, k - 1, kIpy), -1.0);
            emit(r, index(z, k - 1, kItheta), -v * dt * c);
          }
        } else {
          emit(r, index(z, k, kIw), -dt);
          emit(r, index(z, k, kItheta), 1.0);
          if (k > 0) emit(r, index(z, k - 1, kItheta), -1.0);
        }
        break;
      }
      case RowKind::kCircle: {  // ∇g = −2·(q − c) on p, −2·(q − c)·σ*·(−sin θ, cos θ) on θ (problem.hpp)
        const solver::MovingCircle& ci = p_.branches[z].circles[row.component];
        const double c = std::cos(xk[kItheta]), s = std::sin(xk[kItheta]);
        const Eigen::Vector2d ck = ci.centre_at(k + 1, dt);
        double sigma = 0.0;
        const Eigen::Vector2d dq = ci.body_point(Eigen::Vector2d(xk[kIpx], xk[kIpy]), c, s, ck, &sigma) - ck;
        emit(r, index(z, k, kIpx), -2.0 * dq.x());
        emit(r, index(z, k, kIpy), -2.0 * dq.y());
        emit(r, index(z, k, kItheta), -2.0 * sigma * (-s * dq.x() + c * dq.y()));
        // ∂(r(v)²)/∂v = 2·r·r'(v) for a speed-dependent radius (emitted at any v: the pattern).
        if (ci.speed_dependent())
          emit(r, index(z, k, kIv), 2.0 * ci.radius_at(k + 1, dt, xk[kIv]) * ci.radius_speed_slope(xk[kIv]));
        break;
      }
      case RowKind::kCurvature:
        emit(r, index(z, k, kIv), -kappa);
        emit(r, index(z, k, kIw), row.component == 0 ? 1.0 : -1.0);
        break;
      case RowKind::kAccel:
        emit(r, index(z, k, kIv), 1.0);
        if (k > 0) emit(r, index(z, k - 1, kIv), -1.0);
        break;
      case RowKind::kConsensus:
        emit(r, index(z, k, row.component), 1.0);
        emit(r, index(0, k, row.component), -1.0);
        break;
    }
  }
}

void CmpcNlp::jacobian_values(const double* x, double* values) const {
  int i = 0;
  walk_jacobian(x, [&](int, int, double v) { values[i++] = v; });
}

void CmpcNlp::hessian_values(const double* x, double obj_factor, const double* lambda, double* values) const {
  const int n = p_.horizon;
  const double dt = p_.dt;
  const double c_acc = p_.weights.w_acc / (p_.dt * p_.dt);
  std::fill(values, values + nnz_hessian(), 0.0);

  // ∇²J: constant (J is quadratic)
  for (int z = 0; z < p_.n_branches; ++z) {
    const double wz = obj_factor * weight_[z];
    for (int k = 0; k < n; ++k) {
      const double acc_diag = 2.0 * c_acc * (k + 1 < n ? 2.0 : 1.0);  // terms k and k+1 of C_acc
      values[hess_slot(z, k, kIv)] += wz * (2.0 * p_.weights.w_vel + acc_diag);
      values[hess_slot(z, k, kIw)] += wz * acc_diag;
      if (k > 0) {
        values[hess_slot(z, k, 8)] -= wz * 2.0 * c_acc;
        values[hess_slot(z, k, 9)] -= wz * 2.0 * c_acc;
      }
    }
    values[hess_slot(z, n - 1, kIpx)] += wz * 2.0 * p_.weights.w_guide;
    values[hess_slot(z, n - 1, kIpy)] += wz * 2.0 * p_.weights.w_guide;
    // C_keep: 2w·aaᵀ where the row is active (piecewise quadratic)
    const double w = p_.branches[z].keep_in_weight;
    if (w > 0.0)
      for (int k = 0; k < n; ++k) {
        if (!(keep_in_excess(z, k, x) > 0.0)) continue;
        const Eigen::Vector2d& a = p_.branches[z].keep_in[k].a;
        values[hess_slot(z, k, kIpx)] += wz * 2.0 * w * a.x() * a.x();
        values[hess_slot(z, k, kIpy)] += wz * 2.0 * w * a.y() * a.y();
        values[hess_slot(z, k, 7)] += wz * 2.0 * w * a.x() * a.y();
      }
  }

  // Σ λ_i ∇²g_i: unicycle rows (k ≥ 1, where θ_k is a variable) and circle rows
  for (int r = 0; r < n_constraints(); ++r) {
    const Row& row = rows_[r];
    const int z = row.branch, k = row.stage;
    const double lam = lambda[r];
    if (lam == 0.0) continue;
    if (row.kind == RowKind::kKinematics && k > 0 && row.component < 2) {
      const double th = x[index(z, k - 1, kItheta)], v = x[index(z, k, kIv)];
      const double c = std::cos(th), s = std::sin(th);
      if (row.component == 0) {  // −v·Δt·cos θ
        values[hess_slot(z, k, 10)] += lam * dt * s;
        values[hess_slot(z, k - 1, kItheta)] += lam * v * dt * c;
      } else {                   // −v·Δt·sin θ
        values[hess_slot(z, k, 10)] -= lam * dt * c;
        values[hess_slot(z, k - 1, kItheta)] += lam * v * dt * s;
      }
    } else if (row.kind == RowKind::kCircle) {  // −‖q − c‖², q the nearest point of the axis segment
      const solver::MovingCircle& ci = p_.branches[z].circles[row.component];
      const Eigen::Vector2d p(x[index(z, k, kIpx)], x[index(z, k, kIpy)]);
      const double th = x[index(z, k, kItheta)], c = std::cos(th), s = std::sin(th);
      const Eigen::Vector2d ck = ci.centre_at(k + 1, dt);
      double sigma = 0.0;
      const Eigen::Vector2d dq = ci.body_point(p, c, s, ck, &sigma) - ck;
      const Eigen::Vector2d h(c, s), hp(-s, c);
      if (ci.body_half_length > 0.0 && sigma > ci.body_offset - ci.body_half_length &&
          sigma < ci.body_offset + ci.body_half_length) {
        // Interior: ‖q − c‖² = ‖w‖² − (w·h)², w = c − p (the distance to the axis line).
        const Eigen::Vector2d w = ck - p;
        const double wh = w.dot(h), whp = w.dot(hp);
        values[hess_slot(z, k, kIpx)] += lam * (-2.0 + 2.0 * c * c);
        values[hess_slot(z, k, kIpy)] += lam * (-2.0 + 2.0 * s * s);
        values[hess_slot(z, k, 7)] += lam * 2.0 * c * s;
        const Eigen::Vector2d ptheta = -2.0 * (whp * h + wh * hp);
        values[hess_slot(z, k, 5)] += lam * ptheta.x();
        values[hess_slot(z, k, 6)] += lam * ptheta.y();
        values[hess_slot(z, k, kItheta)] += lam * 2.0 * (whp * whp - wh * wh);
      } else {
        // The state point, an offset point or a segment end σ* = o ± a: the point p + σ*·h.
        values[hess_slot(z, k, kIpx)] -= 2.0 * lam;
        values[hess_slot(z, k, kIpy)] -= 2.0 * lam;
        if (sigma != 0.0) {
          // ∂²g/∂px∂θ = 2σ·sin θ, ∂²g/∂py∂θ = −2σ·cos θ, ∂²g/∂θ² = −2σ² + 2σ·((q − c)·h)
          values[hess_slot(z, k, 5)] += lam * 2.0 * sigma * s;
          values[hess_slot(z, k, 6)] -= lam * 2.0 * sigma * c;
          values[hess_slot(z, k, kItheta)] += lam * (-2.0 * sigma * sigma + 2.0 * sigma * dq.dot(h));
        }
      }
      // r(v)² of a speed-dependent radius: ∂²/∂v² = 2·(r'² + r·r''), r'' = 2·speed_gain2 (v > 0).
      const double v = x[index(z, k, kIv)];
      if (ci.speed_dependent() && v > 0.0) {
        const double rk = ci.radius_at(k + 1, dt, v), rp = ci.radius_speed_slope(k + 1, v);
        values[hess_slot(z, k, kIv)] += lam * 2.0 * (rp * rp + rk * 2.0 * ci.speed_gain2);
      }
    }
  }
}

// ---- guesses, conversions, assessment ----

std::vector<double> CmpcNlp::cold_start() const {
  std::vector<double> x(n_);
  solver::Input u = p_.u_prev;
  u(0) = std::clamp(u(0), p_.limits.v_min, p_.limits.v_max);
  u(1) = std::clamp(u(1), -p_.limits.kappa_max * u(0), p_.limits.kappa_max * u(0));
  for (int z = 0; z < p_.n_branches; ++z) {
    solver::State s = p_.s0;
    for (int k = 0; k < p_.horizon; ++k) {
      s = solver::unicycle_step(s, u, p_.dt);
      StageVec xk;
      xk << u, s;
      for (int i = 0; i < kNx; ++i) x[index(z, k, i)] = xk(i);
    }
  }
  return x;
}

std::vector<double> CmpcNlp::pack(const std::vector<const StageVec*>& stages) const {
  if (static_cast<int>(stages.size()) != p_.n_branches) throw std::invalid_argument("CmpcNlp::pack: one stage array per branch");
  std::vector<double> x(n_);
  for (int z = 0; z < p_.n_branches; ++z)
    for (int k = 0; k < p_.horizon; ++k)
      for (int i = 0; i < kNx; ++i) x[index(z, k, i)] = stages[z][k](i);
  return x;
}

StageVec CmpcNlp::stage(const double* x, int branch, int k) const {
  return Eigen::Map<const StageVec>(x + index(branch, k, 0));
}

SolutionQuality assess(const CmpcNlp& nlp, const double* x) {
  const solver::ProblemSpec& p = nlp.problem();
  SolutionQuality q;
  q.objective = nlp.objective(x);
  std::vector<StageVec> st(p.horizon);
  for (int z = 0; z < p.n_branches; ++z) {
    q.branch_cost.push_back(nlp.branch_cost(z, x));
    for (int k = 0; k < p.horizon; ++k) st[k] = nlp.stage(x, z, k);
    const solver::Feasibility f = solver::feasibility(p, z, st.data());
    q.worst.kin = std::max(q.worst.kin, f.kin);
    q.worst.circle = std::max(q.worst.circle, f.circle);
    q.worst.input = std::max(q.worst.input, f.input);
  }
  q.max_violation = q.worst.max();
  if (nlp.has_consensus()) {
    const StageVec mask = solver::consensus_mask(p);
    std::vector<StageVec> mean(p.n_consensus, StageVec::Zero());
    for (int k = 0; k < p.n_consensus; ++k)
      for (int z = 0; z < p.n_branches; ++z) mean[k] += nlp.branch_weight(z) * nlp.stage(x, z, k);
    for (int z = 0; z < p.n_branches; ++z) {
      double r2 = 0.0;
      for (int k = 0; k < p.n_consensus; ++k) r2 += mask.cwiseProduct(nlp.stage(x, z, k) - mean[k]).squaredNorm();
      q.consensus_residual = std::max(q.consensus_residual, std::sqrt(r2));
    }
  }
  return q;
}

double max_position_difference(const CmpcNlp& nlp, const double* a, const double* b) {
  const solver::ProblemSpec& p = nlp.problem();
  double d = 0.0;
  for (int z = 0; z < p.n_branches; ++z)
    for (int k = 0; k < p.horizon; ++k) {
      const double dx = a[nlp.index(z, k, kIpx)] - b[nlp.index(z, k, kIpx)];
      const double dy = a[nlp.index(z, k, kIpy)] - b[nlp.index(z, k, kIpy)];
      d = std::max(d, std::hypot(dx, dy));
    }
  return d;
}

// ---- the Ipopt adapter ----

namespace {

using Ipopt::Index;
using Ipopt::Number;

class CmpcTnlp final : public Ipopt::TNLP {
 public:
  CmpcTnlp(const CmpcNlp& nlp, const std::vector<double>& x0, OracleResult& out) : nlp_(nlp), x0_(x0), out_(out) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = nlp_.n_variables();
    m = nlp_.n_constraints();
    nnz_jac = nlp_.nnz_jacobian();
    nnz_h = nlp_.nnz_hessian();
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index, Number* xl, Number* xu, Index, Number* gl, Number* gu) override {
    nlp_.bounds(xl, xu, gl, gu);
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index, bool init_lambda,
                          Number*) override {
    if (init_z || init_lambda) return false;  // multipliers: Ipopt's own initialisation
    if (init_x) std::copy_n(x0_.begin(), n, x);
    return true;
  }
  bool get_constraints_linearity(Index m, LinearityType* types) override {
    for (Index r = 0; r < m; ++r) {
      const CmpcNlp::RowKind k = nlp_.row(r).kind;
      const bool linear = k == CmpcNlp::RowKind::kCurvature || k == CmpcNlp::RowKind::kAccel ||
                          k == CmpcNlp::RowKind::kConsensus ||
                          (k == CmpcNlp::RowKind::kKinematics && (nlp_.row(r).stage == 0 || nlp_.row(r).component == 2));
      types[r] = linear ? LINEAR : NON_LINEAR;
    }
    return true;
  }
  bool eval_f(Index, const Number* x, bool, Number& f) override {
    f = nlp_.objective(x);
    return std::isfinite(f);
  }
  bool eval_grad_f(Index, const Number* x, bool, Number* g) override {
    nlp_.objective_gradient(x, g);
    return true;
  }
  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    nlp_.constraints(x, g);
    return true;
  }
  bool eval_jac_g(Index, const Number* x, bool, Index, Index nele, Index* rows, Index* cols, Number* values) override {
    if (values == nullptr) {
      std::copy_n(nlp_.jacobian_rows().begin(), nele, rows);
      std::copy_n(nlp_.jacobian_cols().begin(), nele, cols);
    } else {
      nlp_.jacobian_values(x, values);
    }
    return true;
  }
  bool eval_h(Index, const Number* x, bool, Number obj_factor, Index, const Number* lambda, bool, Index nele,
              Index* rows, Index* cols, Number* values) override {
    if (values == nullptr) {
      std::copy_n(nlp_.hessian_rows().begin(), nele, rows);
      std::copy_n(nlp_.hessian_cols().begin(), nele, cols);
    } else {
      nlp_.hessian_values(x, obj_factor, lambda, values);
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number obj, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    out_.x.assign(x, x + n);
    out_.objective = obj;
  }

 private:
  const CmpcNlp& nlp_;
  const std::vector<double>& x0_;
  OracleResult& out_;
};

const char* status_name(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "solve_succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "solved_to_acceptable_level";
    case Ipopt::Infeasible_Problem_Detected: return "infeasible_problem_detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "search_direction_too_small";
    case Ipopt::Diverging_Iterates: return "diverging_iterates";
    case Ipopt::User_Requested_Stop: return "user_requested_stop";
    case Ipopt::Feasible_Point_Found: return "feasible_point_found";
    case Ipopt::Maximum_Iterations_Exceeded: return "maximum_iterations_exceeded";
    case Ipopt::Restoration_Failed: return "restoration_failed";
    case Ipopt::Error_In_Step_Computation: return "error_in_step_computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "maximum_cputime_exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "not_enough_degrees_of_freedom";
    case Ipopt::Invalid_Problem_Definition: return "invalid_problem_definition";
    case Ipopt::Invalid_Option: return "invalid_option";
    case Ipopt::Invalid_Number_Detected: return "invalid_number_detected";
    default: return "internal_error";
  }
}

}  // namespace

struct IpoptOracle::Impl {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
};

IpoptOracle::IpoptOracle(OracleOptions options) : options_(std::move(options)), impl_(std::make_unique<Impl>()) {
  impl_->app = IpoptApplicationFactory();
  Ipopt::OptionsList& o = *impl_->app->Options();
  o.SetStringValue("sb", "yes");  // no banner
  o.SetIntegerValue("print_level", options_.print_level);
  o.SetNumericValue("tol", options_.tol);
  o.SetNumericValue("constr_viol_tol", options_.constr_viol_tol);
  o.SetIntegerValue("max_iter", options_.max_iter);
  o.SetNumericValue("max_cpu_time", options_.max_cpu_time);
  o.SetStringValue("mu_strategy", options_.mu_strategy);
  o.SetStringValue("linear_solver", options_.linear_solver);
  o.SetStringValue("hessian_approximation", options_.exact_hessian ? "exact" : "limited-memory");
  if (impl_->app->Initialize() != Ipopt::Solve_Succeeded)
    throw std::runtime_error("IpoptOracle: Ipopt failed to initialise (bad option?)");
}

IpoptOracle::~IpoptOracle() = default;

OracleResult IpoptOracle::solve(const CmpcNlp& nlp, const std::vector<double>& x0) {
  if (static_cast<int>(x0.size()) != nlp.n_variables())
    throw std::invalid_argument("IpoptOracle::solve: initial guess has the wrong size");
  OracleResult out;
  Ipopt::SmartPtr<Ipopt::TNLP> tnlp = new CmpcTnlp(nlp, x0, out);
  const auto t0 = std::chrono::steady_clock::now();
  const Ipopt::ApplicationReturnStatus st = impl_->app->OptimizeTNLP(tnlp);
  out.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.status = static_cast<int>(st);
  out.status_text = status_name(st);
  out.converged = st == Ipopt::Solve_Succeeded || st == Ipopt::Solved_To_Acceptable_Level;
  if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = impl_->app->Statistics(); Ipopt::IsValid(stats))
    out.iterations = stats->IterationCount();
  if (out.x.empty()) out.x = x0;  // Ipopt stopped before finalize_solution (set-up error)
  out.objective = nlp.objective(out.x.data());
  return out;
}

std::string ipopt_version() { return IPOPT_VERSION; }

}  // namespace occnav::oracle
