#include "occnav/report/report_summary.hpp"

#include <algorithm>
#include <set>

#include "occnav/core/format.hpp"
#include "occnav/scenegen/scene_family.hpp"

namespace occnav {

namespace {

// "`planner`" and, for a grid point, its values: how the summary lines name a planner variant.
std::string variant_label(const EpisodeRow& r) {
  return "`" + r.planner + "`" + (r.grid_json.size() > 2 ? " " + r.grid_json : "");
}

}  // namespace

const std::vector<PaperRow>& paper_rows(TableLayout layout) {
  // Quoted from the paper's Tables I and II.
  static const std::vector<PaperRow> t1 = {
      {"Control-Tree", "control-tree", "YES", 3.34, 7.34, 45.03},
      {"Single hypothesis MPC without risk region", "mpc-best", "YES", 2.27, 3.67, 19.84},
      {"Single hypothesis MPC with risk region", "mpc-worst", "NO", 3.04, 7.56, 21.15},
      {"CMPC-0", "cmpc0", "NO", 2.55, 7.01, 38.01},
      {"CMPC", "cmpc", "NO", 1.88, 3.65, 40.78}};
  static const std::vector<PaperRow> t2 = {{"0", "", "", 2.55, 7.01, 38.01},
                                           {"1", "", "", 2.34, 4.74, 39.32},
                                           {"2", "", "", 1.88, 3.65, 40.78},
                                           {"5", "", "", 2.22, 5.28, 47.18}};
  return layout == TableLayout::kComparison ? t1 : t2;
}

std::string paper_table_md(TableLayout layout) {
  const bool t1 = layout == TableLayout::kComparison;
  std::string s = t1 ? "| Algorithm | Collision | Max Lat. Vel. Variance (m/s) | Peak Lat. Acc. (m/s²) | Avg. Solving Time (ms) |\n"
                       "|:---|:---:|---:|---:|---:|\n"
                     : "| Consensus Segment Length T_c (s) | Max Lat. Vel. Variance (m/s) | Peak Lat. Acc. (m/s²) | Avg. Solving Time (ms) |\n"
                       "|---:|---:|---:|---:|\n";
  for (const PaperRow& r : paper_rows(layout)) {
    const bool best = t1 && r.planner == "cmpc";  // the paper prints its method in bold
    const auto cell = [&](const std::string& text) { return best ? "**" + text + "**" : text; };
    std::string line = "| " + cell(r.algorithm) + " | ";
    if (t1) line += cell(r.collision) + " | ";
    line += cell(format_fixed(r.lat_vel_range, 2)) + " | ";
    line += cell(format_fixed(r.peak_lat_acc, 2)) + " | ";
    line += cell(format_fixed(r.solve_ms, 2)) + " |\n";
    s += line;
  }
  return s;
}

std::string family_scope(const std::string& family, std::size_t scenes) {
  const auto& generated = SceneFamily::names();
  return std::find(generated.begin(), generated.end(), family) != generated.end()
             ? std::to_string(scenes) + " generated `" + family + "` scenes"
             : "the scenario `" + family + "`";
}

std::vector<ReportSection> summarize_part(const std::string& part, TableLayout layout, const std::vector<EpisodeRow>& rows) {
  std::vector<std::string> families;
  for (const auto& r : rows)
    if (std::find(families.begin(), families.end(), r.family) == families.end()) families.push_back(r.family);
  std::vector<ReportSection> out;
  for (const auto& fam : families) {
    ReportSection sec;
    sec.part = part;
    sec.layout = layout;
    sec.family = fam;
    std::set<std::string> seen;
    for (const auto& r : rows)
      if (r.family == fam) {
        if (seen.insert(r.scenario_hash).second) ++sec.scenes;
        sec.rows.push_back(r);
      }
    sec.scope = family_scope(fam, sec.scenes);
    TableFilter filter;
    filter.family = fam;
    sec.table = build_table(rows, layout, filter);
    // How many episodes reached the goal: a planner that never collides because it stalls
    // (the deadlock stop, or the time limit) shows here, not in the collision column.
    std::vector<std::pair<std::string, std::pair<int, int>>> reached;
    for (const auto& r : sec.rows) {
      if (r.status != "ok") continue;
      const std::string key = variant_label(r);
      auto it = std::find_if(reached.begin(), reached.end(), [&](const auto& e) { return e.first == key; });
      if (it == reached.end()) it = reached.insert(reached.end(), {key, {0, 0}});
      it->second.first += r.metric("goal_reached") > 0.5 ? 1 : 0;
      ++it->second.second;
    }
    sec.encounters = encounter_line(sec.rows);
    sec.collision_causes = collision_cause_line(sec.rows);
    std::string line = "Goal reached (episodes): ";
    for (std::size_t i = 0; i < reached.size(); ++i)
      line += (i ? ", " : "") + reached[i].first + " " + std::to_string(reached[i].second.first) + "/" +
              std::to_string(reached[i].second.second);
    sec.goal_reached = line + ".";
    out.push_back(std::move(sec));
  }
  return out;
}

std::string encounter_line(const std::vector<EpisodeRow>& rows) {
  struct Acc {
    std::string key;
    double movers = 0, met = 0, seen_sum = 0, start_sum = 0;
    int seen_n = 0, start_n = 0;
  };
  std::vector<Acc> acc;
  for (const auto& r : rows) {
    if (r.status != "ok") continue;
    const double movers = r.metric("movers");
    if (!(movers > 0.0)) continue;
    const std::string key = variant_label(r);
    auto it = std::find_if(acc.begin(), acc.end(), [&](const Acc& a) { return a.key == key; });
    if (it == acc.end()) it = acc.insert(acc.end(), Acc{key});
    it->movers += movers;
    it->met += r.metric("movers_met");
    const double seen = r.metric("seen_distance_mean"), start = r.metric("start_distance_mean");
    if (seen >= 0.0) it->seen_sum += seen, ++it->seen_n;
    if (start >= 0.0) it->start_sum += start, ++it->start_n;
  }
  if (acc.empty()) return "";
  std::string line = "Hidden movers met (started while still ahead of the robot, of all movers; mean distance "
                     "from the footprint when first seen / when started): ";
  for (std::size_t i = 0; i < acc.size(); ++i) {
    const Acc& a = acc[i];
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s %.0f/%.0f (%.0f%%", a.key.c_str(), a.met, a.movers, 100.0 * a.met / a.movers);
    std::string cell = buf;
    if (a.seen_n > 0) std::snprintf(buf, sizeof buf, "; seen at %.1f m", a.seen_sum / a.seen_n), cell += buf;
    if (a.start_n > 0) std::snprintf(buf, sizeof buf, "; started at %.1f m", a.start_sum / a.start_n), cell += buf;
    line += (i ? ", " : "") + cell + ")";
  }
  return line + ".";
}

std::string collision_cause_line(const std::vector<EpisodeRow>& rows) {
  struct Acc {
    std::string key;
    int collided = 0, mover = 0, fixed = 0, failed_solve = 0;
  };
  std::vector<Acc> acc;
  for (const auto& r : rows) {
    if (r.status != "ok" || !(r.metric("collision") > 0.5)) continue;
    const std::string key = variant_label(r);
    auto it = std::find_if(acc.begin(), acc.end(), [&](const Acc& a) { return a.key == key; });
    if (it == acc.end()) it = acc.insert(acc.end(), Acc{key});
    ++it->collided;
    it->mover += r.metric("collision_mover") > 0.5 ? 1 : 0;
    it->fixed += r.metric("collision_static") > 0.5 ? 1 : 0;
    it->failed_solve += r.metric("collision_failed_solve") > 0.5 ? 1 : 0;
  }
  if (acc.empty()) return "";
  std::string line = "Collisions by cause (episodes with a contact: with a mover / with a static obstacle / while "
                     "the command came from a failed solve, i.e. a fallback or an unconverged plan; an episode may "
                     "count in several): ";
  for (std::size_t i = 0; i < acc.size(); ++i) {
    const Acc& a = acc[i];
    line += (i ? ", " : "") + a.key + " " + std::to_string(a.collided) + " (" + std::to_string(a.mover) + " / " +
            std::to_string(a.fixed) + " / " + std::to_string(a.failed_solve) + ")";
  }
  return line + ".";
}

std::vector<FamilyClaims> claims_by_family(const std::vector<ReportSection>& table1,
                                           const std::vector<ReportSection>& table2) {
  std::vector<std::string> families;
  for (const auto* secs : {&table1, &table2})
    for (const auto& s : *secs)
      if (std::find(families.begin(), families.end(), s.family) == families.end()) families.push_back(s.family);
  std::vector<FamilyClaims> out;
  for (const auto& fam : families) {
    const ReportSection* s1 = nullptr;
    const ReportSection* s2 = nullptr;
    for (const auto& s : table1)
      if (s.family == fam) s1 = &s;
    for (const auto& s : table2)
      if (s.family == fam) s2 = &s;
    FamilyClaims fc;
    fc.family = fam;
    fc.scope = (s1 ? s1 : s2)->scope;
    fc.claims = evaluate_claims(s1 ? &s1->table : nullptr, s2 ? &s2->table : nullptr, fc.scope, s1 ? &s1->rows : nullptr);
    out.push_back(std::move(fc));
  }
  return out;
}

}  // namespace occnav
