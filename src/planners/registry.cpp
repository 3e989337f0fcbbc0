#include "occnav/planning/registry.hpp"

#include "occnav/planners/cmpc.hpp"
#include "occnav/planners/control_tree.hpp"
#include "occnav/planners/tracker.hpp"

namespace occnav {

const std::vector<PlannerInfo>& planner_registry() {
  // Fixed order: the paper's Table I order, then the sanity baseline.
  static const std::vector<PlannerInfo> registry = [] {
    std::vector<PlannerInfo> r;
    r.push_back(control_tree_info());
    r.push_back(mpc_best_info());
    r.push_back(mpc_worst_info());
    r.push_back(cmpc0_info());
    r.push_back(cmpc_info());
    r.push_back(tracker_info());
    return r;
  }();
  return registry;
}

const PlannerInfo& find_planner(const std::string& name) {
  std::string known;
  for (const auto& p : planner_registry()) {
    if (p.name == name) return p;
    known += (known.empty() ? "" : ", ") + p.name;
  }
  throw InputError("unknown planner '" + name + "' (registered: " + known + ")");
}

ParamSet resolve_params(const std::string& name, const Scenario& scenario,
                        const std::vector<std::pair<std::string, std::string>>& cli_overrides) {
  const PlannerInfo& info = find_planner(name);
  ParamSet params(info.declare());
  // Scenario overrides: "*" first (keys this planner lacks are skipped), then the planner's own.
  if (auto it = scenario.planner_params.find("*"); it != scenario.planner_params.end())
    for (const auto& o : it->second)
      if (params.has(o.key)) params.set(o.key, o.value, o.where);
  if (auto it = scenario.planner_params.find(name); it != scenario.planner_params.end())
    for (const auto& o : it->second) params.set(o.key, o.value, o.where);
  for (const auto& [key, text] : cli_overrides) {
    SourceLocation where;
    where.file = "--set";
    where.key_path = "planner." + key;
    params.set_from_text(key, text, where);
  }
  params.check_relations();
  return params;
}

std::unique_ptr<Planner> make_planner(const std::string& name, const Scenario& scenario,
                                      const std::vector<std::pair<std::string, std::string>>& cli_overrides) {
  return find_planner(name).make(resolve_params(name, scenario, cli_overrides));
}

}  // namespace occnav
