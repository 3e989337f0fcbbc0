// Strict YAML loading of scenarios. An unknown key, a wrong type, a missing required field or a
// value out of range throws InputError naming the file, line, column, key path and value.
#pragma once

#include <string>

#include "occnav/scenario/scenario.hpp"

namespace occnav {

// Loads and validates a scenario file.
Scenario load_scenario_file(const std::string& path);
// Loads and validates a scenario from YAML text; `file_name` is used in messages.
Scenario load_scenario_text(const std::string& yaml_text, const std::string& file_name);
// Checks the cross-field rules (start outside obstacles, duplicate names, rates, ...).
// Called by the loaders; exposed for generated scenarios.
void validate_scenario(const Scenario& s);
// Writes a scenario as YAML that load_scenario_text reads back to the same Scenario.
std::string scenario_to_yaml(const Scenario& s);

}  // namespace occnav
