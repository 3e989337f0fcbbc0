// The paper's tables from a results database. The comparison layout is Table I (Algorithm,
// Collision, Max Lat. Vel. Variance = lat_vel_range, Peak Lat. Acc., Avg. Solving Time =
// solve_ms_mean); the ablation layout is Table II (one row per consensus length T_c =
// consensus_steps · dt). Over several episodes a row shows the collision count and rate with a
// Wilson 95% interval and each metric's mean with a 95% Student-t interval; for a single
// episode, the plain values (as the paper prints them).
#pragma once

#include <string>
#include <vector>

#include "occnav/sweep/results_db.hpp"
#include "occnav/report/stats.hpp"

namespace occnav {

// kRobustness is built by build_robustness_table (robustness_table.hpp).
enum class TableLayout { kComparison, kAblation, kRobustness };
enum class TableFormat { kMarkdown, kCsv, kLatex, kJson };
TableLayout parse_table_layout(const std::string& text);  // "comparison" | "ablation" | "robustness"
TableFormat parse_table_format(const std::string& text);  // "md" | "csv" | "tex" | "json"
const char* extension(TableFormat f);                     // "md", "csv", "tex", "json"

struct TableFilter {
  std::string family;    // keep episodes of this scenario family ("" = all)
  std::string scenario;  // keep episodes of this scenario ("" = all)
};

struct TableRow {
  std::string algorithm;      // paper name with the registered name, e.g. "CMPC (`cmpc`)"
  std::string paper_name;
  std::string planner;
  std::string variant;        // grid point, "consensus_steps=8" ("" when none)
  double t_c = 0.0;           // consensus length, s (ablation)
  int consensus_steps = 0;    // (ablation)
  std::size_t episodes = 0;   // finished (ok) episodes
  std::size_t failed = 0;
  std::size_t collisions = 0;
  Interval collision;         // rate, Wilson 95%
  Interval lat_vel_range, peak_lat_acc, solve_ms_mean;  // mean, t 95%
};

struct Table {
  TableLayout layout = TableLayout::kComparison;
  std::string title;
  TableFilter filter;
  std::vector<TableRow> rows;
};

// Groups the episodes (per planner and grid point, or per consensus length) and computes the
// cells. Comparison rows follow the registry order (the paper's Table I order). InputError when
// no episode matches, or for the ablation layout when none has a consensus_steps parameter.
Table build_table(const std::vector<EpisodeRow>& episodes, TableLayout layout, const TableFilter& filter = {});
// The table as text in `format` (Markdown renders on GitHub; LaTeX uses booktabs).
std::string format_table(const Table& table, TableFormat format);

// Row order of every table: the paper's Table I order, then the other registered planners in
// registry order, then unknown names.
int planner_table_rank(const std::string& planner);
// A CSV cell: quoted (with doubled quotes) when it holds a comma, quote or newline.
std::string csv_quote(const std::string& cell);

// Group label used by tables and checks: "planner" or "planner[key=value,...]".
std::string group_key(const EpisodeRow& row);

}  // namespace occnav
