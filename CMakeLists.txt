cmake_minimum_required(VERSION 3.25)
project(occnav VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(OCCNAV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OCCNAV_WITH_RENDER "Build the OSMesa renderer when OSMesa is found" ON)
option(OCCNAV_WITH_IPOPT "Build the Ipopt oracle when Ipopt is found" ON)
option(OCCNAV_BUILD_TESTS "Build tests and benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(OCCNAV_FUZZ "Build libFuzzer targets (needs clang)" OFF)

# Determinism: no fused multiply-add contraction, so results do not depend on code generation.
add_compile_options(-ffp-contract=off)
if(OCCNAV_SANITIZE)
  # -O1: the sanitizers' own recommendation; unoptimised Eigen code is ~100x slower than this.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -O1)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---- optional Python module (python/): needs pybind11 and NumPy for the Debian interpreter ----
# Found before the libraries are defined: the module links them, so they are built
# position-independent (-fPIC) when it is built. Not in the sanitizer build (an ASan-instrumented
# module does not load into an uninstrumented python3); its tests then report "skipped".
option(OCCNAV_WITH_PYTHON "Build the Python module when pybind11 and NumPy are found" ON)
set(OCCNAV_HAVE_PYTHON OFF)
set(OCCNAV_PYTHON_WHY "disabled (OCCNAV_WITH_PYTHON=OFF)")
if(OCCNAV_WITH_PYTHON AND OCCNAV_SANITIZE)
  set(OCCNAV_PYTHON_WHY "not built in the sanitizer build")
elseif(OCCNAV_WITH_PYTHON)
  # Debian's python3, which python3-numpy and pybind11-dev serve, even when another python3
  # comes first on PATH (override with -DPython3_EXECUTABLE=...).
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
  if(Python3_FOUND AND Python3_NumPy_FOUND)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
  if(pybind11_FOUND)
    set(OCCNAV_HAVE_PYTHON ON)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  else()
    set(OCCNAV_PYTHON_WHY "pybind11, python3-dev or python3-numpy not found")
  endif()
endif()
message(STATUS "occnav: Python module ${OCCNAV_HAVE_PYTHON}")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(box2d REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(pugixml REQUIRED)
find_package(PNG)
find_package(PkgConfig)

# Warnings for our own code only (PRIVATE on our targets).
add_library(occnav_warnings INTERFACE)
target_compile_options(occnav_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                       -Wno-missing-field-initializers)
# CI turns warnings into errors (scripts/test with CI=true or OCCNAV_WERROR=1): our code only,
# since occnav_warnings is linked PRIVATE into our own targets.
option(OCCNAV_WERROR "Treat warnings in occnav's own code as errors" OFF)
if(OCCNAV_WERROR)
  # -Wrestrict stays a warning: GCC 12 reports it wrongly inside libstdc++'s inlined string
  # concatenation ("o" + std::to_string(i); GCC bug 105329).
  target_compile_options(occnav_warnings INTERFACE -Werror
                         $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-error=restrict>)
endif()

# The git commit, written into a generated source on every build (cmake/write_git_commit.cmake),
# so results name the commit the binary was built from, not the one at configure time.
set(OCCNAV_COMMIT_SRC ${CMAKE_BINARY_DIR}/generated/build_commit.cpp)
set(OCCNAV_WRITE_COMMIT ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${OCCNAV_COMMIT_SRC}
    -P ${CMAKE_SOURCE_DIR}/cmake/write_git_commit.cmake)
execute_process(COMMAND ${OCCNAV_WRITE_COMMIT})
add_custom_target(occnav_git_commit COMMAND ${OCCNAV_WRITE_COMMIT} BYPRODUCTS ${OCCNAV_COMMIT_SRC} VERBATIM)

# ---- libraries, one per layer (docs/DESIGN.md §2); occnav::core bundles them ----
function(occnav_layer name)
  cmake_parse_arguments(L "" "" "DIRS;DEPS" ${ARGN})
  set(srcs)
  foreach(d ${L_DIRS})
    file(GLOB_RECURSE s CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${d}/*.cpp)
    list(APPEND srcs ${s})
  endforeach()
  if(NOT srcs)
    message(FATAL_ERROR "occnav_layer(${name}): no sources under src/${L_DIRS}")
  endif()
  add_library(${name} STATIC ${srcs})
  target_include_directories(${name} PUBLIC ${CMAKE_SOURCE_DIR}/include)
  target_link_libraries(${name} PUBLIC ${L_DEPS} PRIVATE occnav_warnings)
endfunction()

occnav_layer(occnav_base DIRS core scenario DEPS yaml-cpp)
target_sources(occnav_base PRIVATE ${OCCNAV_COMMIT_SRC})
add_dependencies(occnav_base occnav_git_commit)
target_compile_definitions(occnav_base PUBLIC
  OCCNAV_VERSION="${PROJECT_VERSION}"
  OCCNAV_BUILD_TYPE="${CMAKE_BUILD_TYPE}" OCCNAV_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
  OCCNAV_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
occnav_layer(occnav_scenegen DIRS scenegen DEPS occnav_base)
occnav_layer(occnav_sim DIRS sim DEPS occnav_base box2d::box2d)
occnav_layer(occnav_solver DIRS solver DEPS occnav_base Eigen3::Eigen TBB::tbb)
occnav_layer(occnav_planning DIRS planning DEPS occnav_base Eigen3::Eigen TBB::tbb)
occnav_layer(occnav_planners DIRS planners DEPS occnav_planning occnav_solver)
occnav_layer(occnav_episode DIRS episode DEPS occnav_sim occnav_planners nlohmann_json::nlohmann_json)
occnav_layer(occnav_sweep DIRS sweep DEPS occnav_episode occnav_scenegen SQLite::SQLite3 TBB::tbb)
occnav_layer(occnav_import DIRS import DEPS occnav_sim pugixml::pugixml)

# ---- renderer: OSMesa when present, otherwise a stub that reports "unavailable" ----
set(OCCNAV_HAVE_OSMESA OFF)
if(OCCNAV_WITH_RENDER AND PkgConfig_FOUND AND PNG_FOUND)
  pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
  if(OSMESA_FOUND)
    set(OCCNAV_HAVE_OSMESA ON)
  endif()
endif()
file(GLOB OCCNAV_RENDER_COMMON CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/render/common/*.cpp)
if(OCCNAV_HAVE_OSMESA)
  # OSMesa (and the libLLVM behind llvmpipe) lives in a module loaded on first use, so processes
  # that never render do not pay ≈ 75 ms of CPU loading it (src/render/osmesa/gl_module_abi.hpp).
  add_library(occnav_render_osmesa MODULE ${CMAKE_SOURCE_DIR}/src/render/osmesa/osmesa_renderer.cpp
              ${CMAKE_SOURCE_DIR}/src/render/common/font.cpp ${CMAKE_SOURCE_DIR}/src/render/common/font_atlas_data.cpp
              ${CMAKE_SOURCE_DIR}/src/core/error.cpp)
  target_include_directories(occnav_render_osmesa PRIVATE ${CMAKE_SOURCE_DIR}/include)
  set_target_properties(occnav_render_osmesa PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  # OSMesa alone provides the GL symbols (linking libGL first gives a blank image).
  target_link_libraries(occnav_render_osmesa PRIVATE PkgConfig::OSMESA occnav_warnings)
  target_link_options(occnav_render_osmesa PRIVATE -Wl,--no-undefined)
  set(OCCNAV_RENDER_IMPL ${CMAKE_SOURCE_DIR}/src/render/module/module_renderer.cpp)
else()
  file(GLOB OCCNAV_RENDER_IMPL CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/render/noop/*.cpp)
endif()
add_library(occnav_render STATIC ${OCCNAV_RENDER_COMMON} ${OCCNAV_RENDER_IMPL})
target_link_libraries(occnav_render PUBLIC occnav_episode PRIVATE occnav_warnings)
if(PNG_FOUND)
  target_link_libraries(occnav_render PRIVATE PNG::PNG)
endif()
if(OCCNAV_HAVE_OSMESA)
  add_dependencies(occnav_render occnav_render_osmesa)
  target_link_libraries(occnav_render PRIVATE ${CMAKE_DL_LIBS})
  target_compile_definitions(occnav_render PUBLIC OCCNAV_HAVE_OSMESA=1)
  target_compile_definitions(occnav_render PRIVATE
    OCCNAV_RENDER_MODULE_BUILT="$<TARGET_FILE:occnav_render_osmesa>")
endif()
message(STATUS "occnav: OSMesa renderer ${OCCNAV_HAVE_OSMESA}")

# The HTML report and replay viewer; its JavaScript and CSS are embedded from src/report/*.js|css.
set(OCCNAV_REPORT_ASSETS)
foreach(asset replay.js:kReplayJs report.css:kReportCss)
  string(REPLACE ":" ";" pair ${asset})
  list(GET pair 0 file)
  list(GET pair 1 symbol)
  set(out ${CMAKE_BINARY_DIR}/generated/${file}.cpp)
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_SOURCE_DIR}/src/report/${file} -DOUT=${out} -DNAME=${symbol}
            -P ${CMAKE_SOURCE_DIR}/cmake/embed_text.cmake
    DEPENDS ${CMAKE_SOURCE_DIR}/src/report/${file} ${CMAKE_SOURCE_DIR}/cmake/embed_text.cmake VERBATIM)
  list(APPEND OCCNAV_REPORT_ASSETS ${out})
endforeach()
occnav_layer(occnav_report DIRS report DEPS occnav_sweep occnav_render)
target_sources(occnav_report PRIVATE ${OCCNAV_REPORT_ASSETS})
# occnav::core bundles every layer (the CLI and the Python module link it).
add_library(occnav_core INTERFACE)
target_link_libraries(occnav_core INTERFACE occnav_report occnav_import)
add_library(occnav::core ALIAS occnav_core)

# ---- the executable ----
file(GLOB OCCNAV_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/cli/*.cpp)
add_executable(occnav ${OCCNAV_CLI_SOURCES})
target_link_libraries(occnav PRIVATE occnav_core occnav_render occnav_report CLI11::CLI11 occnav_warnings)

if(OCCNAV_HAVE_PYTHON)
  add_subdirectory(python)
endif()

if(OCCNAV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
