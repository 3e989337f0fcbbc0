// The planner presets (presets.hpp).
#include "occnav/planners/presets.hpp"

namespace occnav {

const std::vector<PlannerPreset>& planner_presets() {
  static const std::vector<PlannerPreset> presets = {
      {"paper-literal",
       "every solver value and rule as printed in the paper (penalties 1, fixed rho_cons, its stopping rule only, "
       "eq. risk_radius at every step, no recovery bound or roll-out, the robot as one circle planned at its centre, visible obstacles only, no blind points, no path corridor, constant-velocity movers, a failed solve brakes)",
       {"mpc-best", "mpc-worst", "cmpc0", "cmpc"},
       {
           {"rho_kin", "1"},
           {"rho_obs", "1"},
           {"rho_risk", "1"},
           {"rho_input", "1"},
           {"rho_cons", "1"},
           {"rho_cons_growth", "1"},
           // No feasibility test in the stopping rule nor before executing a plan; with it, the
           // penalty escalation never fires (it acts only above this tolerance).
           {"feasibility_tol", "1000000"},
           {"risk_model", "paper"},
           {"risk_hiding_room", "false"},
           {"remember_obstacles", "false"},
           {"blind_points", "0"},
           {"blind_remembered", "0"},
           {"risk_reveal", "false"},
           {"risk_escape", "false"},
           {"predict_stop", "false"},
           {"path_corridor", "0"},
           {"recovery_iterations", "0"},
           {"recovery_rollout", "false"},
           {"footprint", "circle"},
           {"plan_point", "centre"},
       }},
  };
  return presets;
}

}  // namespace occnav
