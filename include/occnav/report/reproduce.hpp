// `occnav reproduce`: runs the paper's two suites (scenarios/suites/paper-table1.yaml and
// paper-table2.yaml) on the paper's scenario and on generated scenes, writes the tables in every
// format and REPORT.md (our tables beside the paper's, one sentence per claim of the paper saying
// whether our run supports it, every number computed from the results).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "occnav/report/notable.hpp"
#include "occnav/sweep/sweep.hpp"
#include "occnav/report/table.hpp"

namespace occnav {

struct ReproduceOptions {
  bool quick = false;              // 10 generated scenes instead of 100
  std::uint64_t scenes = 0;        // generated scenes per suite source when > 0 (overrides quick)
  std::string out_dir = "results";
  std::string suites_dir;          // "" : scenarios/suites here, else in the source tree
  int jobs = 0;
  bool force = false;              // write into a non-empty folder that reproduce did not make
  bool resume = false;             // keep earlier results databases (default: start afresh)
  std::function<void(const std::string&)> log;            // progress messages; may be empty
  std::function<void(const SweepProgress&)> on_progress;  // per-episode progress; may be empty
  EpisodeFunction episode;         // empty: run_episode (tests substitute fakes)
  // Notable episodes per suite kept with their steps (notable.hpp) into OUT/episodes/: up to
  // this many of each kind per planner (each steps.json is ~1.5 MB: they are most of results/).
  std::size_t notable_per_kind = 1;  // 0: none
};

struct ReproduceResult {
  std::string report_path;
  std::vector<std::string> missing_planners;
  std::vector<std::string> written;  // every file written
  std::vector<NotableEpisode> notable;  // kept with their steps, in OUT/episodes/<case id>/
  std::string summary_text;          // both tables (Markdown) for the terminal
  std::size_t episodes = 0, failed = 0;
  double elapsed_s = 0.0;
};

ReproduceResult reproduce(const ReproduceOptions& options);

// The paper's claims checked against our tables (exposed for tests): each returns one sentence.
// With `episodes` (the Table I episodes of the same scenes), a reduction claim is judged by the
// paired, scene-by-scene difference (mean and 95% Student-t interval); without, by whether the
// two rows' 95% intervals overlap.
struct PaperClaims {
  std::vector<std::string> sentences;
};
PaperClaims evaluate_claims(const Table* table1, const Table* table2, const std::string& scope,
                            const std::vector<EpisodeRow>* episodes = nullptr);

}  // namespace occnav
