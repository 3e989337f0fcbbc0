// The keep-in rows the CMPC family hands the solver for a bending reference path
// (path_corridor.hpp, CmpcPlanner::fill_keep_in), by hand on an L-shaped path: (0,0) → (20,0) →
// (20,20). The first plan has no previous one: the rows are linearised on the robot rolled
// straight on at its measured speed, here at rest. A robot on the path gets no row (its points
// are on the path); a robot 2.5 m beside the first leg (1 m outside) gets that leg's edge,
// a = (0, 1) at y = 1.5 m, and is let back in at 0.5 m/s.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "occnav/planners/cmpc.hpp"
#include "occnav/planners/registry.hpp"
#include "support/scene_builder.hpp"

namespace occnav {
namespace {

Scenario l_path() { return test::l_turn_road("l-path", 20.0, 20.0); }

const solver::ProblemSpec& first_problem(const std::string& planner, const Scenario& s, Pose pose,
                                         std::unique_ptr<Planner>& keep,
                                         const std::vector<std::pair<std::string, std::string>>& overrides = {}) {
  keep = make_planner(planner, s, overrides);
  keep->reset(1);
  keep->plan(test::observe(s, 0, 1, pose, 0.0, 0.0, {}));
  return dynamic_cast<const CmpcPlanner&>(*keep).solver().problem();
}

TEST(PathCorridorRows, ARobotOnThePathGetsNoRow) {
  const Scenario s = l_path();
  std::unique_ptr<Planner> p;
  const solver::ProblemSpec& prob = first_problem("cmpc", s, {{2.0, 0.0}, 0.0}, p);
  for (int z = 0; z < prob.n_branches; ++z) {
    const solver::BranchSpec& b = prob.branches[z];
    EXPECT_EQ(b.keep_in_weight, 10.0);
    for (int k = 0; k < prob.horizon; ++k) EXPECT_EQ(b.keep_in[k].a, Eigen::Vector2d::Zero()) << k;
  }
}

TEST(PathCorridorRows, ARobotOutsideIsLetBackInAtHalfAMetrePerSecond) {
  const Scenario s = l_path();
  std::unique_ptr<Planner> p;
  // 2.5 m left of the first leg, at rest: 1 m outside the 1.5 m corridor. The plan point is the
  // rear axle, a quarter of the wheelbase behind the centre, still 2.5 m from the leg.
  const solver::ProblemSpec& prob = first_problem("mpc-worst", s, {{5.0, 2.5}, 0.0}, p);
  const solver::BranchSpec& b = prob.branches[0];
  ASSERT_EQ(b.keep_in_weight, 10.0);
  for (int k = 0; k < prob.horizon; ++k) {
    const double t = (k + 1) * prob.dt;
    const double slack = std::max(0.0, 1.0 - 0.5 * t);
    EXPECT_NEAR(b.keep_in[k].a.x(), 0.0, 1e-12) << k;
    EXPECT_NEAR(b.keep_in[k].a.y(), 1.0, 1e-12) << k;
    // g(p) = y − 1.5 − slack: at the robot's y = 2.5 the row asks for 1 − slack.
    EXPECT_NEAR(b.keep_in[k].a.dot(Eigen::Vector2d(0.0, 2.5)) + b.keep_in[k].b, 1.0 - slack, 1e-12) << k;
  }
}

TEST(PathCorridorRows, AStraightPathOrTheOptionOffGivesNone) {
  std::unique_ptr<Planner> p;
  const Scenario straight = test::straight_road("straight", 20.0);
  EXPECT_EQ(first_problem("cmpc", straight, {{2.0, 1.0}, 0.0}, p).branches[0].keep_in_weight, 0.0);
  EXPECT_EQ(first_problem("cmpc", l_path(), {{2.0, 1.0}, 0.0}, p, {{"path_corridor", "0"}}).branches[0].keep_in_weight,
            0.0);
}

}  // namespace
}  // namespace occnav
