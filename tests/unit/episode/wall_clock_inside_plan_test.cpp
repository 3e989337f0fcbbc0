// --wall-clock-limit inside one plan() call (issue 15): the episode opens a DeadlineScope around
// plan(), and the solver stops between two ADMM iterations once it passes. A slow solve is
// injected through the solver's FaultInjection seam (a hook that sleeps in every ADMM iteration,
// with the stopping rule switched off so one solve would take 300 iterations): the test counts
// the iterations that ran, it does not time anything.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "occnav/core/deadline.hpp"
#include "occnav/episode/episode.hpp"
#include "occnav/planners/cmpc.hpp"
#include "occnav/scenario/loader.hpp"

namespace occnav {
namespace {

Scenario short_corridor() {
  Scenario s = load_scenario_file(std::string(OCCNAV_SOURCE_DIR) + "/scenarios/corridor.yaml");
  s.sim.time_limit = 3.0;
  return s;
}

TEST(WallClockInsidePlan, SlowSolveIsCutBetweenIterationsAndEndsTheEpisode) {
  const Scenario s = short_corridor();
  EpisodeOptions eo;
  eo.planner = "cmpc";
  eo.wall_clock_limit_s = 0.1;
  int iterations = 0, max_iterations = 0;
  eo.configure_planner = [&](Planner& p) {
    auto* cmpc = dynamic_cast<CmpcPlanner*>(&p);
    ASSERT_NE(cmpc, nullptr);
    solver::FaultInjection& f = cmpc->fault_injection();
    f.kind = solver::FaultInjection::Kind::kNoConvergence;  // every call runs to max_iterations ...
    f.at_call = -1;
    f.nan_hook = [&](int, int) {  // ... at 5 ms an iteration: 300 of them would be 1.5 s a call
      ++iterations;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      return false;
    };
    max_iterations = solver::SolverOptions{}.max_iterations;
  };
  const EpisodeResult r = run_episode(s, eo);
  EXPECT_EQ(r.status, "error: wall-clock limit");
  ASSERT_GT(max_iterations, 0);
  // The first solve was stopped inside: it ran at least one iteration and far fewer than its
  // budget (0.1 s / 5 ms ≈ 20), and no further solve started.
  EXPECT_GE(iterations, 1);
  EXPECT_LT(iterations, max_iterations);
  // The cut plan was not executed: the trace is the one unplanned row at t = 0.
  ASSERT_EQ(r.record.trace.size(), 1u);
  EXPECT_FALSE(r.record.trace[0].planned);
  EXPECT_EQ(r.record.trace[0].t, 0.0);
  EXPECT_EQ(r.metrics.steps, 0);
}

TEST(WallClockInsidePlan, ALimitThatIsNotHitChangesNothing) {
  const Scenario s = short_corridor();
  for (const char* planner : {"cmpc", "control-tree", "mpc-worst"}) {
    EpisodeOptions plain;
    plain.planner = planner;
    EpisodeOptions limited = plain;
    limited.wall_clock_limit_s = 3600.0;  // a DeadlineScope around every plan(), never reached
    const EpisodeResult a = run_episode(s, plain), b = run_episode(s, limited);
    ASSERT_EQ(a.status, "ok") << planner;
    ASSERT_EQ(b.status, "ok") << planner;
    ASSERT_EQ(a.record.trace.size(), b.record.trace.size()) << planner;
    for (std::size_t k = 0; k < a.record.trace.size(); ++k) {
      const TraceRow &x = a.record.trace[k], &y = b.record.trace[k];
      EXPECT_EQ(x.pose.p.x, y.pose.p.x) << planner << " row " << k;
      EXPECT_EQ(x.pose.p.y, y.pose.p.y) << planner << " row " << k;
      EXPECT_EQ(x.pose.theta, y.pose.theta) << planner << " row " << k;
      EXPECT_EQ(x.v_cmd, y.v_cmd) << planner << " row " << k;
      EXPECT_EQ(x.omega_cmd, y.omega_cmd) << planner << " row " << k;
      EXPECT_EQ(x.iterations, y.iterations) << planner << " row " << k;
    }
  }
}

TEST(Deadline, ScopesNestAndRestore) {
  EXPECT_FALSE(deadline_passed());  // no scope: never passed
  {
    const DeadlineScope past(DeadlineClock::now() - std::chrono::seconds(1));
    EXPECT_TRUE(deadline_passed());
    {
      const DeadlineScope none(std::nullopt);
      EXPECT_FALSE(deadline_passed());
      const DeadlineScope future(DeadlineClock::now() + std::chrono::hours(1));
      EXPECT_FALSE(deadline_passed());
    }
    EXPECT_TRUE(deadline_passed());  // the outer scope again
    bool other_thread = true;
    std::thread([&] { other_thread = deadline_passed(); }).join();
    EXPECT_FALSE(other_thread);  // a deadline belongs to its thread
  }
  EXPECT_FALSE(deadline_passed());
}

}  // namespace
}  // namespace occnav
