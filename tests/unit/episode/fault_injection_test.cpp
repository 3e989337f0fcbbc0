// Solver faults inside a real episode (issue 8): the solver is made to return NaN, or to run out
// of iterations, at chosen steps through the EpisodeOptions::configure_planner seam. The planner
// falls back, the episode goes on to its normal end, and every fallback is counted in the metrics.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "occnav/episode/episode.hpp"
#include "occnav/planners/cmpc.hpp"
#include "occnav/scenario/loader.hpp"

namespace occnav {
namespace {

Scenario short_corridor() {
  Scenario s = load_scenario_file(std::string(OCCNAV_SOURCE_DIR) + "/scenarios/corridor.yaml");
  s.sim.time_limit = 3.0;  // 30 control steps
  return s;
}

int count_fallback_rows(const EpisodeResult& r) {
  int n = 0;
  for (const auto& row : r.record.trace) n += row.planned && row.fallback ? 1 : 0;
  return n;
}

TEST(FaultInjection, SolverNaNAtChosenStepsFallsBackAndIsCounted) {
  const Scenario s = short_corridor();
  EpisodeOptions clean;
  clean.planner = "cmpc";
  const EpisodeResult base = run_episode(s, clean);
  ASSERT_EQ(base.status, "ok");

  const std::set<int> bad_calls = {4, 11, 19};
  EpisodeOptions eo = clean;
  int armed = 0;
  eo.configure_planner = [&](Planner& p) {
    auto* cmpc = dynamic_cast<CmpcPlanner*>(&p);
    ASSERT_NE(cmpc, nullptr);
    cmpc->fault_injection().nan_hook = [bad_calls](int call, int iteration) {
      return iteration == 0 && bad_calls.count(call) > 0;
    };
    ++armed;
  };
  const EpisodeResult r = run_episode(s, eo);
  EXPECT_EQ(armed, 1);
  EXPECT_EQ(r.status, "ok");
  // The episode ran to its normal end: as many control steps as the clean run.
  EXPECT_EQ(r.record.trace.size(), base.record.trace.size());
  // Each poisoned step used the fallback, with a finite command.
  for (int k : bad_calls) {
    ASSERT_LT(static_cast<std::size_t>(k), r.record.trace.size());
    const TraceRow& row = r.record.trace[static_cast<std::size_t>(k)];
    EXPECT_TRUE(row.planned) << "step " << k;
    EXPECT_TRUE(row.fallback) << "step " << k;
    EXPECT_TRUE(std::isfinite(row.v_cmd) && std::isfinite(row.omega_cmd)) << "step " << k;
  }
  // ... and the metrics count them (plus any the clean run also had).
  EXPECT_GE(r.metrics.fallback_count, static_cast<int>(bad_calls.size()));
  EXPECT_EQ(r.metrics.fallback_count, count_fallback_rows(r));
  EXPECT_EQ(base.metrics.fallback_count, count_fallback_rows(base));
  double stored = -1.0;
  for (const auto& [k, v] : r.metrics.numeric())
    if (k == "fallback_count") stored = v;
  EXPECT_EQ(stored, static_cast<double>(r.metrics.fallback_count));
}

TEST(FaultInjection, NoConvergenceAtAStepIsSurvived) {
  const Scenario s = short_corridor();
  EpisodeOptions eo;
  eo.planner = "cmpc";
  eo.configure_planner = [](Planner& p) {
    auto& f = dynamic_cast<CmpcPlanner&>(p).fault_injection();
    f.kind = solver::FaultInjection::Kind::kNoConvergence;
    f.at_call = 6;
  };
  const EpisodeResult r = run_episode(s, eo);
  EXPECT_EQ(r.status, "ok");
  ASSERT_GT(r.record.trace.size(), 7u);
  const TraceRow& row = r.record.trace[6];
  EXPECT_TRUE(row.planned);
  EXPECT_FALSE(row.converged);  // ran to the iteration budget
  EXPECT_TRUE(row.fallback || row.status == PlanStatus::kMaxIterations);
  EXPECT_TRUE(std::isfinite(row.v_cmd));
  EXPECT_EQ(r.metrics.fallback_count, count_fallback_rows(r));
  // The episode went on past the faulty step to the time limit.
  EXPECT_TRUE(r.record.trace.back().t >= s.sim.time_limit - 1e-9 || r.metrics.success);
}

TEST(FaultInjection, NaNAtEveryCallStillFinishesTheEpisode) {
  const Scenario s = short_corridor();
  EpisodeOptions eo;
  eo.planner = "mpc-best";
  eo.configure_planner = [](Planner& p) {
    auto& f = dynamic_cast<CmpcPlanner&>(p).fault_injection();
    f.kind = solver::FaultInjection::Kind::kNaN;
    f.at_call = -1;
  };
  const EpisodeResult r = run_episode(s, eo);
  EXPECT_EQ(r.status, "ok");
  const int planned = static_cast<int>(r.record.trace.size()) - 1;  // the last row is the stop row
  EXPECT_EQ(planned, 30);  // 3 s at 10 Hz: every step planned (by the fallback)
  EXPECT_EQ(r.metrics.fallback_count, planned);
  for (const auto& row : r.record.trace) {
    EXPECT_TRUE(std::isfinite(row.pose.p.x) && std::isfinite(row.pose.p.y));
  }
}

TEST(FaultInjection, PlannerThatThrowsEndsTheEpisodeWithAnErrorStatusNotTheProgram) {
  const Scenario s = short_corridor();
  EpisodeOptions eo;
  eo.planner = "cmpc";
  eo.configure_planner = [](Planner& p) {
    dynamic_cast<CmpcPlanner&>(p).fault_injection().nan_hook = [](int call, int) -> bool {
      if (call == 3) throw std::runtime_error("injected solver failure");
      return false;
    };
  };
  EpisodeResult r;
  ASSERT_NO_THROW(r = run_episode(s, eo));
  EXPECT_NE(r.status, "ok");
  EXPECT_NE(r.status.find("injected solver failure"), std::string::npos) << r.status;
  EXPECT_EQ(r.record.trace.size(), 4u);  // steps 0-2 planned, step 3 recorded unplanned
}

TEST(FaultInjection, EmptySeamChangesNothing) {
  const Scenario s = short_corridor();
  EpisodeOptions a;
  a.planner = "cmpc";
  EpisodeOptions b = a;
  b.configure_planner = [](Planner&) {};
  const EpisodeResult ra = run_episode(s, a), rb = run_episode(s, b);
  ASSERT_EQ(ra.record.trace.size(), rb.record.trace.size());
  for (std::size_t i = 0; i < ra.record.trace.size(); ++i) {
    EXPECT_EQ(ra.record.trace[i].pose.p.x, rb.record.trace[i].pose.p.x);
    EXPECT_EQ(ra.record.trace[i].pose.p.y, rb.record.trace[i].pose.p.y);
  }
}

}  // namespace
}  // namespace occnav
