// The planner registry: names (the CLI's), descriptions, parameter declarations and factories.
#pragma once

#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "occnav/planning/params.hpp"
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
// Looks a planner up by name: a registered one, or PLANNER@PRESET (presets.hpp); throws
// InputError listing the known names if absent.
const PlannerInfo& find_planner(const std::string& name);
// The same, nullptr when absent.
const PlannerInfo* lookup_planner(const std::string& name);
// The override layers a scenario's `planners:` section gives planner `name`, in order: its "*"
// entry (keys the planner lacks are skipped), then the planner's own entry.
std::vector<ParamLayer> scenario_param_layers(const Scenario& scenario, const std::string& name);
// The `--set planner.KEY=VALUE` pairs (KEY without "planner.") as a layer; errors name "--set".
ParamLayer set_option_layer(const std::vector<std::pair<std::string, std::string>>& overrides);
// Planner `name`'s resolved parameters: its declared defaults, then `layers` in order
// (resolve_param_layers). InputError on an unknown planner or any bad value.
ParamSet resolve_params(const std::string& name, const std::vector<ParamLayer>& layers);
// The usual layers for one episode: defaults, the scenario's overrides for this planner ("*" and
// its own name), then `cli_overrides` "KEY=VALUE" (InputError on any unknown key or bad value).
ParamSet resolve_params(const std::string& name, const Scenario& scenario,
                        const std::vector<std::pair<std::string, std::string>>& cli_overrides = {});
// Builds planner `name` from an already resolved set (resolve_params); nothing is resolved again.
std::unique_ptr<Planner> make_planner(const std::string& name, ParamSet resolved);
// resolve_params(name, scenario, cli_overrides), then make_planner.
std::unique_ptr<Planner> make_planner(const std::string& name, const Scenario& scenario,
                                      const std::vector<std::pair<std::string, std::string>>& cli_overrides = {});

}  // namespace occnav
