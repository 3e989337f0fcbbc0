// The planner registry: names (the CLI's), descriptions, parameter declarations and factories.
#pragma once

#include <deque>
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

// Every registered planner, in a fixed order: the built-in ones, then external ones in the order
// they were registered. (A deque: registering never moves an entry already handed out.)
const std::deque<PlannerInfo>& planner_registry();
// Registers a planner defined outside the library (e.g. in Python) under `info.name`, which
// then runs wherever a registered name does (episodes, suites, sweeps, tables). Registering an
// external name again replaces its entry; a built-in name or an empty/invalid one is an
// InputError. Not safe while episodes run: register first, then run.
void register_external_planner(PlannerInfo info);
// True for a planner registered by register_external_planner.
bool is_external_planner(const std::string& name);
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
