// libFuzzer target for the strict loaders: the first byte picks the reader, the rest is the file
// text. Below 0x80: even a scenario, odd a suite. From 0xC0, a result.json read as `occnav
// render` reads it (result_for_drawing, on a fixed two-obstacle scenario: its name and obstacle
// count, the label, every event's kind, time and obstacle index). From 0x80 to 0xBF, by the byte
// mod 3: a steps.json (steps_from_json: format version, shapes, number bounds), a baseline JSON
// (validate_baseline and baseline_rules), or the `planner_params` section of a suite over cmpc and
// the tracker (the names and keys it may hold, parameter values and their relations when
// expanded). Bad input must end in an InputError; anything else
// escaping (another exception type, a crash, a sanitizer report, a hang) is a finding. A suite
// that loads and generates at most a few scenes is also expanded (expand_suite: the generators
// with the fuzzed parameters, planner parameter resolution, case ids), so the generators'
// checks and work limits are fuzzed too.
#include <cstddef>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "occnav/core/error.hpp"
#include "occnav/episode/result_io.hpp"
#include "occnav/report/check.hpp"
#include "occnav/scenario/loader.hpp"
#include "occnav/sweep/suite.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const bool suite = (data[0] & 1u) != 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    if (data[0] >= 0xC0) {
      static const occnav::Scenario scenario = occnav::load_scenario_text(
          "name: fuzz\nrobot:\n  start: {x: 0, y: 0, theta_deg: 0}\n  goal: {x: 10, y: 0}\nobstacles:\n"
          "  - {name: A, center: [5, 2]}\n  - {name: B, center: [5, -2], motion: {trigger_distance: 2, velocity: 0.8, "
          "travel: 2}}\n",
          "/fuzz/scenario.yaml");
      const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
      if (j.is_discarded()) return 0;
      (void)occnav::result_for_drawing(j, scenario, "/fuzz/result.json", "/fuzz/scenario.yaml", "fallback");
      return 0;
    }
    if (data[0] >= 0x80) {
      const int mode = data[0] % 3;
      if (mode == 2) {
        const occnav::Suite loaded = occnav::load_suite_text(
            "name: fuzz\nplanners: [cmpc, tracker]\nscenarios:\n  - generate: {family: crossing, count: 1}\n"
            "planner_params:\n" + text, "/fuzz/suite.yaml");
        (void)occnav::expand_suite(loaded);
        return 0;
      }
      const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
      if (j.is_discarded()) return 0;
      if (mode == 0) (void)occnav::steps_from_json(j);
      else occnav::validate_baseline(j, "/fuzz/baseline.json");
      return 0;
    }
    if (suite) {
      const occnav::Suite loaded = occnav::load_suite_text(text, "/fuzz/suite.yaml");
      std::uint64_t generated = 0;
      for (const auto& src : loaded.scenarios)
        generated += src.kind == occnav::ScenarioSource::Kind::kGenerated ? src.count : 0;
      if (generated <= 2 && loaded.seeds.size() * loaded.planners.size() <= 16) (void)occnav::expand_suite(loaded);
    } else {
      (void)occnav::load_scenario_text(text, "/fuzz/scenario.yaml");
    }
  } catch (const occnav::InputError&) {
    // the expected outcome for bad input
  }
  return 0;
}
