// Private to the scenario layer: the strict reader behind load_scenario_text (format 1 in
// loader.cpp, the format 2 additions in format2_reader.cpp).
#pragma once

#include <string>
#include <string_view>

#include "occnav/scenario/scenario.hpp"
#include "occnav/scenario/yaml_reader.hpp"
#include "scenario_checks.hpp"

namespace occnav::scenario_detail {

// Reads YAML values into the model, remembering where each came from for later checks.
// Only types are checked here (a number is a finite number, a list has the right length);
// ranges and cross-field rules are check_scenario's.
class ScenarioReader {
 public:
  explicit ScenarioReader(OriginMap& origins) : origins_(origins) {}

  void remember(const YamlValue& v) { origins_[v.key_path()] = {v.where(), v.text()}; }

  double number(const YamlValue& v) {
    remember(v);
    return v.as_double();
  }
  // Assigns the number under `key` of `map` to `out` when present.
  void number(const YamlValue& map, std::string_view key, double& out) {
    if (auto v = map.find(key)) out = number(*v);
  }
  // The same for an angle written in degrees, stored in radians.
  void angle(const YamlValue& map, std::string_view key, double& out_rad) {
    if (auto v = map.find(key)) out_rad = number(*v) * kRadPerDeg;
  }
  void flag(const YamlValue& map, std::string_view key, bool& out) {
    if (auto v = map.find(key)) {
      remember(*v);
      out = v->as_bool();
    }
  }
  Vec2 pair(const YamlValue& v) {
    remember(v);
    if (!v.is_sequence() || v.size() != 2)
      v.fail("expected a list of two numbers [x, y], got " + v.kind_and_text());
    const auto e = v.elements(2, 2);
    return {number(e[0]), number(e[1])};
  }
  std::string name(const YamlValue& v) {
    remember(v);
    return v.as_string(scenario_detail::kMaxNameLength);
  }

  Scenario read(const YamlValue& root);

 private:
  void read_robot(const YamlValue& robot, RobotSpec& r, int format);
  void read_obstacles(const YamlValue& list, Scenario& s);
  void read_planners(const YamlValue& planners, Scenario& s);
  ParamValue param_value(const YamlValue& v);
  // ---- format 2 (format2_reader.cpp) ----
  void read_goal_v2(const YamlValue& goal, RobotSpec& r);
  void read_obstacles_v2(const YamlValue& list, Scenario& s);
  void read_triggers_v2(const YamlValue& map, Scenario& s);
  void read_expect_v2(const YamlValue& map, Scenario& s);
  TriggerSpec trigger_v2(const YamlValue& v);
  OrientedBox region_v2(const YamlValue& v);
  std::vector<Vec2> points(const YamlValue& v, std::size_t min_count);

  OriginMap& origins_;
};

}  // namespace occnav::scenario_detail
