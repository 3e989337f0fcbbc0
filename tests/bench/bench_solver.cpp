// Solver benchmarks (Google Benchmark). Run:
//   build-solver/tests/bench/bench_solver --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
// Reported per benchmark: the mean time per solve (Google Benchmark's column) and, as counters,
// the median and p99 of individual solve() wall times (µs) and mean ADMM iterations.
#include "occnav/solver/consensus_solver.hpp"
#include "solver_test_problems.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <vector>

namespace {

using namespace occnav::solver;

void report_quantiles(benchmark::State& state, std::vector<double>& us, double iterations, double solves) {
  if (us.empty()) return;
  std::sort(us.begin(), us.end());
  state.counters["p50_us"] = us[us.size() / 2];
  state.counters["p99_us"] = us[std::min(us.size() - 1, us.size() * 99 / 100)];
  state.counters["admm_its"] = iterations / std::max(1.0, solves);
}

// Closed loop on the 3-branch, 10-circles-per-branch problem: each timed call is one warm-started
// solve after advancing the robot one control step; every 30 steps the episode restarts (the cold
// solve of the restart is not timed). Args: {parallel 0/1, ρ_kin}.
void BM_ThreeBranchWarm(benchmark::State& state) {
  SolverOptions o;
  o.parallel = state.range(0) != 0;
  ConsensusSolver solver(o);
  const double rho_kin = static_cast<double>(state.range(1));
  auto fresh = [&] {
    ProblemSpec p = testing::three_branch(10);
    p.penalties.rho_kin = rho_kin;
    return p;
  };
  ProblemSpec p = fresh();
  solver.reset();
  solver.solve(p);
  std::vector<double> us;
  us.reserve(1 << 16);
  double its = 0.0, solves = 0.0, unconverged = 0.0;
  int step = 0;
  for (auto _ : state) {
    state.PauseTiming();
    if (++step % 30 == 0) {
      p = fresh();
      solver.reset();
      solver.solve(p);
    }
    testing::advance(p, solver);
    state.ResumeTiming();
    const SolveReport& r = solver.solve(p);
    benchmark::DoNotOptimize(r.iterations);
    us.push_back(r.solve_time_s * 1e6);
    its += r.iterations;
    solves += 1.0;
    unconverged += r.converged ? 0.0 : 1.0;
  }
  report_quantiles(state, us, its, solves);
  state.counters["unconverged"] = unconverged;
}
BENCHMARK(BM_ThreeBranchWarm)->Args({1, 1})->Args({0, 1})->Args({1, 10})->Args({0, 10})->UseRealTime();

// Cold solve of the same problem (no warm start): the first plan of an episode.
void BM_ThreeBranchCold(benchmark::State& state) {
  SolverOptions o;
  o.parallel = state.range(0) != 0;
  ConsensusSolver solver(o);
  ProblemSpec p = testing::three_branch(10);
  p.penalties.rho_kin = static_cast<double>(state.range(1));
  std::vector<double> us;
  double its = 0.0, solves = 0.0;
  for (auto _ : state) {
    solver.reset();
    const SolveReport& r = solver.solve(p);
    us.push_back(r.solve_time_s * 1e6);
    its += r.iterations;
    solves += 1.0;
  }
  report_quantiles(state, us, its, solves);
}
BENCHMARK(BM_ThreeBranchCold)->Args({1, 1})->Args({1, 10})->UseRealTime();

// Arithmetic floor: one Gauss-Newton step of one branch (linearise 10 circles per stage,
// block-tridiagonal factor and solve), notes/solver-floor.md.
void BM_BranchNewtonStep(benchmark::State& state) {
  ProblemSpec p = testing::three_branch(10);
  std::array<StageVec, kMaxHorizon> x, grad, step;
  std::array<StageMat, kMaxHorizon> d, e;
  BlockTridiagonalFactor f;
  BranchDuals duals;
  duals.set_zero();
  State s = p.s0;
  for (int k = 0; k < p.horizon; ++k) {
    const Input u(1.5, 0.05);
    s = unicycle_step(s, u, p.dt);
    x[k] << u, s;
  }
  ConsensusTerm cons;
  for (auto _ : state) {
    linearize(p, 2, x.data(), duals, cons, PenaltyRule::kActiveOrDual, grad.data(), d.data(), e.data());
    factor_block_tridiagonal(d.data(), e.data(), p.horizon, 1e-6, f);
    solve_block_tridiagonal(f, grad.data(), step.data());
    benchmark::DoNotOptimize(step[0](0));
    benchmark::DoNotOptimize(lagrangian(p, 2, x.data(), duals, cons, PenaltyRule::kActiveOrDual));
  }
}
BENCHMARK(BM_BranchNewtonStep);

}  // namespace

BENCHMARK_MAIN();
