// The episodes of a sweep worth watching, kept with their steps: a sweep stores metrics only, so
// the failed and notable episodes (collisions, stalls, fallbacks, the worst peak lateral
// acceleration of each planner) are re-run with their steps recorded — episodes are
// deterministic, so the re-run is the same episode — and written like `occnav run` writes one:
// DIR/<case id>/{result.json, trace.csv, steps.json, scenario.yaml}, plus notable.json (why it
// was kept, and whether the re-run's metrics equal the database row's).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "occnav/sweep/results_db.hpp"
#include "occnav/sweep/suite.hpp"
#include "occnav/sweep/sweep.hpp"

namespace occnav {

struct NotableEpisode {
  std::string case_id;
  std::string planner;
  std::string group;           // group_key(): planner, or planner[grid point]
  std::string family;
  std::uint64_t seed = 0;
  std::vector<std::string> reasons;  // "collision", "failed", "stalled", "fallbacks", "worst peak_lat_acc"
  std::string dir;             // folder written ("" until recorded)
  bool metrics_match = false;  // the re-run gave the database row's metrics (timings aside)
};

// Picks, per group, up to `per_kind` episodes of each kind (failed, collision, stalled — no
// success and ended before the time limit — and fallbacks, in case order), and the episode with
// the largest peak_lat_acc. `cases` gives each episode's time limit; rows without a case are
// skipped.
std::vector<NotableEpisode> pick_notable(const std::vector<EpisodeRow>& rows, const std::vector<SweepCase>& cases,
                                         std::size_t per_kind = 2);

// Re-runs `picked` (found in `cases` by id) with steps recorded into `out_dir`/<case id>/ and
// returns them with `dir` and `metrics_match` set. `episode` runs them (empty: run_episode).
std::vector<NotableEpisode> record_notable(const std::vector<NotableEpisode>& picked, const std::vector<SweepCase>& cases,
                                           const std::vector<EpisodeRow>& rows, const std::string& out_dir,
                                           const EpisodeFunction& episode = {});

// The same for a suite's cases computed from their index (SuiteCases): a row's case is
// cases.at(row.case_index), used when its id matches (so a row of another suite is skipped).
std::vector<NotableEpisode> pick_notable(const std::vector<EpisodeRow>& rows, const SuiteCases& cases,
                                         std::size_t per_kind = 2);
std::vector<NotableEpisode> record_notable(const std::vector<NotableEpisode>& picked, const SuiteCases& cases,
                                           const std::vector<EpisodeRow>& rows, const std::string& out_dir,
                                           const EpisodeFunction& episode = {});

}  // namespace occnav
