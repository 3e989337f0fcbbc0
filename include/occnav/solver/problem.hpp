// Problem data of the branch-MPC solver: one shared horizon set-up and up to kMaxBranches branches
// (paper Section IV-B, eqs. (cost), (Hkin), (Gobs), (Grisk), (consensus_)). Plain values with
// fixed maximum capacities, so building, copying and solving a problem never touches the heap.
//
// Variables of one branch, ordered by stage (this ordering makes the Newton matrix
// block-tridiagonal with 5×5 blocks, see block_tridiagonal.hpp):
//
//   stage k = 0 … N−1:  x_k = (v_k, ω_k, px_{k+1}, py_{k+1}, θ_{k+1})
//                             └ input u(k) ┘ └──── state s(k+1) ────┘
//
// The state s(0) is the measured state: it is data, not a variable, and every branch shares it by
// construction.
//
// Units: metres, seconds, radians; v in m/s, ω in rad/s. World frame as in core/geometry.hpp.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

namespace occnav::solver {

// ---- capacities (the workspace is allocated once for these) ----
inline constexpr int kMaxBranches = 8;         // branches of one problem
inline constexpr int kMaxHorizon = 64;         // steps N
inline constexpr int kMaxCirclesPerStep = 64;  // obstacle + risk circles of one branch

// ---- dimensions ----
inline constexpr int kNu = 2;  // input u = (v, ω)
inline constexpr int kNs = 3;  // state s = (px, py, θ), eq. (robotstate)
inline constexpr int kNx = 5;  // stage vector x_k = (u(k), s(k+1))
inline constexpr int kNumInputLimits = 6;  // rows of the input-limit inequalities per stage (below)

using State = Eigen::Matrix<double, kNs, 1>;        // (px m, py m, θ rad)
using Input = Eigen::Matrix<double, kNu, 1>;        // (v m/s, ω rad/s)
using StageVec = Eigen::Matrix<double, kNx, 1>;     // (v, ω, px, py, θ) of one stage
using StageMat = Eigen::Matrix<double, kNx, kNx>;   // one 5×5 block of the Newton matrix

// Index of each component inside a StageVec.
inline constexpr int kIv = 0, kIw = 1, kIpx = 2, kIpy = 3, kItheta = 4;

// Discrete unicycle, eq. (ctrl system detail): s(k+1) = f(s(k), u(k), Δt).
inline State unicycle_step(const State& s, const Input& u, double dt) {
  return State(s(0) + u(0) * dt * std::cos(s(2)), s(1) + u(0) * dt * std::sin(s(2)), s(2) + u(1) * dt);
}

// What is wrong with a problem's data, or nothing (ok()): the answer of ProblemSpec::validate and
// of BranchSpec's add_* methods. Plain values (no heap): the text is built only by describe().
// The field is named by its path in ProblemSpec, e.g. "branches[1].circles[3].r" or "s0[2]".
struct [[nodiscard]] InputCheck {
  enum class Kind {
    kOk,
    kNonFinite,         // NaN or ±inf where a finite number is needed
    kOutOfRange,        // finite, but outside the field's range
    kCapacityExceeded,  // more branches, steps or circles than the workspace holds (capacities above)
    kOutOfOrder,        // an obstacle added after a risk circle
  };
  Kind kind = Kind::kOk;
  const char* field = "";        // member name in its owner (ProblemSpec, BranchSpec or MovingCircle)
  int branch = -1;               // index into ProblemSpec::branches, −1: not a branch's field
  int circle = -1;               // index into BranchSpec::circles, −1: not a circle's field
  int component = -1;            // vector component, −1: a scalar field (or the whole vector)
  double value = 0.0;            // the offending value
  const char* requirement = "";  // what the field must satisfy

  bool ok() const { return kind == Kind::kOk; }
  std::string path() const;      // "branches[1].circles[3].r"
  std::string describe() const;  // "solver: branches[1].circles[3].r = -0.5: must be finite and >= 0 m"
};
const char* to_string(InputCheck::Kind k);

// A keep-out circle moving at constant velocity: centre at step j is c(j) = c0 + vel·j·Δt, where
// j = 0 is the measured state s(0). Used for eq. (Gobs) (visible obstacles, with their predicted
// motion) and eq. (Grisk) (risk regions, vel = 0). The constraint at state s(j), j = 1 … N, is
//   g = r² − ‖q(j) − c(j)‖² ≤ 0        (m²)
// where q is the point of the robot's axis segment {p + σ·h : |σ| ≤ a}, h = (cos θ, sin θ), nearest
// to c: σ* = clamp((c − p)·h, o − a, o + a) (o = body_offset, 0 but for a robot planned at a point
// behind its footprint centre). With a = body_half_length > 0 the robot is a capsule (the
// segment swept by a disc; planning/footprint.hpp) and ‖q − c‖ is the distance from c to its axis,
// so the constraint keeps the capsule out of the circle. g is continuously differentiable: by the
// envelope theorem ∇_p g = −2(q − c) and ∂g/∂θ = −2(q − c)·σ*·(−sin θ, cos θ) in both the clamped
// and the interior case. a = 0 is the paper's circle about the state point.
struct MovingCircle {
  Eigen::Vector2d c0 = Eigen::Vector2d::Zero();   // centre at step 0, m
  Eigen::Vector2d vel = Eigen::Vector2d::Zero();  // centre velocity, m/s
  double r = 0.0;  // keep-out radius, m: already includes the robot's bounding radius and margin
  // Growing radius (time-indexed risk regions, risk_regions.hpp): with growth > 0 the radius at
  // step j is min(r, r_start + growth·j·Δt), so r is the final (largest) radius. growth = 0: r at
  // every step.
  double r_start = 0.0;  // radius at step 0, m (used only when growth > 0)
  double growth = 0.0;   // radius growth rate, m/s (≥ 0)
  // Speed-dependent radius (braking risk regions, risk_regions.hpp): the keep-out radius of state
  // s(k+1) adds speed_gain·v_k + speed_gain2·v_k², with v_k = u(k) the speed driven into that
  // state (stage k's own input). Both ≥ 0; 0: the radius does not depend on the speed.
  double speed_gain = 0.0;   // s
  double speed_gain2 = 0.0;  // s²/m
  // Half-length a of the robot's axis segment, m (≥ 0; 0: the state point itself).
  double body_half_length = 0.0;
  // Offset o of the segment's midpoint ahead of the state point, m: the segment is
  // {p + σ·h : o − a ≤ σ ≤ o + a}. A car planned at its rear axle (the point that moves as the
  // unicycle of eq. ctrl system detail) has its footprint centre half a wheelbase ahead.
  double body_offset = 0.0;
  // Identity of the circle across solve() calls (ConsensusSolver's warm start): its multipliers
  // λ_obs / λ_risk follow the circle of the previous solve with the same id and kind (obstacle or
  // risk), wherever its slot is now; a circle with an id not seen before starts at 0. The callers
  // (planners) derive it from the obstacle's or risk region's identity; ids should be unique within
  // one branch's obstacles and within its risk circles. −1: no identity (its multipliers are kept
  // only when the branch's circle count is unchanged and the same slot had no identity either).
  // Does not enter the problem's arithmetic.
  std::int64_t id = -1;
  // The centre moves at `vel` until stop_time and stands from then on (a mover predicted to stop
  // at the obstacle in its way, planning/prediction.hpp), s; ≥ 0, +inf: never stops.
  double stop_time = std::numeric_limits<double>::infinity();
  // Last constrained state (risk circles cut where the plan sees them, planning/risk_reveal.hpp):
  // the circle keeps s(1) … s(last_step) out; from s(last_step + 1) on its radius is 0, so it
  // constrains nothing there. ≥ 1; the default constrains every state.
  int last_step = std::numeric_limits<int>::max();

  Eigen::Vector2d centre_at(int step, double dt) const { return c0 + vel * std::min(step * dt, stop_time); }
  double radius_at(int step, double dt) const {
    if (step > last_step) return 0.0;
    return growth > 0.0 ? std::min(r, r_start + growth * (step * dt)) : r;
  }
  bool speed_dependent() const { return speed_gain != 0.0 || speed_gain2 != 0.0; }
  // radius_at plus the speed terms at speed v (negative v counts as 0), m.
  double radius_at(int step, double dt, double v) const {
    if (step > last_step) return 0.0;
    const double vp = v > 0.0 ? v : 0.0;
    return radius_at(step, dt) + (speed_gain + speed_gain2 * vp) * vp;
  }
  // The constrained point q of a state at p with heading (cos θ, sin θ), for centre `c`: the point
  // of the axis segment nearest to c, m; its position σ* along the heading into *sigma.
  Eigen::Vector2d body_point(const Eigen::Vector2d& p, double cos_theta, double sin_theta, const Eigen::Vector2d& c,
                             double* sigma) const {
    if (body_half_length == 0.0 && body_offset == 0.0) {
      *sigma = 0.0;
      return p;
    }
    const double along = (c.x() - p.x()) * cos_theta + (c.y() - p.y()) * sin_theta;
    const double lo = body_offset - body_half_length, hi = body_offset + body_half_length;
    const double s = along < lo ? lo : (along > hi ? hi : along);
    *sigma = s;
    return Eigen::Vector2d(p.x() + s * cos_theta, p.y() + s * sin_theta);
  }
  // d radius / d v at speed v (0 for v ≤ 0), s.
  double radius_speed_slope(double v) const { return v > 0.0 ? speed_gain + 2.0 * speed_gain2 * v : 0.0; }
  // d radius / d v of state s(step): 0 past last_step.
  double radius_speed_slope(int step, double v) const { return step > last_step ? 0.0 : radius_speed_slope(v); }
};

// One branch z: its constraint set and its consensus weight.
struct BranchSpec {
  // Circles of eq. (Gobs) (ρ_obs, λ_obs) and eq. (Grisk) (ρ_risk, λ_risk). Together at most
  // kMaxCirclesPerStep; each applies at every state s(1) … s(N). Use add_obstacle / add_risk.
  std::array<MovingCircle, kMaxCirclesPerStep> circles{};
  int n_obstacles = 0;  // circles[0, n_obstacles) are obstacles
  int n_risk = 0;       // circles[n_obstacles, n_obstacles + n_risk) are risk regions

  Eigen::Vector2d guidance = Eigen::Vector2d::Zero();  // target g of C_guide at s(N), m

  // Keep-in rows (ours, not in the paper): a soft half-plane per state, the cost
  //   C_keep = keep_in_weight · Σ_k max(0, a_kᵀ·(px, py)(k+1) + b_k)²,   k = 0 … N−1,
  // added to eq. (cost). The planners use them for the corridor around a bending reference path
  // (path_corridor.hpp). keep_in_weight = 0 (the default): no term.
  struct KeepInRow {
    Eigen::Vector2d a = Eigen::Vector2d::Zero();
    double b = -1.0;  // with a = 0: never active
  };
  std::array<KeepInRow, kMaxHorizon> keep_in{};
  double keep_in_weight = 0.0;

  // Weight of this branch in the consensus average, eq. (consensus update): 1/N_z for CMPC (any
  // equal values do, they are normalised), the belief probability for the control tree.
  double consensus_weight = 1.0;

  int n_circles() const { return n_obstacles + n_risk; }
  // Whether any circle constrains a robot axis segment or an offset point (MovingCircle::
  // body_half_length or body_offset not 0).
  bool any_body_segment() const {
    for (int j = 0; j < n_circles(); ++j)
      if (circles[j].body_half_length != 0.0 || circles[j].body_offset != 0.0) return true;
    return false;
  }
  // Appends a visible obstacle. Obstacles must be added before risk circles. Returns
  // kOutOfOrder (field n_risk) when called after add_risk, kCapacityExceeded (field circles) when
  // full; the branch is then unchanged.
  InputCheck add_obstacle(const MovingCircle& c);
  // Appends a static risk circle (eq. (Grisk)). kCapacityExceeded when full (branch unchanged).
  InputCheck add_risk(const Eigen::Vector2d& centre, double radius);
  // Appends a static risk circle whose radius grows from r_start at `growth` m/s up to `radius`
  // (MovingCircle::radius_at). kCapacityExceeded when full (branch unchanged).
  InputCheck add_risk(const Eigen::Vector2d& centre, double radius, double r_start, double growth);
  // Appends a risk circle whose radius grows with the speed (MovingCircle::speed_gain, speed_gain2).
  InputCheck add_speed_risk(const Eigen::Vector2d& centre, double radius, double speed_gain, double speed_gain2);
  // Appends any risk circle, every field of `c` kept (the other add_risk forms build one with
  // vel = 0 and body_half_length = 0). kCapacityExceeded when full (branch unchanged).
  InputCheck add_risk(const MovingCircle& c);
};

// Weights of eq. (cost). Exact form used (k = 0 … N−1, u(−1) = ProblemSpec::u_prev):
//   J = Σ_k [ w_acc·( ((v_k − v_{k−1})/Δt)² + ((ω_k − ω_{k−1})/Δt)² ) + w_vel·(v_k − v_ref)² ]
//       + w_guide·‖(px, py)(N) − g‖²
// C_acc penalises the change of both inputs (the paper gives no formula; linear and yaw
// acceleration share w_acc). C_guide is taken at the last predicted state s(N) (the paper writes
// s(N−1) for the last of its N states; here s(0) is the measured one, so s(N) is the end).
struct CostWeights {
  double w_acc = 1.8;    // on (Δv/Δt)² and (Δω/Δt)², 1/(m/s²)² and 1/(rad/s²)²
  double w_vel = 5.0;    // on (v − v_ref)², 1/(m/s)²
  double w_guide = 3.5;  // on ‖p(N) − g‖², 1/m²
};

// Penalty coefficients ρ of eq. (ALM) (paper: all 1). ρ_cons lives in the consensus schedule
// (SolverOptions) because the control-tree schedule changes it every iteration.
// Measured (tests/bench/bench_solver, 3 branches, 10 circles): with ρ_kin = 1 the multiplier
// iteration of H_kin is slow against the cost curvature (w_acc/Δt² ≈ 29): a cold solve needs ~40
// ADMM iterations and the kinematic residual, not the paper's tolerances, decides convergence;
// ρ_kin = 10 needs ~10 cold and 1 warm. The optimum is the same for any ρ.
struct Penalties {
  double rho_kin = 1.0;    // kinematic equality H_kin, eq. (Hkin)
  double rho_obs = 1.0;    // obstacle circles, eq. (Gobs)
  double rho_risk = 1.0;   // risk circles, eq. (Grisk)
  double rho_input = 1.0;  // input limits (below)
};

// Input limits, as linear inequalities of each stage (rows of λ_input, in this order):
//   0: v − v_max ≤ 0          1: v_min − v ≤ 0
//   2: ω − κ_max·v ≤ 0        3: −ω − κ_max·v ≤ 0       (|ω| ≤ κ_max·v, needs v_min ≥ 0)
//   4: (v_k − v_{k−1}) − a_max·Δt ≤ 0                    5: (v_{k−1} − v_k) − a_max·Δt ≤ 0
// Rows 4–5 exist only when a_max > 0 (otherwise they are skipped).
struct InputLimits {
  double v_min = 0.0;      // m/s, ≥ 0
  double v_max = 2.5;      // m/s
  double kappa_max = 2.0;  // max curvature tan(δ_max)/L, 1/m
  double a_max = 0.0;      // |Δv/Δt| bound, m/s²; 0 disables it
};

// The whole problem of one solve.
struct ProblemSpec {
  int horizon = 24;      // N, steps (1 … kMaxHorizon)
  double dt = 0.25;      // Δt, s
  // N_c of eq. (consensus_): branches agree on the first N_c steps of motion, the states
  // s(1) … s(N_c) (stages 0 … N_c−1). The paper's k ∈ I_0^{N_c−1} is read this way because s(0)
  // is the measured state, shared by construction. 0 disables consensus (CMPC-0). Also used as the
  // control tree's trunk length.
  int n_consensus = 8;
  // Also require the inputs u(0) … u(N_c−1) to agree (off in the paper, where only s is shared;
  // agreeing states with a shared s(0) make u(0) agree up to the kinematic residual).
  bool consensus_on_inputs = false;

  State s0 = State::Zero();      // measured state s(0)
  Input u_prev = Input::Zero();  // input applied before s(0), for C_acc at k = 0
  double v_ref = 1.8;            // reference speed of C_vel, m/s

  CostWeights weights;
  Penalties penalties;
  InputLimits limits;

  std::array<BranchSpec, kMaxBranches> branches{};
  int n_branches = 1;  // 1 … kMaxBranches

  // The first field that is out of range or not finite, in declaration order (ok() when none).
  // Bad data are an outcome like any other: ConsensusSolver::solve reports them as
  // SolveStatus::kBadInput with this check, it never throws.
  InputCheck validate() const;
};

}  // namespace occnav::solver
