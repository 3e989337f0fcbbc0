// The sweep results database (SQLite, WAL mode). One row per finished episode in `episodes`
// (case id, planner, scenario, seed, resolved parameters as JSON, every metric of
// EpisodeMetrics::numeric() as its own column, status, error reason, timings); one row per sweep
// invocation in `experiment` (the manifest: git commit and dirty flag, build type, compiler, CPU,
// suite hash, start and end time); and `meta` (format, suite name and hash, case count).
// Every finished episode is committed in its own transaction, so a killed sweep loses only the
// episodes in flight, and a re-run skips the cases already present.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

struct sqlite3;

namespace occnav {

std::size_t merge_databases(const std::string& out, const std::vector<std::string>& inputs, bool force);

struct EpisodeRow {
  std::string case_id;
  std::int64_t case_index = 0;
  std::string planner;
  std::string scenario;        // scenario name
  std::string family;          // generated family ("crossing", "corridor") or the scenario name
  std::string scenario_hash;
  std::uint64_t seed = 0;
  std::string params_json;     // resolved planner parameters, {"key": value, ...} in declaration order
  std::string grid_json;       // the grid point, {"key": "value", ...}
  std::string status = "ok";   // "ok" or "failed"
  std::string error;           // reason when failed
  double wall_s = 0.0;         // wall time of the episode, s
  std::string started_at, finished_at;  // ISO 8601 UTC
  std::vector<std::pair<std::string, double>> metrics;  // EpisodeMetrics::numeric() order

  // Metric by key; NaN when absent.
  double metric(const std::string& key) const;
};

// Metric columns that hold measured times (excluded when comparing runs for equality).
bool is_timing_metric(const std::string& key);

class ResultsDb {
 public:
  // Opens `path` for a sweep of the suite `suite_hash`, creating it when absent. Throws
  // InputError when it exists but belongs to another suite (or is not an occnav database).
  static ResultsDb open_for_suite(const std::string& path, const std::string& suite_name,
                                  const std::string& suite_hash, std::size_t case_count);
  // Opens an existing database to read, read-only (InputError naming the file when missing,
// empty, not SQLite, not occnav's, truncated or damaged).
  static ResultsDb open_existing(const std::string& path);

  ResultsDb(ResultsDb&&) noexcept;
  ResultsDb& operator=(ResultsDb&&) noexcept;
  ~ResultsDb();

  const std::string& path() const { return path_; }
  std::string suite_name() const;
  std::string suite_hash() const;
  std::size_t case_count() const;

  // Case ids already stored; with `include_failed` false, failed ones are left out (re-run).
  std::set<std::string> finished_case_ids(bool include_failed = true) const;
  // How many of them have a case index k with k mod count = index (a shard's finished cases).
  std::size_t finished_in_shard(std::size_t count, std::size_t index, bool include_failed = true) const;
  // Stores one episode in its own transaction (replacing an earlier row of the same case).
  // Thread-safe.
  void insert(const EpisodeRow& row);
  // Adds an experiment row for this invocation; returns its id. `manifest` is stored whole too.
  std::int64_t begin_experiment(const nlohmann::json& manifest);
  void end_experiment(std::int64_t id, const std::string& end_time, const nlohmann::json& summary);

  // Every episode, ordered by case index.
  std::vector<EpisodeRow> episodes() const;
  // Every experiment row as JSON objects.
  nlohmann::json experiments() const;
  // The metric columns, in table order.
  std::vector<std::string> metric_columns() const;
  // Leaves WAL mode (checkpoints, removes the -wal and -shm files): called when a sweep ends.
  void finish_writing();

 private:
  friend std::size_t merge_databases(const std::string&, const std::vector<std::string>&, bool);
  ResultsDb(sqlite3* db, std::string path);
  std::string meta(const std::string& key) const;
  sqlite3* db_ = nullptr;
  std::string path_;
  std::unique_ptr<std::mutex> mutex_;
};

// The exclusive right to sweep into one database: an flock on "<db>.lock" holding who has it
// (pid, host, start time). A second holder gets an InputError naming the first. Released (and
// the lock file removed) on destruction; a killed holder releases it with its process.
class DatabaseLock {
 public:
  explicit DatabaseLock(const std::string& db_path);
  ~DatabaseLock();
  DatabaseLock(const DatabaseLock&) = delete;
  DatabaseLock& operator=(const DatabaseLock&) = delete;

 private:
  std::string path_;
  int fd_ = -1;
};

// Merges shard databases into `out` (created; InputError when it exists unless `force`, and
// then built aside and renamed over it last). Refuses inputs of different suites; warns on
// stderr when the merged database holds fewer cases than the suite has. Returns the number of
// episodes in the merged database.
std::size_t merge_databases(const std::string& out, const std::vector<std::string>& inputs, bool force);

// Current time as ISO 8601 UTC ("2025-01-31T12:34:56Z").
std::string utc_now();

}  // namespace occnav
