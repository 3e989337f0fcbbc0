# Benchmarks (Google Benchmark): programs, not tests. Each owner adds a separate block.

# ---- render (issue 6): 1024×1024 snapshot, render + PNG, target ≤ 30 ms after the first frame ----
find_package(benchmark QUIET)
if(benchmark_FOUND AND TARGET occnav_render)
  add_executable(bench_render bench_render.cpp)
  target_link_libraries(bench_render PRIVATE occnav_render benchmark::benchmark occnav_warnings)
endif()
