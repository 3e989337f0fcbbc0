// `occnav planners [--json]`: every registered planner with its paper name, description and
// parameters (default, unit, range, doc).
#include <cmath>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "occnav/planners/presets.hpp"
#include "occnav/planners/registry.hpp"

namespace occnav::cli {

namespace {

// A number as a person writes it: whole numbers without exponent, ±1e300 bounds as ±inf.
std::string number_text(double x) {
  if (x <= -1e299) return "-inf";
  if (x >= 1e299) return "inf";
  if (std::floor(x) == x && std::abs(x) < 1e15) return std::to_string(static_cast<long long>(x));
  return to_text(ParamValue(x));
}

std::string default_text(const ParamDecl& d) {
  if (const double* x = std::get_if<double>(&d.default_value)) {
    if (d.kind == ParamKind::kBool) return *x != 0.0 ? "true" : "false";
    return number_text(*x);
  }
  if (const auto* l = std::get_if<std::vector<double>>(&d.default_value)) {
    std::string s = "[";
    for (std::size_t i = 0; i < l->size(); ++i) s += (i ? ", " : "") + number_text((*l)[i]);
    return s + "]";
  }
  return to_text(d.default_value);
}

std::string range_text(const ParamDecl& d) {
  if (d.kind == ParamKind::kChoice) {
    std::string s = "{";
    for (std::size_t i = 0; i < d.choices.size(); ++i) s += (i ? ", " : "") + d.choices[i];
    return s + "}";
  }
  if (d.kind == ParamKind::kBool) return "{true, false}";
  return "[" + number_text(d.min) + ", " + number_text(d.max) + "]";
}

int list_planners(bool as_json) {
  if (as_json) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& info : planner_registry()) {
      nlohmann::json params = nlohmann::json::array();
      for (const auto& d : info.declare())
        params.push_back({{"key", d.key}, {"kind", kind_name(d.kind)}, {"default", default_text(d)},
                          {"unit", d.unit}, {"range", range_text(d)}, {"doc", d.doc}});
      out.push_back({{"name", info.name}, {"paper_name", info.paper_name}, {"description", info.description},
                     {"params", params}});
    }
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  for (const auto& info : planner_registry()) {
    std::cout << info.name << " — " << info.paper_name << "\n  " << info.description << "\n";
    for (const auto& d : info.declare()) {
      std::cout << "    planner." << d.key << " = " << default_text(d);
      if (!d.unit.empty()) std::cout << " " << d.unit;
      std::cout << "  (" << kind_name(d.kind) << " in " << range_text(d) << ")  " << d.doc << "\n";
    }
    std::cout << "\n";
  }
  // Presets: run as PLANNER@PRESET (text listing only; --json keeps the planners' list as it was).
  for (const PlannerPreset& preset : planner_presets()) {
    std::cout << "preset " << preset.name << " — " << preset.description << "\n  for:";
    for (const auto& p : preset.planners) std::cout << " " << p << kPresetSeparator << preset.name;
    std::cout << "\n";
    for (const auto& [key, text] : preset.values) std::cout << "    planner." << key << " = " << text << "\n";
    std::cout << "\n";
  }
  return 0;
}

}  // namespace

Command make_planners_command() {
  return {"planners", [](CLI::App& app) -> std::function<int()> {
            auto as_json = std::make_shared<bool>(false);
            CLI::App* sub = app.add_subcommand("planners", "List the registered planners and their parameters");
            sub->add_flag("--json", *as_json, "Print as JSON");
            return [as_json] { return list_planners(*as_json); };
          }};
}

}  // namespace occnav::cli
