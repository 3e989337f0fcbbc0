// Suites: a YAML file naming planners, scenarios (files and/or generated families), seeds, a
// parameter grid and per-planner fixed overrides. Its cases are the cross product
//   scenarios × planners × grid points × seeds,
// each with a stable id: a hash of the canonical text of its full resolved configuration
// (scenario content hash, planner, resolved parameters, seed). Loading is strict like scenarios:
// unknown keys, wrong types and absurd sizes are InputErrors naming file, line, key and value.
//
//   name: paper-table2
//   planners: [cmpc]
//   scenarios:
//     - file: ../paper.yaml
//     - generate: {family: crossing, count: 100, first_seed: 1, params: {length: 36, pairs: 2}}
//   seeds: [1]                          # or {from: 1, to: 10}
//   grid:
//     planner.consensus_steps: [0, 4, 8, 20]
//   planner_params:
//     cmpc0: {executed_branch: conservative}
//   wall_clock_limit: 120               # s per episode, 0 = none
#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "occnav/planning/params.hpp"
#include "occnav/scenario/scenario.hpp"
#include "occnav/scenegen/scene_family.hpp"

namespace occnav {

// Limits that keep a suite from exhausting memory or time.
inline constexpr std::size_t kMaxSuitePlanners = 64;
inline constexpr std::size_t kMaxSuiteScenarioFiles = 10000;
inline constexpr std::uint64_t kMaxGeneratedScenes = 100000;
inline constexpr std::uint64_t kMaxSuiteSeeds = 100000;
inline constexpr std::size_t kMaxGridKeys = 8;
inline constexpr std::size_t kMaxGridValues = 1000;   // per key
// expand_suite holds every case in memory (about 2 kB each, ~60 µs each to resolve and hash):
// 100000 cases stay near 200 MB and a few seconds. Sweeps do not expand (SuiteCases, run_sweep).
inline constexpr std::uint64_t kMaxSuiteCases = 100000;

struct ScenarioSource {
  enum class Kind { kFile, kGenerated };
  Kind kind = Kind::kFile;
  std::string file;                 // resolved path (kFile)
  SceneFamily generator;            // family and its parameters (kGenerated)
  std::uint64_t first_seed = 1;     // generator seeds first_seed .. first_seed + count − 1
  std::uint64_t count = 0;
  SourceLocation where;
};

struct GridAxis {
  std::string key;                  // planner parameter key (without "planner.")
  std::vector<std::string> values;  // as text, in file order
  SourceLocation where;
  std::vector<SourceLocation> value_where;  // each value's place (errors name it)
};

// One fixed parameter override of a suite's planner_params section.
struct SuiteParam {
  std::string key;
  std::string text;     // the value as text (parsed like --set)
  SourceLocation where;
};

struct Suite {
  std::string name;
  std::string file;                 // where it was loaded from ("" for an in-memory suite)
  std::vector<std::string> planners;
  std::vector<ScenarioSource> scenarios;
  std::vector<std::uint64_t> seeds{1};
  std::vector<GridAxis> grid;
  // Fixed overrides per planner name ("*": every planner that has the key), in file order.
  std::vector<std::pair<std::string, std::vector<SuiteParam>>> planner_params;
  double wall_clock_limit_s = 0.0;  // per episode, 0 = none
};

// One episode to run.
struct SweepCase {
  std::size_t index = 0;                   // position in the suite's case order
  std::string id;                          // stable hash of the resolved configuration (16 hex)
  std::string planner;
  std::shared_ptr<const Scenario> scenario;
  std::string scenario_hash;               // content hash of the scenario (16 hex)
  std::string family;                      // the family for generated ones ("crossing"), else the scenario name
  std::uint64_t seed = 1;
  std::vector<std::pair<std::string, std::string>> overrides;  // fixed + grid, KEY=VALUE text
  std::vector<std::pair<std::string, std::string>> grid_point; // the grid part only
  ParamSet params;                         // resolved planner parameters
  double wall_clock_limit_s = 0.0;
};

// A suite's cases computed from their index, without holding them: case k is the k-th of the
// order expand_suite gives (scenario sources in file order, generated seeds ascending, then
// planners, grid points with the first key slowest, then seeds), decoded from k as a mixed-radix
// number. Memory does not grow with the number of cases (the scenario files are loaded once; a
// generated scene is generated when a case needs it, the last one kept). Construction checks the
// planner names; at(k) resolves case k's parameters (InputError naming the suite file's place).
// The limit kMaxLazySuiteCases refuses absurd products (the count overflowing, or more cases
// than could ever run).
inline constexpr std::uint64_t kMaxLazySuiteCases = 1000000000000ULL;  // 10^12
class SuiteCases {
 public:
  explicit SuiteCases(const Suite& suite);
  std::uint64_t size() const { return total_; }
  SweepCase at(std::uint64_t index) const;
  // The scenario of case `index` alone (no parameters resolved): cheap for cases in index order.
  std::shared_ptr<const Scenario> scenario_at(std::uint64_t index) const;
  const Suite& suite() const { return suite_; }
  // Cases per scene (planners × grid points × seeds), and the scene number of scenario source
  // `source`'s first scene: scene k's cases are k·cases_per_scene() … (k + 1)·cases_per_scene() − 1.
  std::uint64_t cases_per_scene() const { return per_scene_; }
  std::uint64_t first_scene_of(std::size_t source) const { return source_first_[source]; }
  // The description hashed by identify_suite for suites above kMaxResolvedSuiteCases.
  std::string description_text() const;

 private:
  struct Scene {
    std::shared_ptr<const Scenario> scenario;
    std::string hash, family;
  };
  Scene scene(std::uint64_t k) const;
  const Suite& suite_;
  std::vector<Scene> files_;                  // loaded file scenarios, by source
  std::vector<std::uint64_t> source_first_;   // first scene number of each source
  std::uint64_t scenes_ = 0, per_scene_ = 0, total_ = 0;
  mutable std::uint64_t cached_k_ = ~0ULL;    // the last generated scene
  mutable Scene cached_;
};

// A suite's identity and the check of its cases before a sweep runs, without holding them.
// Up to kMaxResolvedSuiteCases cases (every suite the eager expansion ever accepted), every case is
// resolved once in order: the hash is suite_hash() of the ids (the same value as before, so
// existing databases and baselines keep matching), computed streaming, and a bad parameter
// anywhere or two cases of one configuration are an InputError before anything runs. Larger
// suites are identified by the hash of their description (SuiteCases::description_text: scene
// sources by content, planners with their defaults, seeds, grid, fixed parameters), and checked
// structurally (repeated scenes, grid values that parse to the same value, and one case for each
// scene source, planner and grid value resolved); a combination of grid values that fails only
// together (a step count above the horizon) is then found when its case runs and stored as a
// failed case with the error. `progress(done, total)` is called every 1000 resolved cases;
// returning false stops by throwing ExpansionStopped.
inline constexpr std::uint64_t kMaxResolvedSuiteCases = kMaxSuiteCases;
struct SuiteIdentity {
  std::string hash;
  bool every_case_resolved = false;  // the first regime
  std::uint64_t resolved = 0;        // cases resolved to check the suite
};
struct ExpansionStopped : std::runtime_error {
  ExpansionStopped() : std::runtime_error("suite expansion stopped") {}
};
SuiteIdentity identify_suite(const SuiteCases& cases,
                             const std::function<bool(std::uint64_t, std::uint64_t)>& progress = {});

// Loads a suite file; scenario file paths are resolved relative to the suite's folder.
Suite load_suite_file(const std::string& path);
Suite load_suite_text(const std::string& yaml_text, const std::string& file_name);

// The cases in a fixed order: scenario sources in file order (generated seeds ascending), then
// planners in suite order, then grid points (first key slowest), then seeds. Loads every
// scenario file and generates every scene; InputError on unknown planners or parameters, or when
// the product exceeds kMaxSuiteCases.
std::vector<SweepCase> expand_suite(const Suite& suite);
// The same, calling `progress(cases done, total)` every 1000 cases; when it returns false the
// expansion stops by throwing ExpansionStopped (a signal arrived).
std::vector<SweepCase> expand_suite(const Suite& suite,
                                    const std::function<bool(std::size_t, std::size_t)>& progress);

// The suite's identity: a hash of its cases' ids in order (shards of one suite share it).
std::string suite_hash(const std::vector<SweepCase>& cases);

// Canonical text of a case's configuration (what its id hashes).
std::string case_canonical_text(const SweepCase& c);

// Content hash of a scenario (of its canonical YAML form), 16 hex digits.
std::string scenario_content_hash(const Scenario& s);

// Keeps only the planners that are registered; returns the names it removed.
std::vector<std::string> drop_unregistered_planners(Suite& suite);
// Caps every generated source at `count` scenes (for quick runs).
void limit_generated(Suite& suite, std::uint64_t count);

}  // namespace occnav
