// plan() of every planner on observations recorded along scenarios/paper.yaml (issue 3,
// "Benchmark"). A program, not a test (STYLE.md 14). Run:
//   build-bench/tests/bench/bench_planners --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
//
// Set-up, outside every timed loop: one episode of planner P records the Observation P is given
// before each plan() call (EpisodeOptions::on_observation). The timed loop then replays that
// sequence in order through a fresh instance of P, so warm starts and beliefs evolve as they did
// in the episode; on wrap-around the planner is reset() with the episode seed (that first,
// cold call of the next pass is timed like any other, as it is in an episode). The first pass is
// not timed (warm-up: page faults, lazily sized buffers).
//
// Counters per planner: p50_ms, p99_ms, max_ms of the plan() wall time (steady_clock around each
// call, percentiles over all timed calls), solve_p50_ms (the optimiser's own time), cpu_p50_ms and
// cpu_p99_ms (the calling thread's CPU time: the whole call's work under BM_PlanSerial, a
// load-independent figure on a busy machine; under BM_Plan it misses the TBB workers), admm_its
// (mean ADMM iterations per call), fallbacks (in one pass), calls (observations per pass).
// Targets on the build machine (issue 3): cmpc median ≤ 1 ms, p99 ≤ 5 ms; the paper reports
// 40.78 ms. BM_PlanSerial repeats the multi-branch planners with TBB limited to one thread.
// BM_Guidance times the visibility-PRM alone on cmpc's observations (its share of a
// cmpc plan()).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "occnav/core/rng.hpp"
#include "occnav/episode/episode.hpp"
#include "occnav/planning/guidance.hpp"
#include "occnav/planners/registry.hpp"
#include "occnav/scenario/loader.hpp"

#include <tbb/global_control.h>

namespace {

using namespace occnav;
using Clock = std::chrono::steady_clock;

// CPU time of the calling thread, ms: unlike wall time it excludes time the thread spent
// descheduled on a loaded machine (but also TBB workers' share of a parallel solve).
double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

const Scenario& paper_scenario() {
  static const Scenario s = load_scenario_file(std::string(OCCNAV_SOURCE_DIR) + "/scenarios/paper.yaml");
  return s;
}

struct Recording {
  std::vector<Observation> observations;
  std::uint64_t seed = 0;
};

// The observations planner `name` is given along one episode of the paper scenario (cached).
const Recording& recording(const std::string& name) {
  static std::map<std::string, Recording> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  Recording rec;
  EpisodeOptions eo;
  eo.planner = name;
  eo.on_observation = [&rec](const Observation& obs) { rec.observations.push_back(obs); };
  const EpisodeResult r = run_episode(paper_scenario(), eo);
  rec.seed = r.seed;
  return cache.emplace(name, std::move(rec)).first->second;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())));
  return v[i];
}

// threads: 0 = TBB's default (all hardware threads; branches solved in parallel), 1 = serial.
void BM_Plan(benchmark::State& state, const std::string& name, int threads) {
  std::unique_ptr<tbb::global_control> limit;
  if (threads > 0)
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, threads);
  const Recording& rec = recording(name);
  if (rec.observations.empty()) {
    state.SkipWithError("episode recorded no observations");
    return;
  }
  std::unique_ptr<Planner> planner = make_planner(name, paper_scenario());
  const std::size_t n = rec.observations.size();

  // Warm-up pass, untimed; plans are deterministic, so it also gives the fallbacks of one pass.
  double fallbacks = 0.0;
  planner->reset(rec.seed);
  for (const Observation& o : rec.observations) {
    const Plan& p = planner->plan(o);
    fallbacks += (p.telemetry.fallback || p.status == PlanStatus::kFallback) ? 1.0 : 0.0;
  }

  std::vector<double> ms, solve_ms, cpu_ms;
  ms.reserve(1 << 16);
  solve_ms.reserve(1 << 16);
  cpu_ms.reserve(1 << 16);
  double its = 0.0;
  std::size_t i = 0;
  planner->reset(rec.seed);
  for (auto _ : state) {
    if (i == n) {
      state.PauseTiming();
      planner->reset(rec.seed);
      i = 0;
      state.ResumeTiming();
    }
    const double c0 = thread_cpu_ms();
    const auto t0 = Clock::now();
    const Plan& p = planner->plan(rec.observations[i]);
    const auto t1 = Clock::now();
    const double c1 = thread_cpu_ms();
    benchmark::DoNotOptimize(p.v_cmd);
    ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    cpu_ms.push_back(c1 - c0);
    solve_ms.push_back(p.telemetry.solve_ms);
    its += p.telemetry.iterations;
    ++i;
  }
  const double calls = static_cast<double>(ms.size());
  state.counters["p50_ms"] = quantile(ms, 0.50);
  state.counters["p99_ms"] = quantile(ms, 0.99);
  state.counters["max_ms"] = quantile(ms, 1.0);
  state.counters["solve_p50_ms"] = quantile(solve_ms, 0.50);
  state.counters["cpu_p50_ms"] = quantile(cpu_ms, 0.50);
  state.counters["cpu_p99_ms"] = quantile(cpu_ms, 0.99);
  state.counters["admm_its"] = its / std::max(1.0, calls);
  state.counters["fallbacks"] = fallbacks;  // in one pass
  state.counters["calls"] = static_cast<double>(n);
}

// The visibility-PRM alone, as cmpc configures it, on cmpc's recorded observations.
void BM_Guidance(benchmark::State& state) {
  const Recording& rec = recording("cmpc");
  const ParamSet p = resolve_params("cmpc", paper_scenario());
  GuidanceParams gp;
  gp.samples = p.integer("guidance_samples");
  gp.margin = p.number("safety_margin");
  gp.horizon_time = p.integer("horizon_steps") * p.number("dt");
  GuidancePlanner g(gp);
  std::vector<double> ms;
  ms.reserve(1 << 16);
  std::size_t i = 0;
  for (auto _ : state) {
    const Observation& o = rec.observations[i];
    const auto t0 = Clock::now();
    const GuidanceResult r = g.plan(o, derive_seed(o.seed, static_cast<std::uint64_t>(o.step)));
    const auto t1 = Clock::now();
    benchmark::DoNotOptimize(r.point);
    ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    if (++i == rec.observations.size()) i = 0;
  }
  state.counters["p50_ms"] = quantile(ms, 0.50);
  state.counters["p99_ms"] = quantile(ms, 0.99);
}

const int kRegistered = [] {
  for (const char* name : {"cmpc", "cmpc0", "mpc-best", "mpc-worst", "control-tree", "tracker"})
    benchmark::RegisterBenchmark((std::string("BM_Plan/") + name).c_str(),
                                 [n = std::string(name)](benchmark::State& s) { BM_Plan(s, n, 0); })
        ->UseRealTime()
        ->Unit(benchmark::kMicrosecond);
  // The multi-branch planners with their branches solved one after another on one thread.
  for (const char* name : {"cmpc", "cmpc0", "control-tree"})
    benchmark::RegisterBenchmark((std::string("BM_PlanSerial/") + name).c_str(),
                                 [n = std::string(name)](benchmark::State& s) { BM_Plan(s, n, 1); })
        ->UseRealTime()
        ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("BM_Guidance/cmpc", BM_Guidance)->UseRealTime()->Unit(benchmark::kMicrosecond);
  return 0;
}();

}  // namespace

BENCHMARK_MAIN();
