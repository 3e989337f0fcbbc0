// A suite names PLANNER@PRESET like any planner, with planner_params of its own.
#include <gtest/gtest.h>

#include <string>

#include "occnav/sweep/suite.hpp"

namespace occnav {
namespace {

TEST(SuitePreset, RunsItByNameWithItsOwnPlannerParams) {
  const Suite suite = load_suite_text(
      "name: t\nplanners: [cmpc@paper-literal]\nplanner_params:\n  cmpc@paper-literal: {rho_obs: 3}\n"
      "scenarios:\n  - file: scenarios/paper.yaml\nseeds: [1]\n",
      std::string(OCCNAV_SOURCE_DIR) + "/suite.yaml");
  const auto cases = expand_suite(suite);
  ASSERT_EQ(cases.size(), 1u);
  EXPECT_EQ(cases[0].planner, "cmpc@paper-literal");
}

}  // namespace
}  // namespace occnav
