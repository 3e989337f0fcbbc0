// Recovery by a feasible roll-out (ours; the paper gives no failure handling). When a solve fails
// the planner brakes (BrakingFallback); a robot that stands after failed solves tends to fail
// again, because the optimiser, started from the standing plan, is pulled by its costs into the
// constraints and does not get back out within the recovery iterations (measured on the dense
// family: cmpc0 stands with 0.5 m of clearance while "stand still" satisfies every constraint).
//
// Instead of braking, the planner may execute a roll-out that is feasible for the problem it
// failed on. Candidates, from the measured state s(0) with the unicycle of eq. (Hkin),
//   s(k+1) = s(k) + Δt·(v_k cos θ_k, v_k sin θ_k, ω_k),   ω_k = κ_k·v_k,
// are: a curvature κ_a ∈ {−1, −¾, …, 1}·κ_max for the first half of the moving steps and κ_b from
// the same set for the rest (an arc or an S), a cruise speed v_c ∈ {½, ¼}·v_ref reached and left
// at the acceleration limit, `move` moving steps ∈ {N/2, N/4}, then braking to a stop held to the
// horizon's end (so the roll-out ends at rest: if no later plan is found the robot stops within
// the checked states). A candidate is feasible when every state s(1) … s(N) keeps every circle of
// every branch (obstacles with their predicted centres, risk circles with their radius of that
// step: exactly the constraints eq. (Gobs) and eq. (Grisk) of the problem) and the inputs respect
// the limits. The feasible candidate with the least ‖p(N) − g‖ (g the first branch's guidance
// target) is chosen, if it ends closer to g than the robot is now; ties keep the earlier candidate
// (deterministic). Its inputs become the solver's seed for the next step. When the caller allows
// it (after repeated failures), a candidate that makes no progress may be chosen (escape, below).
//
// Evasion: when no candidate keeps every circle and even braking to a stop straight ahead runs
// into a visible obstacle's predicted path (a mover crossing towards the robot: eq. Gobs violated
// by the stop), the candidate that keeps the largest margin against the visible obstacles alone
// is taken, if it beats the stop against them and keeps clear of every static one. A real
// obstacle on a collision course outranks the risk circles, which stand for obstacles that may
// not exist (measured on corridor seeds 10 and 48: cmpc0 stood in failed solves while a seen
// mover drove into it). The stop compared against is straight ahead; the braking fallback keeps
// the last plan's curvature, so the comparison is with the simplest stop, not the executed one.
#pragma once

#include <vector>

#include "occnav/solver/problem.hpp"

namespace occnav::branch {

struct Rollout {
  std::vector<solver::Input> inputs;  // u(0) … u(N−1)
  double end_distance = 0.0;          // ‖p(N) − g‖, m
};

// Smallest margin of the roll-out's states s(1) … s(N) against the problem's circles,
// min over branches, circles and steps of ‖p(k) − c(k)‖ − r(k), m (+inf without circles).
double rollout_margin(const solver::ProblemSpec& p, const std::vector<solver::Input>& u);

// The candidate search, with its buffers kept from call to call (a planner holds one: no
// allocation in plan() once the horizon has been seen).
class RolloutSearch {
 public:
  // One pass over the candidates (above). The best feasible candidate that makes progress goes
  // into `out`; when none does and `allow_escape`, the feasible candidate whose smallest margin
  // is largest (and > 0), to leave a place where the optimiser keeps failing; when neither, the
  // evasion (above). False when none applies.
  bool best(const solver::ProblemSpec& p, bool allow_escape, Rollout& out);

 private:
  bool evade(const solver::ProblemSpec& p, double a_dt, double v0, double v_ref, Rollout& out);
  std::vector<double> speeds_;
  std::vector<solver::Input> trial_, escape_;
  std::vector<solver::State> positions_;
};

// Convenience form (allocates): a RolloutSearch of its own.
bool best_feasible_rollout(const solver::ProblemSpec& p, Rollout& out, bool allow_escape = false);

}  // namespace occnav::branch
