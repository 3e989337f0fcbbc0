// The simulation side of an episode as the obstacle count grows (the world's physics steps,
// perception, the clearance of every trace row, the recorder): the blind tracker drives a
// straight 1.8 m/s route through a field of static 1.5 m blocks at a fixed density (20 blocks per
// 10 m of route, 2–14 m either side of it, none on the route), so a larger count means a longer
// route, not a denser one. The tracker's plan() is a few microseconds, so the time per control
// step is the simulator's. A program, not a test. Run:
//   build/tests/bench/bench_sim --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
// Counters us_per_step and cpu_us_per_step: wall and thread-CPU time per control step (10 physics
// steps), µs; quote the CPU figure on a loaded machine. Target: the 1000-block field within 3× of
// the 50-block field.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <ctime>

#include "occnav/core/rng.hpp"
#include "occnav/episode/episode.hpp"

namespace {

using namespace occnav;

// CPU time of the calling thread, s (unlike wall time, not inflated on a loaded machine).
double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

Scenario field(int blocks) {
  Scenario s;
  s.name = "field-" + std::to_string(blocks);
  const double length = 10.0 * blocks / 20.0 + 20.0;
  s.robot.start = {{0.0, 0.0}, 0.0};
  s.robot.goal = {length, 0.0};
  s.reference_path = {{0.0, 0.0}, {length, 0.0}};
  s.sim.time_limit = 20.0;  // 200 control steps, ≈ 36 m of route
  Rng rng(7);
  for (int i = 0; i < blocks; ++i) {
    ObstacleSpec o;
    o.name = "b" + std::to_string(i);
    const double side = i % 2 == 0 ? 1.0 : -1.0;
    o.box.c = {rng.uniform(5.0, length), side * rng.uniform(2.0, 14.0)};
    o.box.size = {1.5, 1.5};
    o.box.yaw = rng.uniform(0.0, kPi);
    s.obstacles.push_back(o);
  }
  return s;
}

void BM_SimulationStep(benchmark::State& state) {
  const Scenario s = field(static_cast<int>(state.range(0)));
  EpisodeOptions opt;
  opt.planner = "tracker";
  long steps = 0;
  double seconds = 0.0, cpu_seconds = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = thread_cpu_s();
    const EpisodeResult r = run_episode(s, opt);
    cpu_seconds += thread_cpu_s() - c0;
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    steps += r.metrics.steps;
    benchmark::DoNotOptimize(r.metrics.min_clearance);
  }
  state.counters["us_per_step"] = steps > 0 ? seconds / static_cast<double>(steps) * 1e6 : 0.0;
  state.counters["cpu_us_per_step"] = steps > 0 ? cpu_seconds / static_cast<double>(steps) * 1e6 : 0.0;
}
BENCHMARK(BM_SimulationStep)->Arg(50)->Arg(200)->Arg(1000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
