// The regression gate: compares a results database with a baseline (JSON, committed under
// baselines/) per planner group and per case, under per-metric rules stored in the baseline:
// a direction (lower or higher is better), a relative and an absolute tolerance, and whether the
// metric gates (a regression fails the check) or is only reported. Metric keys are those of
// docs/DESIGN.md §4 (EpisodeMetrics::numeric()).
//
//   {"format": "occnav-baseline/1", "suite_name": "...", "suite_hash": "...",
//    "rules": {"collision": {"direction": "lower", "rel_tol": 0, "abs_tol": 0, "gate": true}, ...},
//    "groups": {"cmpc": {"episodes": 10, "failed": 0, "collision": 0.0, "lat_vel_range": 1.9, ...}},
//    "cases": {"<case id>": {"planner": "cmpc", "scenario": "paper", "seed": 1, "collision": 0, ...}}}
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "occnav/sweep/results_db.hpp"

namespace occnav {

struct MetricRule {
  std::string key;
  bool lower_is_better = true;
  double rel_tol = 0.0;   // allowed worsening relative to |baseline|
  double abs_tol = 0.0;   // allowed worsening in the metric's unit
  bool gate = true;       // false: reported, never a regression
};

// The default rules: collision may not rise; lat_vel_range and peak_lat_acc may not grow by more
// than 10%; success may not drop; solve times, clearance and the rest are reported only.
std::vector<MetricRule> default_rules();

struct CheckLine {
  std::string scope;      // "group" or "case"
  std::string subject;    // group key, or "case id (planner on scenario, seed n)"
  std::string metric;
  double baseline = 0.0;
  double current = 0.0;
  std::string verdict;    // "ok", "regression", "improved", "reported", "missing", "new"
  std::string note;
};

struct CheckReport {
  std::vector<CheckLine> lines;
  int regressions = 0;
  std::vector<std::string> notes;  // suite mismatch and similar
};

// A baseline from a results database (rules kept from `rules`). InputError when the database
// holds no episodes or fewer than its suite's cases (a baseline of nothing passes anything).
nlohmann::json make_baseline(const ResultsDb& db, const std::vector<MetricRule>& rules);
// Reads the rules of a baseline (InputError naming the file and key on malformed content).
std::vector<MetricRule> baseline_rules(const nlohmann::json& baseline, const std::string& file);
// The whole baseline's shape: rules (at least one, one gating, every field given), suite name and
// hash, non-empty `groups` and `cases` of numbers; InputError naming the file, key and value.
void validate_baseline(const nlohmann::json& baseline, const std::string& file);
// Reads and validates a baseline file.
nlohmann::json load_baseline(const std::string& path);

// Compares `db` with `baseline`: a different suite hash, a baseline case missing from the
// results, a group missing, a case that failed, or a gated metric worse than its tolerance is a
// regression.
CheckReport check_results(const ResultsDb& db, const nlohmann::json& baseline, const std::string& baseline_file);
// A text table of the differences (regressions first; `verbose` lists every comparison).
std::string format_check(const CheckReport& report, bool verbose);
// JUnit XML: one test case per gated (scope, subject, metric), failed on a regression.
std::string check_junit(const CheckReport& report, const std::string& suite_name);

}  // namespace occnav
