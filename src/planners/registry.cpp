#include "occnav/planners/registry.hpp"

#include <algorithm>
#include <cctype>

#include "occnav/planners/cmpc.hpp"
#include "occnav/planners/control_tree.hpp"
#include "occnav/planners/tracker.hpp"

namespace occnav {

namespace {

struct Registry {
  std::deque<PlannerInfo> entries;
  std::size_t builtin = 0;  // the first `builtin` entries are the library's own
};

Registry& registry_storage() {
  // Fixed order: the paper's Table I order, then the sanity baseline; external planners follow.
  static Registry registry = [] {
    Registry r;
    r.entries.push_back(control_tree_info());
    r.entries.push_back(mpc_best_info());
    r.entries.push_back(mpc_worst_info());
    r.entries.push_back(cmpc0_info());
    r.entries.push_back(cmpc_info());
    r.entries.push_back(tracker_info());
    r.builtin = r.entries.size();
    return r;
  }();
  return registry;
}

}  // namespace

const std::deque<PlannerInfo>& planner_registry() { return registry_storage().entries; }

bool is_external_planner(const std::string& name) {
  const Registry& r = registry_storage();
  for (std::size_t i = r.builtin; i < r.entries.size(); ++i)
    if (r.entries[i].name == name) return true;
  return false;
}

void register_external_planner(PlannerInfo info) {
  // Names end up in file names, case ids and table cells: keep them plain.
  const bool plain = !info.name.empty() && info.name.size() <= 64 &&
                     std::all_of(info.name.begin(), info.name.end(), [](char c) {
                       return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
                     });
  if (!plain)
    throw InputError("planner name '" + info.name + "': must be 1-64 letters, digits, '_', '-' or '.'");
  if (!info.declare || !info.make) throw InputError("planner '" + info.name + "': needs declare and make functions");
  Registry& r = registry_storage();
  for (std::size_t i = 0; i < r.entries.size(); ++i) {
    if (r.entries[i].name != info.name) continue;
    if (i < r.builtin) throw InputError("planner name '" + info.name + "' is a built-in planner");
    r.entries[i] = std::move(info);
    return;
  }
  r.entries.push_back(std::move(info));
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
