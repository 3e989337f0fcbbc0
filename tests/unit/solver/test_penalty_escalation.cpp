// ALM penalty escalation (SolverOptions::penalty_*) on problems recorded from real episodes where
// fixed penalties stall: without escalation the solve ends above feasibility_tol after 300
// ADMM iterations; with it (the default) the same cold solve converges within tolerance. The
// independent check that a feasible point exists for 54 and 92 is Ipopt (bench_ipopt_compare
// solved both to a violation below 1e-8); 66 is one Ipopt declares locally infeasible.
#include <gtest/gtest.h>

#include <sstream>

#include "occnav/solver/consensus_solver.hpp"
#include "support/problem_io.hpp"

namespace occnav::solver {
namespace {

std::vector<RecordedProblem> recorded() {
  return read_problems_file(std::string(OCCNAV_TEST_DATA) + "/solver/stagnating-problems.txt");
}

SolveReport cold_solve(const ProblemSpec& p, int check_every) {
  SolverOptions o;
  o.schedule.rho_growth = 1.02;  // the cmpc planner's consensus schedule
  o.parallel = false;
  o.penalty_check_every = check_every;
  ConsensusSolver s(o);
  return s.solve(p);
}

TEST(PenaltyEscalation, StalledProblemsConvergeWithEscalation) {
  const auto probs = recorded();
  ASSERT_EQ(probs.size(), 3u);
  for (int i : {0, 1}) {
    SCOPED_TRACE(probs[i].source + " step " + std::to_string(probs[i].step));
    const SolveReport fixed = cold_solve(probs[i].problem, 0);
    EXPECT_FALSE(fixed.converged);
    EXPECT_GT(fixed.max_violation, SolverOptions{}.feasibility_tol);
    const SolveReport esc = cold_solve(probs[i].problem, SolverOptions{}.penalty_check_every);
    EXPECT_TRUE(esc.converged);
    EXPECT_LE(esc.max_violation, SolverOptions{}.feasibility_tol);
    double scale = 1.0;
    for (int z = 0; z < esc.n_branches; ++z) scale = std::max(scale, esc.branches[z].penalty_scale);
    EXPECT_GT(scale, 1.0);  // escalation is what made the difference
    EXPECT_LE(scale, SolverOptions{}.penalty_scale_max);
  }
}

TEST(PenaltyEscalation, ScaleIsCappedAndResetEverySolve) {
  const auto probs = recorded();
  SolverOptions o;
  o.schedule.rho_growth = 1.02;
  o.parallel = false;
  ConsensusSolver s(o);
  const SolveReport& a = s.solve(probs[2].problem);  // the infeasible one: escalates to the cap
  double scale = 0.0;
  for (int z = 0; z < a.n_branches; ++z) scale = std::max(scale, a.branches[z].penalty_scale);
  EXPECT_LE(scale, o.penalty_scale_max);
  EXPECT_GT(scale, 1.0);
  // The escalated scale does not leak into the next solve: the next cold solve of another problem
  // on the same solver gives exactly what a fresh solver gives.
  s.reset();
  const SolveReport first = s.solve(probs[0].problem);
  ConsensusSolver fresh(o);
  const SolveReport again = fresh.solve(probs[0].problem);
  EXPECT_EQ(first.iterations, again.iterations);
  EXPECT_EQ(first.max_violation, again.max_violation);
}

TEST(ProblemIo, RoundTripIsExact) {
  const auto probs = recorded();
  std::stringstream text;
  write_problems(text, probs);
  const auto back = read_problems(text, "round trip");
  ASSERT_EQ(back.size(), probs.size());
  for (std::size_t i = 0; i < probs.size(); ++i) {
    const ProblemSpec &a = probs[i].problem, &b = back[i].problem;
    EXPECT_EQ(back[i].source, probs[i].source);
    EXPECT_EQ(a.s0, b.s0);
    EXPECT_EQ(a.n_branches, b.n_branches);
    for (int z = 0; z < a.n_branches; ++z) {
      ASSERT_EQ(a.branches[z].n_circles(), b.branches[z].n_circles());
      for (int j = 0; j < a.branches[z].n_circles(); ++j) {
        EXPECT_EQ(a.branches[z].circles[j].c0, b.branches[z].circles[j].c0);
        EXPECT_EQ(a.branches[z].circles[j].r, b.branches[z].circles[j].r);
      }
    }
  }
  std::stringstream bad("problem x 1 24 0.25 8 0 0 0 0 0 0 1.8 1 1 1 1 1 1 1 0 2.5 1.4 2 0\n");
  EXPECT_THROW(read_problems(bad, "bad.txt"), std::runtime_error);
}

}  // namespace
}  // namespace occnav::solver
