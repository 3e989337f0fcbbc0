// The CMPC family's prediction and risk-circle options reach the problem the solver gets:
// predict_stop (prediction.hpp) gives seen movers' circles a stop time within the horizon, and
// risk_reveal (risk_reveal.hpp) cuts risk circles after a state of the horizon; with either off,
// no circle carries one. Dense scene 2 (the generator's defaults), where cmpc sees a moving
// mover with risk circles in its plan (risk_escape_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "occnav/episode/episode.hpp"
#include "occnav/planners/cmpc.hpp"
#include "occnav/scenegen/dense_generator.hpp"

namespace occnav {
namespace {

struct Seen {
  int stopped = 0;       // mover circles with a finite stop time
  int bad_stop = 0;      // ... outside [0, N·dt]
  int cut = 0;           // risk circles with a last step
  int bad_cut = 0;       // ... outside [1, N]
  int movers = 0;        // circles with a velocity
};

Seen run(std::vector<std::pair<std::string, std::string>> overrides) {
  Scenario s = generate_dense(DenseParams{}, 2);
  s.sim.time_limit = 12.0;  // past the first mover (seen moving at 9.8 s)
  EpisodeOptions eo;
  eo.planner = "cmpc";
  eo.overrides = std::move(overrides);
  const CmpcPlanner* planner = nullptr;
  eo.configure_planner = [&](Planner& p) { planner = dynamic_cast<const CmpcPlanner*>(&p); };
  Seen seen;
  eo.on_step = [&](const RecordedStep&) {
    if (planner == nullptr) return;
    const solver::ProblemSpec& p = planner->solver().problem();
    const double horizon_t = p.horizon * p.dt;
    for (int z = 0; z < p.n_branches; ++z) {
      const solver::BranchSpec& b = p.branches[z];
      for (int j = 0; j < b.n_circles(); ++j) {
        const solver::MovingCircle& c = b.circles[j];
        if (c.vel.norm() > 0.0) ++seen.movers;
        if (std::isfinite(c.stop_time)) {
          ++seen.stopped;
          seen.bad_stop += c.stop_time < 0.0 || c.stop_time > horizon_t + 1e-9 || j >= b.n_obstacles;
        }
        if (c.last_step != std::numeric_limits<int>::max()) {
          ++seen.cut;
          seen.bad_cut += c.last_step < 1 || c.last_step > p.horizon || j < b.n_obstacles;
        }
      }
    }
  };
  EXPECT_EQ(run_episode(s, eo).status, "ok");
  return seen;
}

TEST(PlannerOptions, SeenMoversStopWithinTheHorizonOnlyWithPredictStop) {
  const Seen on = run({});  // predict_stop is on by default
  ASSERT_GT(on.movers, 0);
  EXPECT_GT(on.stopped, 0);
  EXPECT_EQ(on.bad_stop, 0);
  const Seen off = run({{"predict_stop", "false"}});
  ASSERT_GT(off.movers, 0);
  EXPECT_EQ(off.stopped, 0);
}

TEST(PlannerOptions, RiskCirclesAreCutWithinTheHorizonOnlyWithRiskReveal) {
  const Seen on = run({{"risk_reveal", "true"}});
  EXPECT_GT(on.cut, 0);
  EXPECT_EQ(on.bad_cut, 0);
  EXPECT_EQ(run({}).cut, 0);  // off by default
}

}  // namespace
}  // namespace occnav
