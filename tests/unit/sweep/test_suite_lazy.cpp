// Lazy expansion (SuiteCases): case k computed from its index, in the order expand_suite holds
// them, with memory that does not grow with the number of cases.
#include <gtest/gtest.h>
#include <malloc.h>

#include <set>
#include <string>

#include "sweep_test_util.hpp"

namespace occnav {
namespace {

const std::string kCorridor = std::string(OCCNAV_SOURCE_DIR) + "/scenarios/corridor.yaml";

TEST(SuiteLazy, EveryCaseEqualsTheEagerExpansion) {
  // 3 generated scenes × 2 planners × 3 grid values × 2 seeds, with a fixed "*" override that
  // only the tracker has.
  const Suite s2 = load_suite_text(
      "name: small\nplanners: [tracker, cmpc]\nscenarios:\n"
      "  - generate: {count: 3, first_seed: 7, params: {length: 18, width: 6, density: 0.1, movers: 1, time_limit: 8}}\n"
      "seeds: [1, 5]\ngrid:\n  planner.v_ref: [1.0, 2.0, 3.0]\n"
      "planner_params:\n  \"*\": {lookahead: 2.5}\n",
      "small.yaml");
  const auto eager = expand_suite(s2);
  const SuiteCases lazy(s2);
  ASSERT_EQ(lazy.size(), 3u * 2u * 3u * 2u);
  ASSERT_EQ(eager.size(), lazy.size());
  // The order, by hand: scenes, then planners, then grid values, then seeds.
  std::size_t k = 0;
  for (int scene = 0; scene < 3; ++scene)
    for (const char* planner : {"tracker", "cmpc"})
      for (const char* v : {"1.0", "2.0", "3.0"})
        for (std::uint64_t seed : {1u, 5u}) {
          // Visited backwards too: a case does not depend on the one computed before it.
          const SweepCase c = lazy.at(lazy.size() - 1 - k), d = lazy.at(k);
          EXPECT_EQ(d.planner, planner);
          EXPECT_EQ(d.grid_point.at(0).second, v);
          EXPECT_EQ(d.seed, seed);
          EXPECT_EQ(d.scenario->name, eager[k].scenario->name);
          EXPECT_EQ(d.id, eager[k].id) << k;
          EXPECT_EQ(c.id, eager[lazy.size() - 1 - k].id) << k;
          EXPECT_EQ(d.overrides, eager[k].overrides);
          EXPECT_EQ(d.params.values(), eager[k].params.values());
          if (d.planner == "tracker") {
            EXPECT_DOUBLE_EQ(d.params.number("lookahead"), 2.5);
          }
          ++k;
        }
  std::set<std::string> scenes;
  for (const auto& c : eager) scenes.insert(c.scenario_hash);
  EXPECT_EQ(scenes.size(), 3u);
}

std::string ten_million_cases_yaml() {
  // 1 scenario × 1 planner × 1000 grid values × 10000 seeds = 10^7 cases.
  std::string values;
  for (int i = 0; i < 1000; ++i) values += (i ? ", " : "") + std::to_string(1.0 + 0.01 * i);
  return "name: huge\nplanners: [tracker]\nscenarios:\n  - file: " + kCorridor +
         "\nseeds: {from: 1, to: 10000}\ngrid:\n  planner.lookahead: [" + values + "]\n";
}

TEST(SuiteLazy, TenMillionCasesInConstantMemory) {
  const Suite suite = load_suite_text(ten_million_cases_yaml(), "huge.yaml");
  // Held in memory, they are refused...
  EXPECT_THROW(expand_suite(suite), InputError);
  // ...computed from their index, they are not.
  const std::size_t before = mallinfo2().uordblks;
  const SuiteCases lazy(suite);
  ASSERT_EQ(lazy.size(), 10000000u);
  // Count by index (every 9973rd case, and the last): memory stays flat while ids stay distinct.
  std::size_t counted = 0, peak = 0;
  std::set<std::string> sample;
  for (std::uint64_t k = 0; k < lazy.size(); k += 9973) {
    const SweepCase c = lazy.at(k);
    EXPECT_EQ(c.index, k);
    EXPECT_EQ(c.seed, 1 + k % 10000);
    if (sample.size() < 100) sample.insert(c.id);
    ++counted;
    peak = std::max(peak, static_cast<std::size_t>(mallinfo2().uordblks));
  }
  const SweepCase last = lazy.at(lazy.size() - 1);
  EXPECT_EQ(last.seed, 10000u);
  EXPECT_EQ(last.grid_point.at(0).second, std::to_string(1.0 + 0.01 * 999));
  EXPECT_EQ(counted, 1003u);
  EXPECT_EQ(sample.size(), 100u);
  // The loaded scenario and the suite's text are all it holds: far below one case per byte
  // (eager: about 2 kB per case, 20 GB here).
  EXPECT_LT(peak - std::min(peak, before), 4u << 20) << "bytes in use grew by " << (peak - before);
  EXPECT_THROW(lazy.at(lazy.size()), InternalError);
}

TEST(SuiteLazy, AbsurdProductsAreRefused) {
  // 10^3 values on each of 3 keys × 10^5 seeds = 10^14: refused at construction, exit 2 class.
  std::string values;
  for (int i = 0; i < 1000; ++i) values += (i ? ", " : "") + std::to_string(1.0 + 0.01 * i);
  std::string yaml = "name: absurd\nplanners: [tracker]\nscenarios:\n  - file: " + kCorridor +
                     "\nseeds: {from: 1, to: 100000}\ngrid:\n";
  for (const char* key : {"lookahead", "v_ref", "goal_slowdown"})
    yaml += "  planner." + std::string(key) + ": [" + values + "]\n";
  try {
    SuiteCases lazy(load_suite_text(yaml, "absurd.yaml"));
    FAIL() << "accepted " << lazy.size() << " cases";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("absurd.yaml: suite 'absurd' expands to"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace occnav
