#include "occnav/report/robustness_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "occnav/core/error.hpp"
#include "occnav/planners/registry.hpp"

namespace occnav {

namespace {

const char* const kReferencePlanners[] = {"mpc-best", "tracker"};

std::string grid_text(const EpisodeRow& r) {
  const std::string g = group_key(r);
  return g == r.planner ? "" : g.substr(r.planner.size() + 1, g.size() - r.planner.size() - 2);
}

bool is_safe(const EpisodeRow& e) { return e.metric("success") > 0.5 && !(e.metric("collision") > 0.5); }

std::string count_of(std::size_t k, std::size_t n) {
  char buf[64];
  if (n == 0) return "n/a";
  std::snprintf(buf, sizeof buf, "%zu/%zu (%.0f%%)", k, n, 100.0 * static_cast<double>(k) / static_cast<double>(n));
  return buf;
}

}  // namespace

RobustnessTable build_robustness_table(const std::vector<EpisodeRow>& episodes, const TableFilter& filter) {
  RobustnessTable t;
  t.filter = filter;
  std::vector<const EpisodeRow*> kept;
  for (const auto& e : episodes) {
    if (!filter.family.empty() && e.family != filter.family) continue;
    if (!filter.scenario.empty() && e.scenario != filter.scenario) continue;
    kept.push_back(&e);
  }
  if (kept.empty()) {
    std::string what = filter.family.empty() ? "" : " of family '" + filter.family + "'";
    if (!filter.scenario.empty()) what += " on scenario '" + filter.scenario + "'";
    throw InputError("table: no episodes" + what + " in the results");
  }
  // Scenes (scenario, seed) some reference planner got through safely.
  using Scene = std::pair<std::string, std::uint64_t>;
  std::set<Scene> reference_safe;
  std::set<std::string> refs_present;
  for (const EpisodeRow* e : kept)
    for (const char* ref : kReferencePlanners)
      if (e->planner == ref && e->status == "ok") {
        refs_present.insert(ref);
        if (is_safe(*e)) reference_safe.insert({e->scenario, e->seed});
      }
  for (const char* ref : kReferencePlanners)
    if (refs_present.count(ref)) t.reference_planners.push_back(ref);

  struct Acc {
    RobustnessRow row;
    int rank = 0;
    std::int64_t first_index = 0;
    std::set<Scene> safe_scenes;
  };
  std::map<std::string, Acc> groups;
  for (const EpisodeRow* e : kept) {
    auto [it, fresh] = groups.try_emplace(group_key(*e));
    Acc& a = it->second;
    if (fresh) {
      a.row.planner = e->planner;
      a.row.variant = grid_text(*e);
      a.rank = planner_table_rank(e->planner);
      a.first_index = e->case_index;
    }
    a.first_index = std::min(a.first_index, e->case_index);
    RobustnessRow& r = a.row;
    if (e->status != "ok") {
      ++r.failed;
      continue;
    }
    ++r.episodes;
    const bool success = e->metric("success") > 0.5, stalled = e->metric("stalled") > 0.5;
    if (is_safe(*e)) {
      ++r.safe;
      a.safe_scenes.insert({e->scenario, e->seed});
    }
    if (e->metric("collision_mover") > 0.5) ++r.collision_mover;
    if (e->metric("collision_static") > 0.5) ++r.collision_static;
    if (stalled) {
      ++r.stalls;
      if (e->metric("stall_clearance") > kStallRoomClearance) ++r.stalls_with_room;
    }
    if (!success && !stalled) ++r.timeouts;
    const double fb = e->metric("fallback_count");
    if (std::isfinite(fb) && fb > 0.0) {
      r.fallback_steps += std::lround(fb);
      ++r.fallback_episodes;
    }
  }
  std::vector<Acc*> order;
  for (auto& [k, a] : groups) order.push_back(&a);
  std::stable_sort(order.begin(), order.end(), [](const Acc* x, const Acc* y) {
    return x->rank != y->rank ? x->rank < y->rank : x->first_index < y->first_index;
  });
  for (Acc* a : order) {
    a->row.reference_scenes = reference_safe.size();
    for (const Scene& s : reference_safe) a->row.reference_safe += a->safe_scenes.count(s);
    t.rows.push_back(a->row);
  }
  return t;
}

std::string format_robustness_table(const RobustnessTable& t, TableFormat format) {
  std::string refs;
  for (const auto& r : t.reference_planners) refs += (refs.empty() ? "" : " or ") + ("`" + r + "`");
  auto label = [](const RobustnessRow& r) { return "`" + r.planner + "`" + (r.variant.empty() ? "" : " (" + r.variant + ")"); };
  auto ref_cell = [&](const RobustnessRow& r) {
    return t.reference_planners.empty() ? std::string("n/a") : count_of(r.reference_safe, r.reference_scenes);
  };
  std::string out;
  switch (format) {
    case TableFormat::kMarkdown:
    case TableFormat::kLatex: {
      const bool tex = format == TableFormat::kLatex;
      const std::vector<std::string> head{"Planner", "Goal, no collision", "Safe where " + (refs.empty() ? "reference" : refs) + " is",
                                          "Collisions: movers", "Collisions: static", "Stalls", "Stalls, clearance > 1 m",
                                          "Time limit", "Fallback steps (episodes)", "Episodes"};
      auto esc = [&](std::string s) {
        if (!tex) return s;
        std::string o;
        for (char c : s) {
          if (c == '`') continue;
          if (c == '%' || c == '_' || c == '&' || c == '#') o += '\\';
          o += c;
        }
        return o;
      };
      // One table line: "  a & b \\\\" in LaTeX, "| a | b |" in Markdown.
      auto line = [&](const std::vector<std::string>& cells) {
        std::string l = tex ? "  " : "|";
        for (std::size_t i = 0; i < cells.size(); ++i)
          l += tex ? (i ? " & " : "") + esc(cells[i]) : " " + cells[i] + " |";
        return l + (tex ? " \\\\\n" : "\n");
      };
      if (tex) {
        out += "% Generated by occnav table --layout robustness (requires \\usepackage{booktabs}).\n";
        out += "\\begin{tabular}{lccccccccr}\n  \\toprule\n";
        out += line(head);
        out += "  \\midrule\n";
      } else {
        out += line(head);
        out += "|:---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
      }
      for (const auto& r : t.rows) {
        const std::vector<std::string> cells{
            label(r),
            count_of(r.safe, r.episodes),
            ref_cell(r),
            std::to_string(r.collision_mover),
            std::to_string(r.collision_static),
            std::to_string(r.stalls),
            std::to_string(r.stalls_with_room),
            std::to_string(r.timeouts),
            std::to_string(r.fallback_steps) + " (" + std::to_string(r.fallback_episodes) + ")",
            std::to_string(r.episodes) + (r.failed ? " (+" + std::to_string(r.failed) + " failed)" : "")};
        out += line(cells);
      }
      if (tex) out += "  \\bottomrule\n\\end{tabular}\n";
      else
        out += "\nCounts of episodes. \"Safe where ... is\": of the scenes a reference planner got through (goal, no "
               "collision), those this planner got through too. Collisions count episodes with at least one contact "
               "of that kind. A stall is the stall rule ending the episode; its clearance is the footprint's distance to "
               "the nearest obstacle when it fired.\n";
      break;
    }
    case TableFormat::kCsv: {
      out += "planner,variant,episodes,failed,safe,reference_scenes,reference_safe,collision_mover,collision_static,"
             "stalls,stalls_with_room,timeouts,fallback_steps,fallback_episodes\n";
      for (const auto& r : t.rows)
        out += r.planner + "," + csv_quote(r.variant) + "," + std::to_string(r.episodes) + "," + std::to_string(r.failed) +
               "," + std::to_string(r.safe) + "," + std::to_string(r.reference_scenes) + "," +
               std::to_string(r.reference_safe) + "," + std::to_string(r.collision_mover) + "," +
               std::to_string(r.collision_static) + "," + std::to_string(r.stalls) + "," +
               std::to_string(r.stalls_with_room) + "," + std::to_string(r.timeouts) + "," +
               std::to_string(r.fallback_steps) + "," + std::to_string(r.fallback_episodes) + "\n";
      break;
    }
    case TableFormat::kJson: {
      nlohmann::ordered_json j;
      j["layout"] = "robustness";
      j["family"] = t.filter.family;
      j["scenario"] = t.filter.scenario;
      j["reference_planners"] = t.reference_planners;
      j["stall_room_clearance_m"] = kStallRoomClearance;
      j["rows"] = nlohmann::ordered_json::array();
      for (const auto& r : t.rows)
        j["rows"].push_back({{"planner", r.planner},
                             {"variant", r.variant},
                             {"episodes", r.episodes},
                             {"failed", r.failed},
                             {"safe", r.safe},
                             {"reference_scenes", r.reference_scenes},
                             {"reference_safe", r.reference_safe},
                             {"collision_mover", r.collision_mover},
                             {"collision_static", r.collision_static},
                             {"stalls", r.stalls},
                             {"stalls_with_room", r.stalls_with_room},
                             {"timeouts", r.timeouts},
                             {"fallback_steps", r.fallback_steps},
                             {"fallback_episodes", r.fallback_episodes}});
      out = j.dump(2) + "\n";
      break;
    }
  }
  return out;
}

}  // namespace occnav
