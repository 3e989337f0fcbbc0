// Faults inside real episodes of a sweep (issue 8): a planner that throws in the middle of an
// episode (armed through EpisodeOptions::configure_planner) and an episode function that throws
// are each stored as that case's failure with the reason; every other case finishes normally.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

#include "occnav/planners/cmpc.hpp"
#include "sweep_test_util.hpp"

namespace occnav {
namespace {

using ::testing::HasSubstr;

const char* kSuite =
    "name: faults\n"
    "planners: [cmpc, tracker]\n"
    "scenarios:\n"
    "  - generate: {count: 3, first_seed: 7, params: {length: 18, width: 6, density: 0.1, movers: 1, time_limit: 2}}\n"
    "seeds: [1, 2]\n";

TEST(SweepFaults, AThrowingPlannerFailsItsEpisodeOnlyAndTheSweepFinishes) {
  test::TempDir dir;
  const Suite suite = load_suite_text(kSuite, "faults.yaml");
  const auto cases = expand_suite(suite);
  ASSERT_EQ(cases.size(), 12u);
  const std::string bad_scene = cases.front().scenario->name;  // the first generated scene
  SweepOptions o;
  o.jobs = 2;
  o.episode = [bad_scene](const Scenario& s, const EpisodeOptions& eo_in) {
    EpisodeOptions eo = eo_in;
    // cmpc on the first scene with seed 1: the solver throws at its 5th call (mid-episode).
    if (s.name == bad_scene && eo.planner == "cmpc" && eo.seed == 1u)
      eo.configure_planner = [](Planner& p) {
        dynamic_cast<CmpcPlanner&>(p).fault_injection().nan_hook = [](int call, int) -> bool {
          if (call == 4) throw std::runtime_error("injected mid-episode failure");
          return false;
        };
      };
    // tracker with seed 2 on the first scene: the episode itself throws (outside the loop).
    if (s.name == bad_scene && eo.planner == "tracker" && eo.seed == 2u)
      throw std::logic_error("injected episode exception");
    return run_episode(s, eo);
  };
  const std::string db = dir.file("faults.db");
  const SweepSummary sum = run_sweep(suite, cases, db, o);
  EXPECT_EQ(sum.ran, cases.size());
  EXPECT_EQ(sum.failed, 2u);
  EXPECT_FALSE(sum.interrupted);
  std::size_t ok = 0;
  for (const auto& r : ResultsDb::open_existing(db).episodes()) {
    if (r.scenario == bad_scene && r.planner == "cmpc" && r.seed == 1u) {
      EXPECT_EQ(r.status, "failed");
      EXPECT_THAT(r.error, HasSubstr("injected mid-episode failure"));
    } else if (r.scenario == bad_scene && r.planner == "tracker" && r.seed == 2u) {
      EXPECT_EQ(r.status, "failed");
      EXPECT_THAT(r.error, HasSubstr("injected episode exception"));
    } else {
      EXPECT_EQ(r.status, "ok") << r.planner << " " << r.scenario << " " << r.error;
      EXPECT_GT(r.metric("steps"), 0.0);
      ++ok;
    }
  }
  EXPECT_EQ(ok, 10u);
}

}  // namespace
}  // namespace occnav
