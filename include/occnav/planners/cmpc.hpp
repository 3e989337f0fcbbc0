// The CMPC family: the paper's occlusion-aware Consistent MPC and the three baselines that are
// configurations of the same machinery (paper Section IV and V-A; docs/DESIGN.md §3).
//
//   cmpc       3 branches (no risk regions; v_obs,max = 0.5 m/s; 1.0 m/s), N_c = 8 (T_c = 2 s)
//   cmpc0      the same branches, N_c = 0; executes the most conservative branch's first input
//   mpc-best   1 branch, visible obstacles only ("single hypothesis MPC without risk region")
//   mpc-worst  1 branch with risk regions at v_obs,max = 1.0 m/s ("... with risk region")
//
// One control step (Algorithm 1):
//   1. occluded regions of the nearest visible occluders (eq. occluded region, m1/m2);
//   2. per branch z, risk circles for its v_obs,max (eqs. centers, risk_radius); a branch with
//      v_obs,max = 0 has none;
//   3. visible obstacles as moving keep-out circles (constant-velocity prediction), radius =
//      bounding radius + the robot's bounding radius + safety margin (eq. Gobs); the same
//      inflation for the risk circles (eq. Grisk);
//   4. the guidance point from the visibility-PRM (C_guide's target);
//   5. consensus ADMM over the branches (eqs. ALM … ADMMdualtol), warm-started;
//   6. executed control: the first input of the consensus segment (the weighted mean of the
//      branches' u(0), which agree to the ADMM tolerance when N_c > 0); with N_c = 0 the rule
//      `executed_branch` picks one branch;
//   7. on failure (non-finite, or not converged with constraints violated) the fallback brakes
//      at the car's deceleration limit along the last good plan's yaw rate, status kFallback;
//   8. when the scenario allows reversing and the robot is stuck facing a block, an open-loop
//      reverse manoeuvre backs it out (reverse_manoeuvre.hpp), status kOpenLoop.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "occnav/planners/branch_common.hpp"
#include "occnav/planners/rollout_recovery.hpp"
#include "occnav/planning/guidance.hpp"
#include "occnav/planning/occlusion.hpp"
#include "occnav/planning/path_corridor.hpp"
#include "occnav/planners/registry.hpp"
#include "occnav/planners/reverse_manoeuvre.hpp"
#include "occnav/planning/risk_regions.hpp"
#include "occnav/planning/risk_reveal.hpp"
#include "occnav/solver/consensus_solver.hpp"

namespace occnav {

PlannerInfo cmpc_info();
PlannerInfo cmpc0_info();
PlannerInfo mpc_best_info();
PlannerInfo mpc_worst_info();

// Parameters shared by the family, with the given branch list, consensus length and executed rule
// as defaults (the paper's values elsewhere).
std::vector<ParamDecl> cmpc_family_params(const std::vector<double>& branch_vobs, int consensus_steps,
                                          const std::string& executed_branch);

class CmpcPlanner final : public Planner {
 public:
  CmpcPlanner(std::string name, ParamSet params);
  std::string name() const override { return name_; }

  // Fault-injection seam for tests: forwarded to the solver's options.
  solver::FaultInjection& fault_injection() { return solver_.options().fault; }
  const solver::ConsensusSolver& solver() const { return solver_; }

 protected:
  void do_plan(const Observation& obs, Plan& out) override;
  void do_reset(std::uint64_t seed) override;

 private:
  // Fills problem_; the first circle that did not fit, if any (then problem_ is not to be solved).
  solver::InputCheck build_problem(const Observation& obs, const GuidanceResult& guide);
  int pick_executed_branch() const;
  // Writes the executed first input of the last solve into `out` (the consensus segment's, or the
  // picked branch's); returns pick_executed_branch().
  int apply_first_input(Plan& out) const;
  // Recovery bookkeeping after a solve: ok = the plan was usable, held = it keeps the robot at rest.
  void note_outcome(bool ok, bool held = false);
  // Factor on v_obs,max at the current relaxation level (1 at level 0).
  double relax_vobs_scale() const;
  // Seeds the solver with the braking plan written into `out` by the fallback.
  void seed_braking(const Observation& obs, const Plan& out);
  void fill_plan(const Observation& obs, const solver::SolveReport& rep, Plan& out) const;
  // Predicted sensor poses of branch z's states s(1) … s(N) for risk_reveal (risk_reveal.hpp): the
  // last usable plan shifted by one control period, else the robot rolled straight on.
  void predict_sight_path(const Observation& obs, int z);
  // The last solve's state s(k + shift) of branch z (planned point), linearly interpolated between
  // stages and held at s(N): where the next warm start puts state k.
  solver::State shifted_plan_state(int z, int k, double shift) const;
  // After a failed solve with a seen mover in range (risk_escape): the same problem solved again
  // without its risk circles; true, with `out` filled as a fallback step, when that plan is
  // usable. Each failed step tries the risk circles first (holding the escape for 0.5–2 s after
  // an escape plan measured worse on the dense family: 3/2/3 mover collisions against 0/0/3).
  bool escape_without_risk(const Observation& obs, Plan& out);
  // Keep-in rows of branch z for the reference path's corridor (path_corridor.hpp), linearised at
  // the warm start's points (as predict_sight_path's, at the planned point); `excess_now` is how
  // far the robot is outside the corridor now (the rows are relaxed by it, kCorridorReturnRate).
  void fill_keep_in(const Observation& obs, int z, double excess_now, solver::BranchSpec& b) const;
  // Speed above which an obstacle counts as a mover for the escape, m/s.
  static constexpr double kEscapeMoverSpeed = 0.05;
  // How fast a robot outside the path corridor is asked back into it, m/s (fill_keep_in).
  static constexpr double kCorridorReturnRate = 0.5;

  std::string name_;
  // Resolved parameters (read once from params_).
  branch::SharedOptions shared_;      // the ones declared alike by control-tree
  std::vector<double> branch_vobs_;   // v_obs,max per branch, m/s (0: no risk regions)
  int consensus_steps_ = 8;
  std::string executed_rule_;
  RiskRegionParams risk_params_;
  double risk_v_floor_ = -1.0, risk_v_floor_ratio_ = 0.55;  // see cmpc_family_params
  double risk_r_max_ = -1.0, risk_r_max_time_ = 1.65;
  bool risk_reaction_ = false;  // risk_model = reaction
  bool risk_reveal_ = false;    // risk_reveal: cut risk circles after the state that sees them
  bool predict_stop_ = true;    // predict_stop: seen movers stop at the standing obstacle in their way
  std::vector<double> stop_times_;  // per obstacle of this step's observation, s
  bool risk_escape_ = true;     // risk_escape: a failed solve near a seen mover is re-solved without risk circles
  bool have_plan_ = false;      // the last solve was usable (its states predict the next plan's)
  std::vector<SightPose> sight_;  // predict_sight_path's output
  int max_iterations_ = 300;
  int recovery_iterations_ = 60;
  bool recovery_rollout_ = true;  // recovery_rollout: a feasible roll-out instead of braking
  branch::RolloutSearch rollout_search_;  // its candidate search and buffers
  branch::Rollout rollout_;               // the roll-out chosen
  int relax_after_ = 5, relax_levels_ = 3;
  // Recovery state: consecutive failed / good solves, relaxation level (0: the configured risk).
  int failures_ = 0, successes_ = 0, held_ = 0, relax_level_ = 0;
  std::array<solver::Input, solver::kMaxHorizon> seed_{};

  solver::ConsensusSolver solver_;
  GuidancePlanner guidance_;
  solver::ProblemSpec problem_;
  std::vector<OccludedRegion> regions_;
  bool blind_reaction_ = false;
  SeenSpace seen_;                  // cells the sensor has seen this episode
  PathCorridor corridor_;           // the bending reference path's corridor and the progress along it
  std::vector<BlindPoint> blind_;   // this step's blind hiding points
  std::vector<RiskCircle> risk_scratch_;
  std::vector<std::vector<RiskCircle>> branch_risk_;  // per branch, for the plan record
  std::vector<int> obstacle_order_;
  branch::BrakingFallback fallback_;  // last good plan, braking command, fallback count
  branch::ReverseManoeuvre reverse_;  // backing out of a dead end when min_speed < 0
};

}  // namespace occnav
