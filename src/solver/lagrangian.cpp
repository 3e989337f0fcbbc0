// Augmented Lagrangian of one branch, eq. (ALM): value, gradient, Gauss-Newton Hessian blocks,
// feasibility and multiplier updates. One templated pass serves value-only and derivative calls so
// the two can never disagree.
#include "occnav/solver/lagrangian.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace occnav::solver {

void BranchDuals::set_zero() {
  for (auto& v : kin) v.setZero();
  for (auto& row : circle) row.fill(0.0);
  for (auto& v : input) v.setZero();
  for (auto& v : cons) v.setZero();
  penalty_scale = 1.0;
}

StageVec consensus_mask(const ProblemSpec& p) {
  StageVec m = StageVec::Ones();
  if (!p.consensus_on_inputs) m.head<kNu>().setZero();
  return m;
}

namespace {

// sin and cos of one angle in one libm call (the compiler fuses std::sin/std::cos pairs only in
// some paths; the value-only pass called both separately, two calls per stage).
inline void sin_cos(double a, double& s, double& c) { ::sincos(a, &s, &c); }

// Input-limit row i of stage k (problem.hpp): g = a·(v_k, ω_k) + a_prev·v_{k−1} + b.
struct LinearRow {
  Eigen::Vector2d a;
  double a_prev;
  double b;
};
inline int input_rows(const ProblemSpec& p) { return p.limits.a_max > 0.0 ? 6 : 4; }
inline LinearRow input_row(const ProblemSpec& p, int i) {
  const InputLimits& l = p.limits;
  const double da = l.a_max * p.dt;
  switch (i) {
    case 0: return {{1.0, 0.0}, 0.0, -l.v_max};             // v − v_max
    case 1: return {{-1.0, 0.0}, 0.0, l.v_min};             // v_min − v
    case 2: return {{-l.kappa_max, 1.0}, 0.0, 0.0};         // ω − κ·v
    case 3: return {{-l.kappa_max, -1.0}, 0.0, 0.0};        // −ω − κ·v
    case 4: return {{1.0, 0.0}, -1.0, -da};                 // Δv − a·Δt
    default: return {{-1.0, 0.0}, 1.0, -da};                // −Δv − a·Δt
  }
}

// H_kin of stage k, eq. (Hkin): h = s(k+1) − f(s(k), u(k), Δt). Its Jacobians (with
// respect to stage k, and to the state columns of stage k−1) are sparse; evaluate() uses them
// entry by entry.
inline State kin_residual(const State& sk, const StageVec& xk, double dt) {
  double c = 0.0, s = 0.0;
  sin_cos(sk(2), s, c);
  const double v = xk(kIv), w = xk(kIw);
  return State(xk(kIpx) - sk(0) - v * dt * c, xk(kIpy) - sk(1) - v * dt * s, xk(kItheta) - sk(2) - w * dt);
}

// kDerivs: also the gradient; kHess (only with kDerivs): also the Gauss-Newton Hessian blocks.
// The gradient is computed by the same operations with or without kHess.
template <bool kDerivs, bool kHess = kDerivs>
double evaluate(const ProblemSpec& p, int z, const StageVec* x, const BranchDuals& du, const ConsensusTerm& cons,
                PenaltyRule rule, StageVec* grad, StageMat* d, StageMat* e) {
  const int n = p.horizon;
  const double dt = p.dt;
  const BranchSpec& br = p.branches[z];
  const CostWeights& w = p.weights;
  const double c_acc = w.w_acc / (dt * dt);
  const double rho_kin = du.penalty_scale * p.penalties.rho_kin;
  const int n_in = input_rows(p);
  std::array<LinearRow, kNumInputLimits> rows;
  for (int i = 0; i < n_in; ++i) rows[i] = input_row(p, i);
  const bool has_segments = br.any_body_segment();  // cos/sin θ needed per stage
  if constexpr (kDerivs) {
    for (int k = 0; k < n; ++k) {
      grad[k].setZero();
      if constexpr (kHess) {
        d[k].setZero();
        e[k].setZero();
      }
    }
  }
  double L = 0.0;
  // cos/sin of θ(k), carried from stage to stage: stage k computes those of θ(k+1) once, for its
  // own circles and for H_kin of stage k+1 (one cos/sin per stage).
  double cos_k = 0.0, sin_k = 0.0;
  sin_cos(p.s0(2), sin_k, cos_k);
  for (int k = 0; k < n; ++k) {
    const StageVec& xk = x[k];
    const bool has_prev = k > 0;
    const Input u_before = has_prev ? input_of(x[k - 1]) : p.u_prev;  // u(k−1)
    const State s_k = has_prev ? state_of(x[k - 1]) : p.s0;           // s(k)

    // C_vel of eq. (cost): w_vel·(v_k − v_ref)²
    const double ev = xk(kIv) - p.v_ref;
    L += w.w_vel * ev * ev;
    if constexpr (kDerivs) {
      grad[k](kIv) += 2.0 * w.w_vel * ev;
      if constexpr (kHess) d[k](kIv, kIv) += 2.0 * w.w_vel;
    }

    // C_acc of eq. (cost): w_acc·((u_k − u_{k−1})/Δt)², both components
    for (int i = 0; i < kNu; ++i) {
      const double du_i = xk(i) - u_before(i);
      L += c_acc * du_i * du_i;
      if constexpr (kDerivs) {
        grad[k](i) += 2.0 * c_acc * du_i;
        if constexpr (kHess) d[k](i, i) += 2.0 * c_acc;
        if (has_prev) {
          grad[k - 1](i) -= 2.0 * c_acc * du_i;
          if constexpr (kHess) {
            d[k - 1](i, i) += 2.0 * c_acc;
            e[k](i, i) -= 2.0 * c_acc;
          }
        }
      }
    }

    // H_kin, eq. (Hkin): λ_kinᵀh + ρ_kin‖h‖². The Jacobians are sparse (kin_residual); their
    // products with m = λ_kin + 2ρ_kin·h and the Gauss-Newton blocks 2ρ_kin·JᵀJ are written out
    // entry by entry (the generic 5×5 products were a third of a plan()).
    {
      const double cth = cos_k, sth = sin_k;
      const double v = xk(kIv), vdt = v * dt;
      const State h(xk(kIpx) - s_k(0) - vdt * cth, xk(kIpy) - s_k(1) - vdt * sth, xk(kItheta) - s_k(2) - xk(kIw) * dt);
      const State& lk = du.kin[k];
      L += lk(0) * h(0) + lk(1) * h(1) + lk(2) * h(2) + rho_kin * (h(0) * h(0) + h(1) * h(1) + h(2) * h(2));
      if constexpr (kDerivs) {
        const double a = 2.0 * rho_kin;
        const double m0 = lk(0) + a * h(0), m1 = lk(1) + a * h(1), m2 = lk(2) + a * h(2);
        // ∂h/∂x_k: rows (−Δt·cosθ_k, 0, 1, 0, 0), (−Δt·sinθ_k, 0, 0, 1, 0), (0, −Δt, 0, 0, 1)
        StageVec& gk = grad[k];
        gk(kIv) -= dt * (cth * m0 + sth * m1);
        gk(kIw) -= dt * m2;
        gk(kIpx) += m0;
        gk(kIpy) += m1;
        gk(kItheta) += m2;
        if constexpr (kHess) {
          StageMat& dk = d[k];
          const double adt = a * dt;
          dk(kIv, kIv) += adt * dt;  // Δt²(cos² + sin²)
          dk(kIv, kIpx) -= adt * cth;
          dk(kIpx, kIv) -= adt * cth;
          dk(kIv, kIpy) -= adt * sth;
          dk(kIpy, kIv) -= adt * sth;
          dk(kIw, kIw) += adt * dt;
          dk(kIw, kItheta) -= adt;
          dk(kItheta, kIw) -= adt;
          dk(kIpx, kIpx) += a;
          dk(kIpy, kIpy) += a;
          dk(kItheta, kItheta) += a;
        }
        if (has_prev) {
          // ∂h/∂s(k) (state columns of stage k−1): rows (−1, 0, q0), (0, −1, q1), (0, 0, −1)
          // with q0 = vΔt·sinθ_k, q1 = −vΔt·cosθ_k
          const double q0 = vdt * sth, q1 = -vdt * cth;
          StageVec& gp = grad[k - 1];
          gp(kIpx) -= m0;
          gp(kIpy) -= m1;
          gp(kItheta) += q0 * m0 + q1 * m1 - m2;
          if constexpr (kHess) {
            StageMat& dp = d[k - 1];
            dp(kIpx, kIpx) += a;
            dp(kIpy, kIpy) += a;
            dp(kIpx, kItheta) -= a * q0;
            dp(kItheta, kIpx) -= a * q0;
            dp(kIpy, kItheta) -= a * q1;
            dp(kItheta, kIpy) -= a * q1;
            dp(kItheta, kItheta) += a * (q0 * q0 + q1 * q1 + 1.0);
            // 2ρ·(∂h/∂x_k)ᵀ(∂h/∂s(k)); the (v, θ) entry is −Δt(cosθ·q0 + sinθ·q1) = 0
            StageMat& ek = e[k];
            const double adt = a * dt;
            ek(kIv, kIpx) += adt * cth;
            ek(kIv, kIpy) += adt * sth;
            ek(kIw, kItheta) += adt;
            ek(kIpx, kIpx) -= a;
            ek(kIpx, kItheta) += a * q0;
            ek(kIpy, kIpy) -= a;
            ek(kIpy, kItheta) += a * q1;
            ek(kItheta, kItheta) -= a;
          }
        }
      }
    }

    // Circles at s(k+1), eqs. (Gobs), (Grisk): g = r(k+1)² − ‖q − c(k+1)‖², q the nearest point
    // of the robot's axis segment (problem.hpp)
    {
      const Eigen::Vector2d pk = xk.segment<2>(kIpx);
      if (has_segments || k + 1 < n) {
        sin_cos(xk(kItheta), sin_k, cos_k);  // θ(k+1)
      }
      const double cth = has_segments ? cos_k : 1.0;
      const double sth = has_segments ? sin_k : 0.0;
      for (int j = 0; j < br.n_circles(); ++j) {
        const MovingCircle& ci = br.circles[j];
        const double lam = du.circle[k][j];
        const Eigen::Vector2d ck = ci.centre_at(k + 1, dt);
        double sigma = 0.0;
        const Eigen::Vector2d dp = ci.body_point(pk, cth, sth, ck, &sigma) - ck;
        const bool by_speed = ci.speed_dependent();
        const double rk = by_speed ? ci.radius_at(k + 1, dt, xk(kIv)) : ci.radius_at(k + 1, dt);
        const double g = rk * rk - dp.squaredNorm();
        if (g <= 0.0 && lam == 0.0) continue;  // inactive and no multiplier: contributes nothing
        const double rho = du.penalty_scale * (j < br.n_obstacles ? p.penalties.rho_obs : p.penalties.rho_risk);
        const bool active = g > 0.0 || (rule == PenaltyRule::kActiveOrDual && lam > 0.0);
        L += lam * g + (active ? rho * g * g : 0.0);
        if constexpr (kDerivs) {
          const Eigen::Vector2d dg = -2.0 * dp;  // ∇_p g
          const double m = lam + (active ? 2.0 * rho * g : 0.0);
          grad[k].segment<2>(kIpx) += m * dg;
          if (!by_speed && sigma == 0.0) {
            if (kHess && active) d[k].block<2, 2>(kIpx, kIpx).noalias() += (2.0 * rho) * (dg * dg.transpose());
            continue;
          }
          // The general row: ∂g/∂θ = ∇_q g · σ*·(−sin θ, cos θ) for a point of the axis segment
          // (envelope theorem, problem.hpp), and ∂g/∂v = 2·r·∂r/∂v for a speed-dependent radius;
          // Gauss-Newton couples them all.
          StageVec jg = StageVec::Zero();
          jg.segment<2>(kIpx) = dg;
          jg(kItheta) = sigma * (-sth * dg.x() + cth * dg.y());
          if (by_speed) jg(kIv) = 2.0 * rk * ci.radius_speed_slope(xk(kIv));
          grad[k](kItheta) += m * jg(kItheta);
          grad[k](kIv) += m * jg(kIv);
          if (kHess && active) d[k].noalias() += (2.0 * rho) * (jg * jg.transpose());
        }
      }
    }

    // Keep-in row at s(k+1) (problem.hpp, ours): w·max(0, aᵀp + b)²
    if (br.keep_in_weight > 0.0) {
      const BranchSpec::KeepInRow& row = br.keep_in[k];
      const double g = row.a.x() * xk(kIpx) + row.a.y() * xk(kIpy) + row.b;
      if (g > 0.0) {
        L += br.keep_in_weight * g * g;
        if constexpr (kDerivs) {
          grad[k].segment<2>(kIpx) += (2.0 * br.keep_in_weight * g) * row.a;
          if constexpr (kHess) d[k].block<2, 2>(kIpx, kIpx).noalias() += (2.0 * br.keep_in_weight) * (row.a * row.a.transpose());
        }
      }
    }

    // Input limits (problem.hpp rows), linear inequalities with squared penalties
    {
      const double rho = du.penalty_scale * p.penalties.rho_input;
      for (int i = 0; i < n_in; ++i) {
        const LinearRow& r = rows[i];
        const double lam = du.input[k](i);
        const double g = r.a.dot(xk.head<2>()) + r.a_prev * u_before(0) + r.b;
        if (g <= 0.0 && lam == 0.0) continue;
        const bool active = g > 0.0 || (rule == PenaltyRule::kActiveOrDual && lam > 0.0);
        L += lam * g + (active ? rho * g * g : 0.0);
        if constexpr (kDerivs) {
          const double m = lam + (active ? 2.0 * rho * g : 0.0);
          grad[k].head<2>() += m * r.a;
          if (has_prev) grad[k - 1](kIv) += m * r.a_prev;
          if (kHess && active) {
            d[k].topLeftCorner<2, 2>().noalias() += (2.0 * rho) * (r.a * r.a.transpose());
            if (has_prev && r.a_prev != 0.0) {
              d[k - 1](kIv, kIv) += 2.0 * rho * r.a_prev * r.a_prev;
              e[k].block<2, 1>(0, kIv) += (2.0 * rho * r.a_prev) * r.a;
            }
          }
        }
      }
    }

    // Consensus, eq. (consensus_) with the proximal term of eq. (ALM)
    if (k < cons.n_steps) {
      const StageVec diff = cons.mask.cwiseProduct(xk - cons.target[k]);
      L += du.cons[k].cwiseProduct(cons.mask).dot(diff) + cons.rho * diff.squaredNorm();
      if constexpr (kDerivs) {
        grad[k] += cons.mask.cwiseProduct(du.cons[k] + 2.0 * cons.rho * diff);
        if constexpr (kHess) d[k].diagonal() += (2.0 * cons.rho) * cons.mask;
      }
    }
  }

  // C_guide of eq. (cost) at the terminal state s(N)
  {
    const Eigen::Vector2d dp = x[n - 1].segment<2>(kIpx) - br.guidance;
    L += w.w_guide * dp.squaredNorm();
    if constexpr (kDerivs) {
      grad[n - 1].segment<2>(kIpx) += 2.0 * w.w_guide * dp;
      if constexpr (kHess) {
        d[n - 1](kIpx, kIpx) += 2.0 * w.w_guide;
        d[n - 1](kIpy, kIpy) += 2.0 * w.w_guide;
      }
    }
  }
  return L;
}

}  // namespace

double lagrangian(const ProblemSpec& p, int branch, const StageVec* x, const BranchDuals& duals,
                  const ConsensusTerm& cons, PenaltyRule rule) {
  return evaluate<false>(p, branch, x, duals, cons, rule, nullptr, nullptr, nullptr);
}

double linearize(const ProblemSpec& p, int branch, const StageVec* x, const BranchDuals& duals,
                 const ConsensusTerm& cons, PenaltyRule rule, StageVec* grad, StageMat* d, StageMat* e) {
  return evaluate<true>(p, branch, x, duals, cons, rule, grad, d, e);
}

double gradient(const ProblemSpec& p, int branch, const StageVec* x, const BranchDuals& duals,
                const ConsensusTerm& cons, PenaltyRule rule, StageVec* grad) {
  return evaluate<true, false>(p, branch, x, duals, cons, rule, grad, nullptr, nullptr);
}

Feasibility feasibility(const ProblemSpec& p, int branch, const StageVec* x) {
  Feasibility f;
  const BranchSpec& br = p.branches[branch];
  const bool has_segments = br.any_body_segment();
  const int n_in = input_rows(p);
  for (int k = 0; k < p.horizon; ++k) {
    const State s_k = k > 0 ? state_of(x[k - 1]) : p.s0;
    const Input u_before = k > 0 ? input_of(x[k - 1]) : p.u_prev;
    const State h = kin_residual(s_k, x[k], p.dt);
    f.kin = std::max(f.kin, h.cwiseAbs().maxCoeff());
    const Eigen::Vector2d pk = x[k].segment<2>(kIpx);
    double cth = 1.0, sth = 0.0;
    if (has_segments) sin_cos(x[k](kItheta), sth, cth);
    for (int j = 0; j < br.n_circles(); ++j) {
      const MovingCircle& ci = br.circles[j];
      const Eigen::Vector2d ck = ci.centre_at(k + 1, p.dt);
      double sigma = 0.0;
      f.circle = std::max(f.circle, ci.radius_at(k + 1, p.dt, x[k](kIv)) - (ci.body_point(pk, cth, sth, ck, &sigma) - ck).norm());
    }
    for (int i = 0; i < n_in; ++i) {
      const LinearRow r = input_row(p, i);
      f.input = std::max(f.input, r.a.dot(x[k].head<2>()) + r.a_prev * u_before(0) + r.b);
    }
  }
  // NaN-propagating: a non-finite point is never reported feasible.
  if (!x[0].allFinite()) f.kin = std::numeric_limits<double>::infinity();
  return f;
}

Feasibility update_constraint_duals(const ProblemSpec& p, int branch, const StageVec* x, BranchDuals& du) {
  Feasibility f;  // of x, by the same operations as feasibility()
  const BranchSpec& br = p.branches[branch];
  const bool has_segments = br.any_body_segment();
  Penalties rho = p.penalties;
  rho.rho_kin *= du.penalty_scale;
  rho.rho_obs *= du.penalty_scale;
  rho.rho_risk *= du.penalty_scale;
  rho.rho_input *= du.penalty_scale;
  const int n_in = input_rows(p);
  for (int k = 0; k < p.horizon; ++k) {
    const State s_k = k > 0 ? state_of(x[k - 1]) : p.s0;
    const Input u_before = k > 0 ? input_of(x[k - 1]) : p.u_prev;
    // eq. (constrained3): λ_kin ← λ_kin + 2ρ_kin·H_kin
    const State h = kin_residual(s_k, x[k], p.dt);
    f.kin = std::max(f.kin, h.cwiseAbs().maxCoeff());
    du.kin[k] += 2.0 * rho.rho_kin * h;
    // eqs. (constrained1), (constrained2), with the max of the standard inequality update
    const Eigen::Vector2d pk = x[k].segment<2>(kIpx);
    double cth = 1.0, sth = 0.0;
    if (has_segments) sin_cos(x[k](kItheta), sth, cth);
    for (int j = 0; j < br.n_circles(); ++j) {
      const MovingCircle& ci = br.circles[j];
      const double rk = ci.radius_at(k + 1, p.dt, x[k](kIv));
      const Eigen::Vector2d ck = ci.centre_at(k + 1, p.dt);
      double sigma = 0.0;
      const double d2 = (ci.body_point(pk, cth, sth, ck, &sigma) - ck).squaredNorm();
      f.circle = std::max(f.circle, rk - std::sqrt(d2));
      const double g = rk * rk - d2;
      const double r = j < br.n_obstacles ? rho.rho_obs : rho.rho_risk;
      du.circle[k][j] = std::max(0.0, du.circle[k][j] + 2.0 * r * g);
    }
    // Input limits, same rule
    for (int i = 0; i < n_in; ++i) {
      const LinearRow r = input_row(p, i);
      const double g = r.a.dot(x[k].head<2>()) + r.a_prev * u_before(0) + r.b;
      f.input = std::max(f.input, g);
      du.input[k](i) = std::max(0.0, du.input[k](i) + 2.0 * rho.rho_input * g);
    }
  }
  if (!x[0].allFinite()) f.kin = std::numeric_limits<double>::infinity();
  return f;
}

}  // namespace occnav::solver
