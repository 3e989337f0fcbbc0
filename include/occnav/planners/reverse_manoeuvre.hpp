// Reversing out of a dead end (ours; the paper's robot drives forward only). The branch solver's
// input limits keep v ≥ 0 (the curvature bound |ω| ≤ κ_max·v is linear only for v ≥ 0), so a robot
// whose scenario allows reversing (min_speed < 0) and that faces a block would stand still. When
// the planner is stuck (failed or held solves while standing) and no forward arc is free, this
// manoeuvre backs the car along an arc that swings its nose toward the guidance point, checked
// against the visible obstacles' cover circles before and during the move, then brakes and hands
// control back to the solver.
//
// Arcs: from the robot's pose, constant curvature κ over a signed distance s (negative: backward),
//   θ(s) = θ0 + κ·s,  p(s) = p0 + s·(cos θ0, sin θ0) for κ = 0, else
//   p(s) = p0 + ((sin θ(s) − sin θ0), (cos θ0 − cos θ(s))) / κ,
// sampled every 0.1 m; an arc is free when every sample keeps the robot's bounding radius plus
// the margin from every cover circle (obstacle_cover). A manoeuvre starts when the car faces a
// block (no forward arc κ ∈ {−κ_max, 0, κ_max} of `probe` metres is free) or is turned away (the
// target lies behind it and the half circle of the tightest forward turn toward it, π/κ_max long,
// is blocked: a U-turn does not fit; then the backward arc that swings the nose toward the target comes first, a K-turn).
// Facing a block, the backward arcs tried are: straight back first (the sensor looks forward, so the space
// a turning rear would sweep beside the car is often unseen: measured on the robust family's
// facing_block scenes, a turning first arc hit the unseen side wall of the bay), then the arc that
// turns the nose toward the target (κ = −sign(bearing)·κ_max), then the other way. Repeated
// manoeuvres (up to max_manoeuvres) back the car out of a deeper bay step by step.
#pragma once

#include "occnav/core/geometry.hpp"
#include "occnav/planning/observation.hpp"
#include "occnav/planning/plan.hpp"

namespace occnav::branch {

struct ReverseParams {
  double distance = 1.5;  // m backed per manoeuvre (0: never reverse)
  double probe = 2.0;     // m of forward arc that must be blocked in all three directions
  double margin = 0.1;    // m beyond the robot's bounding radius
  int max_manoeuvres = 6; // per episode, so a robot cannot shuttle forever
};

// Position after a signed distance `s` along the arc of curvature `kappa` from `start`.
Pose arc_pose(const Pose& start, double kappa, double s);
// True when the arc from obs.pose of curvature `kappa` over signed distance `s` keeps the
// inflation from every visible obstacle's cover circles.
bool arc_free(const Observation& obs, double kappa, double s, double margin);

class ReverseManoeuvre {
 public:
  void reset();
  void set_params(const ReverseParams& p) { params_ = p; }
  bool active() const { return active_; }
  int count() const { return count_; }
  // Starts a manoeuvre when reversing is allowed (robot min_speed < 0), the robot stands
  // (|v| < 0.1 m/s), it faces a block or is turned away (above) and a backward arc is free;
  // `target` is the guidance point.
  bool try_start(const Observation& obs, Vec2 target);
  // The command of the current manoeuvre step (status kOpenLoop); ends the manoeuvre when it is
  // done (distance covered and stopped) or its remaining arc is no longer free (then it brakes).
  void command(const Observation& obs, Plan& out);

 private:
  ReverseParams params_;
  bool active_ = false;
  bool braking_ = false;
  double kappa_ = 0.0;
  double travelled_ = 0.0;  // m backed so far in this manoeuvre
  int count_ = 0;
};

}  // namespace occnav::branch
