// The point the solver's unicycle moves (plan_point). The car's rear axle moves as that unicycle
// exactly; its footprint centre, the observed pose, also slides sideways at ω·wheelbase/2 in a
// turn. So a plan made for the rear axle and recorded at the centre (copy_trajectory) predicts
// where the car's centre goes, and a plan made for the centre (the paper's model) cuts the
// inside of the turn. Measured here on a 90° left turn without obstacles: the plan of each step
// against the car's centre one plan step (0.25 s) and four (1 s) later. The reference path's
// corridor (path_corridor.hpp) is off: on this short turn, with the goal 6 m past the corner,
// the plans ride the corridor's outer edge and loop into the goal, and their 1 s prediction
// misses by 0.23 m (rear axle) and 0.29 m (centre), which would hide the plan point's effect.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "occnav/episode/episode.hpp"
#include "support/scene_builder.hpp"

namespace occnav {
namespace {

struct PredictionError {
  double stage1 = 0.0;  // largest distance, plan stage 1 (0.25 s) vs the car's centre then, m
  double stage4 = 0.0;  // the same at stage 4 (1 s)
  double turn_rate = 0.0;  // largest |ω| of the car over the compared steps, rad/s
};

PredictionError prediction_error(const std::string& plan_point) {
  Scenario s = test::straight_road("turn", 8.0);
  s.robot.goal = {6.0, 6.0};
  s.reference_path = {{0.0, 0.0}, {6.0, 0.0}, {6.0, 6.0}};
  EpisodeOptions o;
  o.planner = "mpc-best";
  o.overrides = {{"plan_point", plan_point}, {"path_corridor", "0"}};
  o.record_steps = true;
  const EpisodeResult r = run_episode(s, o);
  EXPECT_EQ(r.status, "ok");
  EXPECT_GT(r.metrics.goal_reached, 0.5) << plan_point;
  const auto& steps = r.record.steps;
  PredictionError e;
  // Control steps are 0.1 s apart; plan stage k is 0.25·k s after its step.
  for (std::size_t i = 10; i + 10 < steps.size(); ++i) {
    const Plan& plan = steps[i].plan;
    if (plan.branches.empty() || plan.branches[0].states.size() < 5 || plan.status == PlanStatus::kFallback) continue;
    const auto centre_at = [&](double t) {
      // The recorded poses are 0.1 s apart: interpolate linearly.
      const double u = (t - steps[i].t) / 0.1;
      const std::size_t j = i + static_cast<std::size_t>(std::floor(u));
      const double f = u - std::floor(u);
      return steps[j].pose.p * (1.0 - f) + steps[std::min(j + 1, steps.size() - 1)].pose.p * f;
    };
    e.stage1 = std::max(e.stage1, distance(plan.branches[0].states[1].p, centre_at(steps[i].t + 0.25)));
    e.stage4 = std::max(e.stage4, distance(plan.branches[0].states[4].p, centre_at(steps[i].t + 1.0)));
  }
  for (const TraceRow& row : r.record.trace) e.turn_rate = std::max(e.turn_rate, std::abs(row.omega));
  return e;
}

TEST(PlanPoint, PlansForTheRearAxlePredictTheCarsCentre) {
  const PredictionError rear = prediction_error("rear_axle"), centre = prediction_error("centre");
  // Both turn hard enough for the slip to matter: ω ≈ 0.4 rad/s, a sideways slide of the centre of
  // ω·wheelbase/2 ≈ 0.1 m/s, some 0.1 m over a second, which a centre plan does not predict.
  EXPECT_GT(rear.turn_rate, 0.3);
  EXPECT_GT(centre.turn_rate, 0.3);
  // Measured: the rear-axle plan's 1 s prediction misses by at most 0.086 m (the steering lag and
  // replanning), the centre plan's by 0.276 m.
  EXPECT_LT(rear.stage4, 0.12) << "rear " << rear.stage4 << ", centre " << centre.stage4;
  EXPECT_GT(centre.stage4, 2.0 * rear.stage4) << "rear " << rear.stage4 << ", centre " << centre.stage4;
  EXPECT_LT(rear.stage1, centre.stage1) << "rear " << rear.stage1 << ", centre " << centre.stage1;
}

}  // namespace
}  // namespace occnav
