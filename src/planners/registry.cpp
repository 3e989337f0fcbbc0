#include "occnav/planners/registry.hpp"

#include <algorithm>
#include <cctype>

#include "occnav/planners/cmpc.hpp"
#include "occnav/planners/control_tree.hpp"
#include "occnav/planners/presets.hpp"
#include "occnav/planners/tracker.hpp"

namespace occnav {

namespace {

struct Registry {
  std::deque<PlannerInfo> entries;
  std::size_t builtin = 0;  // the first `builtin` entries are the library's own
  // PLANNER@PRESET for every preset and the built-in planners it applies to (presets.hpp); found
  // by name, not listed by planner_registry().
  std::deque<PlannerInfo> variants;
};

// The built-in planner `base` with preset `preset`'s values as its defaults.
PlannerInfo preset_variant(const PlannerInfo& base, const PlannerPreset& preset) {
  PlannerInfo v;
  v.name = base.name + kPresetSeparator + preset.name;
  v.paper_name = base.paper_name + " (" + preset.name + ")";
  v.description = base.description + "; preset " + preset.name + ": " + preset.description;
  v.declare = [base_declare = base.declare, values = preset.values, name = v.name] {
    std::vector<ParamDecl> decls = base_declare();
    ParamSet set(decls);  // parses and range-checks the preset's texts as `--set` would
    for (const auto& [key, text] : values) {
      SourceLocation where;
      where.file = "preset";
      where.key_path = name + "." + key;
      set.set_from_text(key, text, where);
    }
    for (const auto& [key, value] : set.values())
      for (ParamDecl& d : decls)
        if (d.key == key) d.default_value = value;
    return decls;
  };
  v.make = base.make;
  return v;
}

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
    for (const PlannerPreset& preset : planner_presets())
      for (const std::string& name : preset.planners)
        for (const PlannerInfo& base : r.entries)
          if (base.name == name) r.variants.push_back(preset_variant(base, preset));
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

const PlannerInfo* lookup_planner(const std::string& name) {
  for (const auto& p : planner_registry())
    if (p.name == name) return &p;
  for (const auto& p : registry_storage().variants)
    if (p.name == name) return &p;
  return nullptr;
}

const PlannerInfo& find_planner(const std::string& name) {
  std::string known;
  for (const auto& p : planner_registry()) {
    if (p.name == name) return p;
    known += (known.empty() ? "" : ", ") + p.name;
  }
  std::string variants;
  for (const auto& p : registry_storage().variants) {
    if (p.name == name) return p;
    variants += (variants.empty() ? "" : ", ") + p.name;
  }
  throw InputError("unknown planner '" + name + "' (registered: " + known + "; presets: " + variants + ")");
}

std::vector<ParamLayer> scenario_param_layers(const Scenario& scenario, const std::string& name) {
  std::vector<ParamLayer> layers;
  for (const std::string& who : {std::string("*"), name}) {
    const auto it = scenario.planner_params.find(who);
    if (it == scenario.planner_params.end()) continue;
    ParamLayer layer;
    layer.skip_unknown = who == "*";
    for (const auto& o : it->second) layer.entries.push_back({o.key, o.value, "", o.where});
    layers.push_back(std::move(layer));
  }
  return layers;
}

ParamLayer set_option_layer(const std::vector<std::pair<std::string, std::string>>& overrides) {
  ParamLayer layer;
  for (const auto& [key, text] : overrides) {
    SourceLocation where;
    where.file = "--set";
    where.key_path = "planner." + key;
    layer.entries.push_back({key, std::nullopt, text, where});
  }
  return layer;
}

ParamSet resolve_params(const std::string& name, const std::vector<ParamLayer>& layers) {
  return resolve_param_layers(find_planner(name).declare(), layers);
}

ParamSet resolve_params(const std::string& name, const Scenario& scenario,
                        const std::vector<std::pair<std::string, std::string>>& cli_overrides) {
  std::vector<ParamLayer> layers = scenario_param_layers(scenario, name);
  layers.push_back(set_option_layer(cli_overrides));
  return resolve_params(name, layers);
}

std::unique_ptr<Planner> make_planner(const std::string& name, ParamSet resolved) {
  const PlannerInfo& info = find_planner(name);
  // A set resolved for another planner would run with that planner's keys: refuse it.
  const std::vector<ParamDecl> decls = info.declare();
  bool same = decls.size() == resolved.declarations().size();
  for (std::size_t i = 0; same && i < decls.size(); ++i) same = decls[i].key == resolved.declarations()[i].key;
  if (!same) throw InternalError("make_planner: parameters resolved for another planner than '" + name + "'");
  return info.make(std::move(resolved));
}

std::unique_ptr<Planner> make_planner(const std::string& name, const Scenario& scenario,
                                      const std::vector<std::pair<std::string, std::string>>& cli_overrides) {
  return make_planner(name, resolve_params(name, scenario, cli_overrides));
}

}  // namespace occnav
