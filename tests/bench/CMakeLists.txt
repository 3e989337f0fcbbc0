# Benchmarks (Google Benchmark): programs, not tests. Each owner adds a separate block.

# ---- render (issue 6): 1024×1024 snapshot, render + PNG, target ≤ 30 ms after the first frame ----
find_package(benchmark QUIET)
if(benchmark_FOUND AND TARGET occnav_render)
  add_executable(bench_render bench_render.cpp)
  target_link_libraries(bench_render PRIVATE occnav_render benchmark::benchmark occnav_warnings)
endif()

# ---- solver (issue 3): 3-branch N = 24 consensus solve, warm-started, target ≲ 1 ms median ----
if(benchmark_FOUND)
  add_executable(bench_solver bench_solver.cpp)
  target_link_libraries(bench_solver PRIVATE occnav_test_support benchmark::benchmark occnav_warnings)
  target_include_directories(bench_solver PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../unit/solver)  # shared test problems
endif()

# ---- Ipopt oracle (issue 7): occnav's consensus ADMM vs Ipopt on recorded CMPC problems ----
if(TARGET occnav_oracle)
  add_executable(bench_ipopt_compare ipopt_compare.cpp)
  target_link_libraries(bench_ipopt_compare PRIVATE occnav_oracle occnav_episode occnav_scenegen occnav_warnings)
endif()

# ---- planners (issue 3): plan() of every planner replaying observations recorded on scenarios/paper.yaml;
#      targets cmpc median ≤ 1 ms, p99 ≤ 5 ms ----
if(benchmark_FOUND)
  add_executable(bench_planners bench_planners.cpp)
  target_link_libraries(bench_planners PRIVATE occnav_episode benchmark::benchmark occnav_warnings)
endif()

# ---- simulation (issue: speed): the simulator's cost per control step at 50, 200 and 1000 blocks ----
if(benchmark_FOUND)
  add_executable(bench_sim bench_sim.cpp)
  target_link_libraries(bench_sim PRIVATE occnav_episode benchmark::benchmark occnav_warnings)
endif()
