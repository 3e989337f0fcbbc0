// libFuzzer target for the strict YAML loaders: the first byte picks the loader (even: scenario,
// odd: suite), the rest is the file text. Bad input must end in an InputError; anything else
// escaping (another exception type, a crash, a sanitizer report, a hang) is a finding. A suite
// that loads and generates at most a few scenes is also expanded (expand_suite: the generators
// with the fuzzed parameters, planner parameter resolution, case ids), so the generators'
// checks and work limits are fuzzed too.
#include <cstddef>
#include <cstdint>
#include <string>

#include "occnav/core/error.hpp"
#include "occnav/scenario/loader.hpp"
#include "occnav/sweep/suite.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const bool suite = (data[0] & 1u) != 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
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
