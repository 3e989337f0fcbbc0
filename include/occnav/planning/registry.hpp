// The planner registry: names (the CLI's), descriptions, parameter declarations and factories.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "occnav/planning/planner.hpp"

namespace occnav {

struct PlannerInfo {
  std::string name;          // registered name, e.g. "cmpc"
  std::string paper_name;    // the paper's name for it, e.g. "CMPC"
  std::string description;   // one line
  std::function<std::vector<ParamDecl>()> declare;             // parameter declarations
  std::function<std::unique_ptr<Planner>(ParamSet)> make;      // factory
};

// Every registered planner, in a fixed order.
const std::vector<PlannerInfo>& planner_registry();
// Looks a planner up by name; throws InputError listing the known names if absent.
const PlannerInfo& find_planner(const std::string& name);
// Builds a planner: defaults, then the scenario's overrides for this planner ("*" and its own
// name; "*" ignores keys the planner lacks), then `cli_overrides` "KEY=VALUE" (InputError on any
// unknown key or bad value).
std::unique_ptr<Planner> make_planner(const std::string& name, const Scenario& scenario,
                                      const std::vector<std::pair<std::string, std::string>>& cli_overrides = {});
// Resolved parameters without building the planner (for case ids and result files).
ParamSet resolve_params(const std::string& name, const Scenario& scenario,
                        const std::vector<std::pair<std::string, std::string>>& cli_overrides = {});

}  // namespace occnav
