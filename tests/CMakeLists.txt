find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per folder under tests/unit/<layer>, linked against that layer's library,
# so each layer's tests build and run on their own: test_<layer>.
function(occnav_unit_tests layer lib)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/${layer}/*.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(test_${layer} ${srcs})
  target_link_libraries(test_${layer} PRIVATE ${lib} GTest::gtest_main GTest::gmock occnav_warnings ${ARGN})
  target_include_directories(test_${layer} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # "support/..." helpers
  target_compile_definitions(test_${layer} PRIVATE OCCNAV_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                             OCCNAV_BINARY="$<TARGET_FILE:occnav>")
  if(OCCNAV_SANITIZE)
    # The end-to-end `occnav reproduce --quick --scenes 2` runs of the cli and report tests (45
    # episodes each, 18 of them dense) took 784 s and 760 s side by side under ASan+UBSan on 2
    # cores, and longer on a shared machine: too close to the pass's 1200 s default.
    set(timeout 1200)
    if(layer STREQUAL "cli" OR layer STREQUAL "report")
      set(timeout 2700)
    endif()
    # Third-party leaks only (tests/sanitizers/lsan.supp says which and why).
    gtest_discover_tests(test_${layer} DISCOVERY_TIMEOUT 120 PROPERTIES LABELS unit TIMEOUT ${timeout} ENVIRONMENT
                         "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizers/lsan.supp:print_suppressions=0")
  else()
    gtest_discover_tests(test_${layer} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
  endif()
endfunction()

# Test and benchmark support (tests/support/): the recorded-problem text format, and the optional
# Ipopt oracle (the CMPC problem of one control step as one NLP).
add_library(occnav_test_support STATIC ${CMAKE_CURRENT_SOURCE_DIR}/support/problem_io.cpp)
target_include_directories(occnav_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(occnav_test_support PUBLIC occnav_solver PRIVATE occnav_warnings)
set(OCCNAV_HAVE_IPOPT OFF)
if(OCCNAV_WITH_IPOPT AND PkgConfig_FOUND)
  pkg_check_modules(IPOPT IMPORTED_TARGET ipopt)
  if(IPOPT_FOUND)
    set(OCCNAV_HAVE_IPOPT ON)
  endif()
endif()
message(STATUS "occnav: Ipopt oracle ${OCCNAV_HAVE_IPOPT}")
if(OCCNAV_HAVE_IPOPT)
  add_library(occnav_oracle STATIC ${CMAKE_CURRENT_SOURCE_DIR}/support/ipopt_oracle.cpp)
  target_link_libraries(occnav_oracle PUBLIC occnav_test_support PRIVATE PkgConfig::IPOPT occnav_warnings)
  target_compile_definitions(occnav_oracle PUBLIC OCCNAV_HAVE_IPOPT=1)
endif()

occnav_unit_tests(core occnav_planning)
occnav_unit_tests(scenario occnav_base)
occnav_unit_tests(sim occnav_sim)
occnav_unit_tests(planning occnav_planners)
occnav_unit_tests(solver occnav_test_support)
occnav_unit_tests(planners occnav_planners)
occnav_unit_tests(episode occnav_episode occnav_scenegen)  # the escape test runs a generated dense scene
occnav_unit_tests(scenegen occnav_scenegen)
occnav_unit_tests(sweep occnav_sweep occnav_report)  # the run tests read their databases back through report/table and check
occnav_unit_tests(render occnav_render)
occnav_unit_tests(cli occnav_episode)
occnav_unit_tests(report occnav_report)
occnav_unit_tests(import occnav_import occnav_episode)

# CLI tests drive the built binary.
if(TARGET test_cli)
  add_dependencies(test_cli occnav)
  if(OCCNAV_HAVE_OSMESA)  # the render-module tests need to know whether the build has one
    target_compile_definitions(test_cli PRIVATE OCCNAV_HAVE_OSMESA=1)
  endif()
endif()
if(TARGET test_report)
  add_dependencies(test_report occnav)  # the browser tests write their pages with the binary
endif()

# Benchmarks are programs, not tests (tests/bench/).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt AND OCCNAV_FUZZ)
  add_subdirectory(fuzz)
endif()
# Further test programs (integration, regression gate) register here.
file(GLOB extra_cmake CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/*.cmake)
foreach(f ${extra_cmake})
  include(${f})
endforeach()
if(TARGET occnav_oracle)
  occnav_unit_tests(oracle occnav_oracle)
endif()
