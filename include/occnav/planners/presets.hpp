// Named parameter presets of the built-in planners, run by the name PLANNER@PRESET wherever a
// planner name is accepted (run, compare, suites, sweeps, reproduce, Python): the planner with
// the preset's values as its defaults. A scenario's, a suite's or `--set` values still apply on
// top, as they do over the plain defaults.
//
//   paper-literal   the CMPC family (cmpc, cmpc0, mpc-best, mpc-worst) with every value and rule
//                   of the paper's Section IV/V-A where occnav's defaults depart from it:
//                   ρ_kin = ρ_obs = ρ_risk = ρ_input = ρ_cons = 1 with ρ_cons fixed, the stopping
//                   rule of eqs. (ALMdualtol)–(ADMMdualtol) alone (no feasibility test, so no
//                   feasibility gate before a plan is executed and no penalty escalation, which
//                   only acts on branches above the feasibility tolerance), eq. (risk_radius) at
//                   every horizon step (no reachable sets), and no bounded recovery solves.
//                   Kept from occnav, because the printed text does not define them: the speed
//                   floor and cap of eq. (risk_radius) (it divides by the robot's speed, which is 0
//                   at the start), the containment rule, two Gauss-Newton steps per ADMM
//                   iteration in place of a full minimisation of L_z, and multipliers shifted
//                   with the warm start (README, "Every other departure").
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace occnav {

struct PlannerPreset {
  std::string name;                     // e.g. "paper-literal"
  std::string description;              // one line
  std::vector<std::string> planners;    // the built-in planners it applies to
  std::vector<std::pair<std::string, std::string>> values;  // key → value text (as `--set` takes it)
};

// Every preset, in a fixed order.
const std::vector<PlannerPreset>& planner_presets();

// The separator of PLANNER@PRESET names.
inline constexpr char kPresetSeparator = '@';

}  // namespace occnav
