// Helpers shared by the sweep tests: temporary folders, tiny suites, a fake episode, a run of the
// built binary.
#pragma once

#include <filesystem>
#include <fstream>
#include <memory>
#include <unistd.h>
#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "occnav/core/process.hpp"
#include "occnav/scenario/loader.hpp"
#include "occnav/scenario/yaml_reader.hpp"
#include "occnav/sweep/hash.hpp"
#include "occnav/sweep/results_db.hpp"
#include "occnav/sweep/sweep.hpp"

namespace occnav::test {

// A database's episode rows without the timing columns (wall_s, started_at, finished_at,
// solve/plan times), one text per row, sorted: equal for runs that differ only in measured times.
inline std::vector<std::string> comparable_rows(const std::string& db_path) {
  std::vector<std::string> out;
  for (const auto& r : ResultsDb::open_existing(db_path).episodes()) {
    std::string s = r.case_id + "|" + std::to_string(r.case_index) + "|" + r.planner + "|" + r.scenario + "|" +
                    r.family + "|" + r.scenario_hash + "|" + std::to_string(r.seed) + "|" + r.params_json + "|" +
                    r.grid_json + "|" + r.status + "|" + r.error;
    for (const auto& [k, v] : r.metrics)
      if (!is_timing_metric(k)) s += "|" + k + "=" + std::to_string(v);
    out.push_back(s);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// A fresh folder under the system temp dir, removed by the destructor.
struct TempDir {
  std::filesystem::path path;
  TempDir() {
    static int counter = 0;
    path = std::filesystem::temp_directory_path() /
           ("occnav-sweep-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::string file(const std::string& name) const { return (path / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name) << text;
    return file(name);
  }
};

// A small suite of generated scenes for the tracker.
inline std::string tiny_suite_yaml(int scenes = 3, const std::string& seeds = "{from: 1, to: 2}") {
  return "name: tiny\n"
         "planners: [tracker]\n"
         "scenarios:\n"
         "  - generate: {count: " + std::to_string(scenes) + ", first_seed: 7, params: {length: 18, width: 6, "
         "density: 0.1, movers: 1, time_limit: 8}}\n"
         "seeds: " + seeds + "\n"
         "grid:\n"
         "  planner.lookahead: [1.0, 2.0]\n"
         "wall_clock_limit: 60\n";
}

// A deterministic fake episode: metrics from a hash of (scenario, planner, overrides, seed).
inline EpisodeResult fake_episode(const Scenario& s, const EpisodeOptions& o) {
  std::string key = s.name + "|" + o.planner + "|" + std::to_string(o.seed.value_or(0));
  for (const auto& [k, v] : o.overrides) key += "|" + k + "=" + v;
  const std::uint64_t h = content_hash(key);
  EpisodeResult r;
  r.scenario_name = s.name;
  r.planner = o.planner;
  r.seed = o.seed.value_or(0);
  r.metrics.collision = (h % 5) == 0;
  r.metrics.lat_vel_range = 1.0 + static_cast<double>(h % 1000) / 1000.0;
  r.metrics.peak_lat_acc = 2.0 + static_cast<double>((h >> 10) % 1000) / 500.0;
  r.metrics.solve_ms_mean = 0.5;
  r.metrics.success = !r.metrics.collision;
  r.metrics.steps = 80;
  return r;
}

#ifdef OCCNAV_BINARY
// The built occnav binary (OCCNAV_BINARY) started with `args`, stdin from /dev/null, stdout and
// stderr appended to `log`; the caller signals it and waits (Process::signal, wait().code()).
inline std::unique_ptr<Process> start_occnav(const std::vector<std::string>& args, const std::filesystem::path& log) {
  std::vector<std::string> argv = {OCCNAV_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  SpawnOptions o;
  o.append_to = log.string();
  return std::make_unique<Process>(argv, o);
}
#endif

}  // namespace occnav::test
