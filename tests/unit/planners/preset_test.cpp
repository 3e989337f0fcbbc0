// PLANNER@PRESET names (presets.hpp): the planner with the preset's values as its defaults,
// everything else as the plain planner declares it, found by name everywhere a planner is.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "occnav/planners/presets.hpp"
#include "occnav/planners/registry.hpp"
#include "support/scene_builder.hpp"

namespace occnav {
namespace {

std::map<std::string, ParamValue> defaults_of(const std::string& planner) {
  std::map<std::string, ParamValue> m;
  for (const ParamDecl& d : find_planner(planner).declare()) m[d.key] = d.default_value;
  return m;
}

TEST(PlannerPreset, PaperLiteralSetsThePrintedValuesAndKeepsTheRest) {
  const PlannerPreset* literal = nullptr;
  for (const PlannerPreset& p : planner_presets())
    if (p.name == "paper-literal") literal = &p;
  ASSERT_NE(literal, nullptr);
  for (const std::string base : {"cmpc", "cmpc0", "mpc-best", "mpc-worst"}) {
    const auto plain = defaults_of(base);
    const auto preset = defaults_of(base + "@paper-literal");
    ASSERT_EQ(plain.size(), preset.size()) << base;
    // The printed values, as the paper's Section IV/V-A gives them.
    EXPECT_EQ(std::get<double>(preset.at("rho_kin")), 1.0);
    EXPECT_EQ(std::get<double>(preset.at("rho_obs")), 1.0);
    EXPECT_EQ(std::get<double>(preset.at("rho_risk")), 1.0);
    EXPECT_EQ(std::get<double>(preset.at("rho_cons_growth")), 1.0);
    EXPECT_EQ(std::get<std::string>(preset.at("risk_model")), "paper");
    // The paper's tangent-point centres, visible obstacles only, the robot a circle at its centre
    // (our defaults differ in each).
    EXPECT_EQ(std::get<double>(preset.at("risk_hiding_room")), 0.0);
    EXPECT_EQ(std::get<double>(preset.at("remember_obstacles")), 0.0);
    EXPECT_EQ(std::get<std::string>(preset.at("plan_point")), "centre");
    EXPECT_EQ(std::get<std::string>(preset.at("footprint")), "circle");
    EXPECT_EQ(std::get<std::string>(plain.at("plan_point")), "rear_axle");
    EXPECT_EQ(std::get<double>(plain.at("risk_hiding_room")), 1.0);
    EXPECT_EQ(std::get<double>(preset.at("feasibility_tol")), 1e6);
    // Every key the preset does not name keeps the plain planner's default.
    for (const auto& [key, value] : plain) {
      bool named = false;
      for (const auto& kv : literal->values) named = named || kv.first == key;
      if (!named) {
        EXPECT_EQ(preset.at(key), value) << base << " " << key;
      }
    }
  }
}

TEST(PlannerPreset, LayersStillApplyOnTopAndTheVariantIsNotListed) {
  const Scenario s = test::straight_road("preset", 20.0);
  const ParamSet p = resolve_params("cmpc@paper-literal", s, {{"rho_kin", "50"}});
  EXPECT_EQ(p.number("rho_kin"), 50.0);
  EXPECT_EQ(p.number("rho_obs"), 1.0);
  for (const PlannerInfo& info : planner_registry()) EXPECT_EQ(info.name.find('@'), std::string::npos) << info.name;
  EXPECT_EQ(find_planner("cmpc@paper-literal").paper_name, "CMPC (paper-literal)");
}

TEST(PlannerPreset, UnknownPresetOrPlannerOutsideItIsAnInputError) {
  EXPECT_THROW(find_planner("cmpc@no-such-preset"), InputError);
  EXPECT_THROW(find_planner("control-tree@paper-literal"), InputError);  // its settings are its own code's
  EXPECT_THROW(find_planner("tracker@paper-literal"), InputError);
  EXPECT_EQ(lookup_planner("cmpc@"), nullptr);
}

}  // namespace
}  // namespace occnav
