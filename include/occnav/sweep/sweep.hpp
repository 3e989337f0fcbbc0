// Running a suite's cases: in parallel on a TBB task arena of `jobs` threads (planners that use
// TBB inside run their branch tasks in the same arena, so the two levels compose), optionally one
// deterministic shard of them, resuming from the results database and committing each finished
// episode on its own. An episode that throws or exceeds its wall-clock limit is stored as failed
// with the reason; the sweep goes on.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "occnav/episode/episode.hpp"
#include "occnav/sweep/results_db.hpp"
#include "occnav/sweep/suite.hpp"

namespace occnav {

struct Shard {
  std::size_t index = 0;  // 0-based
  std::size_t count = 1;
  // "I/N" with 0 ≤ I < N ≤ 100000; InputError otherwise.
  static Shard parse(const std::string& text);
  std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
  // Case index k belongs to this shard when k mod N = I.
  bool contains(std::size_t case_index) const { return case_index % count == index; }
};

struct SweepProgress {
  std::size_t done = 0;       // episodes finished in this run (ok or failed)
  std::size_t failed = 0;
  std::size_t todo = 0;       // episodes this run set out to do
  std::size_t skipped = 0;    // already in the database
  double elapsed_s = 0.0;
  std::string last_case;      // "planner on scenario (seed n)"
};

using EpisodeFunction = std::function<EpisodeResult(const Scenario&, const EpisodeOptions&)>;

struct SweepOptions {
  int jobs = 0;                      // threads; 0: all hardware threads
  Shard shard;
  bool retry_failed = false;         // re-run cases stored as failed
  // Called after every finished episode, serialised (never concurrently); may be empty.
  std::function<void(const SweepProgress&)> on_progress;
  // The episode to run; empty: run_episode. Tests substitute fakes.
  EpisodeFunction episode;
  // Stop after starting this many episodes (tests use it to simulate an interrupted sweep).
  std::size_t max_episodes = std::numeric_limits<std::size_t>::max();
  // When set and true, no further episodes start (a signal handler sets it).
  const std::atomic<bool>* stop = nullptr;
};

struct SweepSummary {
  std::size_t cases = 0;        // in the suite
  std::size_t in_shard = 0;
  std::size_t skipped = 0;      // already finished
  std::size_t ran = 0;
  std::size_t failed = 0;
  std::size_t decoded = 0;      // cases this run computed from their index (run or skipped)
  bool interrupted = false;
  double elapsed_s = 0.0;
  std::string db_path;
};

// The manifest of this build and machine (git commit and dirty flag, build type, compiler, CPU).
nlohmann::json sweep_manifest();

// Turns one case's episode outcome into a database row (status "failed" with the reason when the
// episode's status is not ok or it ran past its wall-clock limit).
EpisodeRow make_row(const SweepCase& c, const EpisodeResult& r, double wall_s, const std::string& started_at);
EpisodeRow make_failed_row(const SweepCase& c, const std::string& reason, double wall_s, const std::string& started_at);

// Runs the cases of `suite` into the database at `db_path`, without holding them: the shard's
// case indices are walked in order (I, I + N, ...), each decoded by SuiteCases::at when its turn
// comes and skipped when the database has it, and at most 2·jobs cases exist at once, so memory
// does not grow with the suite (the finished ids read from the database aside). `identity` is
// identify_suite(cases). A case that cannot be decoded (a grid combination refused, possible only
// above kMaxResolvedSuiteCases) ends the sweep with its InputError after the episodes in flight;
// what was stored stays, and the database is closed as after an interruption.
SweepSummary run_sweep(const Suite& suite, const SuiteCases& cases, const SuiteIdentity& identity,
                       const std::string& db_path, const SweepOptions& options);
// The same over cases already expanded (expand_suite), identified by suite_hash(cases).
SweepSummary run_sweep(const Suite& suite, const std::vector<SweepCase>& cases, const std::string& db_path,
                       const SweepOptions& options);

}  // namespace occnav
