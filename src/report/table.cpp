#include "occnav/report/table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "occnav/core/error.hpp"
#include "occnav/core/format.hpp"
#include "occnav/planners/presets.hpp"
#include "occnav/planners/registry.hpp"

namespace occnav {

namespace {

std::string f2(double v) { return format_fixed(v, 2, NonFinite::na); }
std::string g6(double v) { return format_general(v, 6, NonFinite::empty); }
std::string pct(double v) { return format_percent(v, 0); }

std::string paper_name_of(const std::string& planner) {
  const PlannerInfo* info = lookup_planner(planner);
  return info == nullptr || info->paper_name.empty() ? planner : info->paper_name;
}

// Variant text "k=v,k2=v2" from the grid JSON.
std::string variant_text(const std::string& grid_json) {
  if (grid_json.empty()) return "";
  const auto j = nlohmann::ordered_json::parse(grid_json, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return "";
  std::string s;
  for (const auto& [k, v] : j.items()) s += (s.empty() ? "" : ",") + k + "=" + (v.is_string() ? v.get<std::string>() : v.dump());
  return s;
}

// The stored parameters a table reads (the set that ran), parsed once per episode row.
struct StoredParams {
  bool has_steps = false, has_dt = false;
  double consensus_steps = 0.0, dt = 0.25;
};
StoredParams stored_params(const EpisodeRow& r) {
  StoredParams p;
  const auto j = nlohmann::json::parse(r.params_json, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return p;
  if (const auto it = j.find("consensus_steps"); it != j.end() && it->is_number())
    p.has_steps = true, p.consensus_steps = it->get<double>();
  if (const auto it = j.find("dt"); it != j.end() && it->is_number()) p.has_dt = true, p.dt = it->get<double>();
  return p;
}

// Cell texts for the human formats.
std::string collision_cell(const TableRow& r) {
  if (r.episodes == 0) return "n/a";
  if (r.episodes == 1) return r.collisions ? "YES" : "NO";
  return std::to_string(r.collisions) + "/" + std::to_string(r.episodes) + " (" + pct(r.collision.estimate) + ", CI " +
         pct(r.collision.lo) + "–" + pct(r.collision.hi) + ")";
}
std::string metric_cell(const Interval& iv, const std::string& pm) {
  if (iv.n == 0) return "n/a";
  if (iv.n == 1) return f2(iv.estimate);
  return f2(iv.estimate) + pm + f2(0.5 * (iv.hi - iv.lo));
}
std::string episodes_cell(const TableRow& r) {
  return std::to_string(r.episodes) + (r.failed ? " (+" + std::to_string(r.failed) + " failed)" : "");
}

std::string latex_escape(const std::string& s) {
  std::string o;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '`') {  // `name` → \texttt{name}
      const auto end = s.find('`', i + 1);
      if (end != std::string::npos) {
        o += "\\texttt{" + latex_escape(s.substr(i + 1, end - i - 1)) + "}";
        i = end;
        continue;
      }
    }
    switch (c) {
      case '_': o += "\\_"; break;
      case '&': o += "\\&"; break;
      case '%': o += "\\%"; break;
      case '#': o += "\\#"; break;
      case '$': o += "\\$"; break;
      case '{': o += "\\{"; break;
      case '}': o += "\\}"; break;
      default: o += c;
    }
  }
  // The en dash and ± in cells.
  std::string r;
  for (std::size_t i = 0; i < o.size(); ++i) {
    if (o.compare(i, 3, "–") == 0) { r += "--"; i += 2; }
    else if (o.compare(i, 2, "±") == 0) { r += "$\\pm$"; i += 1; }
    else r += o[i];
  }
  return r;
}

nlohmann::ordered_json interval_json(const Interval& iv) {
  nlohmann::ordered_json j;
  j["n"] = iv.n;
  j["mean"] = iv.n ? nlohmann::ordered_json(iv.estimate) : nlohmann::ordered_json(nullptr);
  if (iv.n > 1) j["ci95"] = {iv.lo, iv.hi};
  return j;
}

}  // namespace

int planner_table_rank(const std::string& name) {
  // PLANNER@PRESET sits with its planner.
  const std::string planner = name.substr(0, name.find(kPresetSeparator));
  static const char* const kPaperOrder[] = {"control-tree", "mpc-best", "mpc-worst", "cmpc0", "cmpc"};
  for (int i = 0; i < 5; ++i)
    if (planner == kPaperOrder[i]) return i;
  const auto& reg = planner_registry();
  for (std::size_t i = 0; i < reg.size(); ++i)
    if (reg[i].name == planner) return 5 + static_cast<int>(i);
  return 5 + static_cast<int>(reg.size());
}

std::string csv_quote(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

TableLayout parse_table_layout(const std::string& t) {
  if (t == "comparison") return TableLayout::kComparison;
  if (t == "ablation") return TableLayout::kAblation;
  if (t == "robustness") return TableLayout::kRobustness;
  throw InputError("--layout: '" + t + "' is not one of comparison, ablation, robustness");
}

TableFormat parse_table_format(const std::string& t) {
  if (t == "md" || t == "markdown") return TableFormat::kMarkdown;
  if (t == "csv") return TableFormat::kCsv;
  if (t == "tex" || t == "latex") return TableFormat::kLatex;
  if (t == "json") return TableFormat::kJson;
  throw InputError("--format: '" + t + "' is not one of md, csv, tex, json");
}

const char* extension(TableFormat f) {
  switch (f) {
    case TableFormat::kMarkdown: return "md";
    case TableFormat::kCsv: return "csv";
    case TableFormat::kLatex: return "tex";
    case TableFormat::kJson: return "json";
  }
  return "txt";
}

std::string group_key(const EpisodeRow& row) {
  const std::string v = variant_text(row.grid_json);
  return v.empty() ? row.planner : row.planner + "[" + v + "]";
}

Table build_table(const std::vector<EpisodeRow>& episodes, TableLayout layout, const TableFilter& filter) {
  if (layout == TableLayout::kRobustness)
    throw InputError("table: the robustness layout has its own columns (build_robustness_table)");
  Table table;
  table.layout = layout;
  table.filter = filter;
  table.title = layout == TableLayout::kComparison ? "Quantitative results comparison among different approaches"
                                                   : "Ablation study among different consensus segment lengths";
  struct Acc {
    TableRow row;
    int rank = 0;
    std::int64_t first_index = 0;  // smallest case index: grid points keep their suite order
    std::vector<double> lvr, pla, sol;
  };
  std::map<std::string, Acc> groups;
  bool any = false, any_consensus = false;
  for (const auto& e : episodes) {
    if (!filter.family.empty() && e.family != filter.family) continue;
    if (!filter.scenario.empty() && e.scenario != filter.scenario) continue;
    any = true;
    std::string key;
    TableRow proto;
    proto.planner = e.planner;
    proto.paper_name = paper_name_of(e.planner);
    int rank = planner_table_rank(e.planner);
    if (layout == TableLayout::kComparison) {
      proto.variant = variant_text(e.grid_json);
      key = std::to_string(1000 + rank) + "|" + e.planner + "|" + proto.variant;
      proto.algorithm = proto.paper_name + " (`" + e.planner + "`" + (proto.variant.empty() ? "" : ", " + proto.variant) + ")";
    } else {
      const StoredParams p = stored_params(e);  // one parse of the row's stored set
      if (!p.has_steps) continue;
      any_consensus = true;
      const double steps = p.consensus_steps, dt = p.dt;
      proto.consensus_steps = static_cast<int>(std::lround(steps));
      proto.t_c = steps * dt;
      char buf[64];
      std::snprintf(buf, sizeof buf, "%012.4f", proto.t_c);
      key = std::string(buf) + "|" + e.planner;
      char label[96];
      std::snprintf(label, sizeof label, "%g", proto.t_c);
      proto.algorithm = label;
      proto.variant = "consensus_steps=" + std::to_string(proto.consensus_steps);
    }
    auto [it, inserted] = groups.try_emplace(key);
    Acc& acc = it->second;
    if (inserted) {
      acc.row = proto;
      acc.rank = rank;
      acc.first_index = e.case_index;
    }
    acc.first_index = std::min(acc.first_index, e.case_index);
    if (e.status != "ok") {
      ++acc.row.failed;
      continue;
    }
    ++acc.row.episodes;
    if (e.metric("collision") > 0.5) ++acc.row.collisions;
    auto push = [](std::vector<double>& v, double x) {
      if (std::isfinite(x)) v.push_back(x);
    };
    push(acc.lvr, e.metric("lat_vel_range"));
    push(acc.pla, e.metric("peak_lat_acc"));
    push(acc.sol, e.metric("solve_ms_mean"));
  }
  if (!any) {
    std::string what = filter.family.empty() ? "" : " of family '" + filter.family + "'";
    if (!filter.scenario.empty()) what += " on scenario '" + filter.scenario + "'";
    throw InputError("table: no episodes" + what + " in the results");
  }
  if (layout == TableLayout::kAblation && !any_consensus)
    throw InputError("table: the ablation layout needs episodes of a planner with a consensus_steps parameter");
  // Ablation rows of more than one planner name the planner too.
  std::set<std::string> planners;
  for (const auto& [k, acc] : groups) planners.insert(acc.row.planner);
  std::vector<Acc*> order;
  for (auto& [k, acc] : groups) order.push_back(&acc);
  if (layout == TableLayout::kComparison)
    std::stable_sort(order.begin(), order.end(), [](const Acc* a, const Acc* b) {
      return a->rank != b->rank ? a->rank < b->rank : a->first_index < b->first_index;
    });
  for (Acc* acc_ptr : order) {
    Acc& acc = *acc_ptr;
    TableRow& r = acc.row;
    r.collision = wilson_interval(r.collisions, r.episodes);
    r.lat_vel_range = mean_interval(acc.lvr);
    r.peak_lat_acc = mean_interval(acc.pla);
    r.solve_ms_mean = mean_interval(acc.sol);
    if (layout == TableLayout::kAblation && planners.size() > 1) r.algorithm += " (`" + r.planner + "`)";
    table.rows.push_back(r);
  }
  return table;
}

std::string format_table(const Table& t, TableFormat format) {
  const bool cmp = t.layout == TableLayout::kComparison;
  const std::string first = cmp ? "Algorithm" : "Consensus Segment Length T_c (s)";
  bool multi = false;
  for (const auto& r : t.rows) multi = multi || r.episodes > 1;
  std::string out;
  switch (format) {
    case TableFormat::kMarkdown: {
      out += "| " + first + " | Collision | Max Lat. Vel. Variance (m/s) | Peak Lat. Acc. (m/s²) | Avg. Solving Time (ms) | Episodes |\n";
      out += cmp ? "|:---|:---:|---:|---:|---:|---:|\n" : "|---:|:---:|---:|---:|---:|---:|\n";
      for (const auto& r : t.rows) {
        std::string label = r.algorithm;
        for (std::size_t p; (p = label.find('|')) != std::string::npos;) label.replace(p, 1, "\\|");
        out += "| " + label + " | " + collision_cell(r) + " | " + metric_cell(r.lat_vel_range, " ± ") + " | " +
               metric_cell(r.peak_lat_acc, " ± ") + " | " + metric_cell(r.solve_ms_mean, " ± ") + " | " +
               episodes_cell(r) + " |\n";
      }
      if (multi)
        out += "\nMeans ± half-width of the 95% Student-t interval over the episodes; collisions as episodes with a "
               "collision / episodes (rate, Wilson 95% interval).\n";
      break;
    }
    case TableFormat::kCsv: {
      out += cmp ? "algorithm" : "t_c_s";
      out += ",planner,variant,episodes,failed,collisions,collision_rate,collision_ci_lo,collision_ci_hi";
      for (const char* m : {"lat_vel_range", "peak_lat_acc", "solve_ms_mean"})
        out += std::string(",") + m + "_mean," + m + "_ci_lo," + m + "_ci_hi";
      out += "\n";
      for (const auto& r : t.rows) {
        out += csv_quote(cmp ? r.algorithm : g6(r.t_c)) + "," + r.planner + "," + csv_quote(r.variant) + "," +
               std::to_string(r.episodes) + "," + std::to_string(r.failed) + "," + std::to_string(r.collisions) + "," +
               g6(r.collision.estimate) + "," + g6(r.collision.lo) + "," + g6(r.collision.hi);
        for (const Interval* iv : {&r.lat_vel_range, &r.peak_lat_acc, &r.solve_ms_mean})
          out += "," + (iv->n ? g6(iv->estimate) : "") + "," + (iv->n ? g6(iv->lo) : "") + "," + (iv->n ? g6(iv->hi) : "");
        out += "\n";
      }
      break;
    }
    case TableFormat::kLatex: {
      out += "% Generated by occnav table (requires \\usepackage{booktabs}).\n";
      out += "\\begin{table}[t]\n  \\centering\n  \\caption{" + latex_escape(t.title) + "}\n";
      out += "  \\begin{tabular}{" + std::string(cmp ? "l" : "r") + "ccccr}\n    \\toprule\n";
      out += "    " + std::string(cmp ? "Algorithm" : "$T_c$ (s)") +
             " & Collision & Max Lat. Vel. Variance (m/s) & Peak Lat. Acc. (m/s$^2$) & Avg. Solving Time (ms) & "
             "Episodes \\\\\n    \\midrule\n";
      for (const auto& r : t.rows)
        out += "    " + latex_escape(r.algorithm) + " & " + latex_escape(collision_cell(r)) + " & " +
               latex_escape(metric_cell(r.lat_vel_range, " ± ")) + " & " + latex_escape(metric_cell(r.peak_lat_acc, " ± ")) +
               " & " + latex_escape(metric_cell(r.solve_ms_mean, " ± ")) + " & " + latex_escape(episodes_cell(r)) +
               " \\\\\n";
      out += "    \\bottomrule\n  \\end{tabular}\n";
      if (multi)
        out += "  \\par\\smallskip\\footnotesize Means $\\pm$ half-width of the 95\\% Student-t interval; collisions "
               "as count/episodes (rate, Wilson 95\\% interval).\n";
      out += "\\end{table}\n";
      break;
    }
    case TableFormat::kJson: {
      nlohmann::ordered_json j;
      j["layout"] = cmp ? "comparison" : "ablation";
      j["title"] = t.title;
      j["family"] = t.filter.family;
      j["scenario"] = t.filter.scenario;
      j["rows"] = nlohmann::ordered_json::array();
      for (const auto& r : t.rows) {
        nlohmann::ordered_json row;
        row["algorithm"] = r.algorithm;
        row["paper_name"] = r.paper_name;
        row["planner"] = r.planner;
        row["variant"] = r.variant;
        if (!cmp) {
          row["t_c_s"] = r.t_c;
          row["consensus_steps"] = r.consensus_steps;
        }
        row["episodes"] = r.episodes;
        row["failed"] = r.failed;
        row["collision"] = {{"count", r.collisions}, {"rate", r.collision.estimate}, {"wilson95", {r.collision.lo, r.collision.hi}}};
        row["lat_vel_range"] = interval_json(r.lat_vel_range);
        row["peak_lat_acc"] = interval_json(r.peak_lat_acc);
        row["solve_ms_mean"] = interval_json(r.solve_ms_mean);
        j["rows"].push_back(row);
      }
      out = j.dump(2) + "\n";
      break;
    }
  }
  return out;
}

}  // namespace occnav
