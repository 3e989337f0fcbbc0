// Snapshot rendering cost: a 1024×1024 frame of the demo scene (paper Fig. 3 content), composed,
// rasterised with OSMesa (4× MSAA) and written as PNG. Target (issue 6): ≤ 30 ms a frame after
// the first one. The first frame (context creation, shader compile) is rendered before timing.
//   cmake --build build-render -j1 --target bench_render
//   build-render/tests/bench/bench_render --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <filesystem>

#include "../unit/render/demo_scene.hpp"
#include "occnav/render/renderer.hpp"

namespace {

using namespace occnav;

struct Inputs {
  Scenario scenario = test::demo_scenario();
  RecordedStep step = test::demo_step(scenario);
  std::vector<Vec2> path = test::demo_driven_path();
  std::string png = (std::filesystem::temp_directory_path() / "occnav-bench-render.png").string();
};

bool warm_up(benchmark::State& state, Renderer& r, const Inputs& in, const RenderOptions& o) {
  if (!r.available()) {
    state.SkipWithError(r.description().c_str());
    return false;
  }
  write_png(in.png, r.render({in.scenario, in.step, in.path}, o));
  return true;
}

// Compose + rasterise + PNG: what one snapshot costs.
void BM_Snapshot1024(benchmark::State& state) {
  const Inputs in;
  auto r = make_renderer();
  RenderOptions o;
  if (!warm_up(state, *r, in, o)) return;
  for (auto _ : state) write_png(in.png, r->render({in.scenario, in.step, in.path}, o));
}
BENCHMARK(BM_Snapshot1024)->Unit(benchmark::kMillisecond)->UseRealTime();

// The parts on their own.
void BM_Compose1024(benchmark::State& state) {
  const Inputs in;
  RenderOptions o;
  for (auto _ : state) benchmark::DoNotOptimize(compose_snapshot({in.scenario, in.step, in.path}, o));
}
BENCHMARK(BM_Compose1024)->Unit(benchmark::kMillisecond);

void BM_Rasterize1024(benchmark::State& state) {
  const Inputs in;
  auto r = make_renderer();
  RenderOptions o;
  if (!warm_up(state, *r, in, o)) return;
  const DrawList list = compose_snapshot({in.scenario, in.step, in.path}, o);
  for (auto _ : state) benchmark::DoNotOptimize(r->rasterize(list));
}
BENCHMARK(BM_Rasterize1024)->Unit(benchmark::kMillisecond)->UseRealTime();

// Clear, resolve and read back only: the fixed cost of a 1024×1024 frame.
void BM_RasterizeEmpty1024(benchmark::State& state) {
  const Inputs in;
  auto r = make_renderer();
  RenderOptions o;
  if (!warm_up(state, *r, in, o)) return;
  const DrawList list(1024, 1024, palette::kBackground);
  for (auto _ : state) benchmark::DoNotOptimize(r->rasterize(list));
}
BENCHMARK(BM_RasterizeEmpty1024)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Png1024(benchmark::State& state) {
  const Inputs in;
  auto r = make_renderer();
  RenderOptions o;
  if (!warm_up(state, *r, in, o)) return;
  const Image img = r->render({in.scenario, in.step, in.path}, o);
  for (auto _ : state) write_png(in.png, img);
}
BENCHMARK(BM_Png1024)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
