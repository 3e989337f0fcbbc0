#include "occnav/report/reproduce.hpp"
#include "occnav/core/format.hpp"
#include "occnav/report/report_summary.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <algorithm>
#include <map>
#include <set>

#include "occnav/episode/result_io.hpp"
#include "occnav/planners/registry.hpp"

namespace occnav {

namespace {

namespace fs = std::filesystem;

constexpr const char* kMarker = ".occnav-reproduce";

// One and two decimals as printf "%.1f" / "%.2f" writes them (NaN as "nan").
std::string f1(double v) { return format_fixed(v, 1); }
std::string f2(double v) { return format_fixed(v, 2); }

const TableRow* row_of(const Table* t, const std::string& planner) {
  if (!t) return nullptr;
  for (const auto& r : t->rows)
    if (r.planner == planner && r.variant.empty() && r.episodes > 0) return &r;
  return nullptr;
}

const Interval& metric_of(const TableRow& r, const std::string& metric) {
  return metric == "lat_vel_range" ? r.lat_vel_range : metric == "peak_lat_acc" ? r.peak_lat_acc : r.solve_ms_mean;
}

// Paired differences base − cmpc of `metric` over the scenes both planners finished (same
// scenario content, no grid point): the scenes are shared, so the paired interval is the honest
// (and the sharper) test of a reduction.
struct Paired {
  Interval diff;
  std::size_t n = 0;
};
Paired paired_difference(const std::vector<EpisodeRow>* rows, const std::string& base_planner, const std::string& metric) {
  Paired out;
  if (!rows) return out;
  std::map<std::string, double> base, ours;
  for (const auto& r : *rows) {
    if (r.status != "ok" || r.grid_json.size() > 2) continue;
    const double v = r.metric(metric);
    if (!std::isfinite(v)) continue;
    if (r.planner == base_planner) base[r.scenario_hash + "/" + std::to_string(r.seed)] = v;
    if (r.planner == "cmpc") ours[r.scenario_hash + "/" + std::to_string(r.seed)] = v;
  }
  std::vector<double> d;
  for (const auto& [key, v] : base)
    if (auto it = ours.find(key); it != ours.end()) d.push_back(v - it->second);
  out.n = d.size();
  if (out.n >= 2) out.diff = mean_interval(d);
  return out;
}

// "We measure …": reduction of `metric` from `base` to `ours` (percent of base).
std::string reduction_sentence(const Table* t, const std::vector<EpisodeRow>* rows, const std::string& base_planner,
                               const std::string& metric, double paper_pct, const std::string& claim,
                               const std::string& scope) {
  const TableRow* cmpc = row_of(t, "cmpc");
  const TableRow* base = row_of(t, base_planner);
  if (!cmpc || !base)
    return claim + " **Cannot be evaluated on " + scope + "**: " + (!cmpc ? "`cmpc`" : "`" + base_planner + "`") +
           " has no finished episodes (not registered or all failed).";
  const Interval& a = metric_of(*base, metric);
  const Interval& b = metric_of(*cmpc, metric);
  if (a.n == 0 || b.n == 0)
    return claim + " **Cannot be evaluated on " + scope + "**: no values of " + metric + ".";
  if (a.estimate == 0.0)
    return claim + " **Cannot be evaluated on " + scope + "**: `" + base_planner + "` has a mean " + metric +
           " of 0 (and `cmpc` " + f2(b.estimate) + "), so there is no relative reduction to compare.";
  const double pct = 100.0 * (a.estimate - b.estimate) / a.estimate;
  std::string s = claim + " On " + scope + " we measure " + metric + " " + f2(a.estimate) + " for `" + base_planner +
                  "` and " + f2(b.estimate) + " for `cmpc`: ";
  s += pct >= 0.0 ? "a " + f1(pct) + "% reduction" : "an increase of " + f1(-pct) + "%";
  s += " (paper: " + f1(paper_pct) + "%). ";
  const std::string size =
      std::abs(pct - paper_pct) <= 10.0 ? " and size (within 10 points)." : ", not in size.";
  const Paired pd = paired_difference(rows, base_planner, metric);
  if (pd.n >= 2) {
    // Scene by scene (paired): mean of base − cmpc with its 95% Student-t interval.
    s += "Paired over the " + std::to_string(pd.n) + " scenes both ran, " + base_planner + " − cmpc = " +
         f2(pd.diff.estimate) + " (95% CI " + f2(pd.diff.lo) + " to " + f2(pd.diff.hi) + "): ";
    if (pct > 0.0 && pd.diff.lo > 0.0) s += "**Supported** in direction" + size;
    else if (pct > 0.0) s += "**Not clearly supported**: the paired interval includes 0.";
    else if (pd.diff.hi < 0.0) s += "**Not supported**: `cmpc` is higher, and the paired interval excludes 0.";
    else s += "**Not supported**.";
    return s;
  }
  const bool overlap = a.n > 1 && b.n > 1 && !(a.lo > b.hi || b.lo > a.hi);
  if (pct > 0.0 && !overlap)
    s += "**Supported** in direction" + size;
  else if (pct > 0.0)
    s += "**Not clearly supported**: the direction agrees but the 95% intervals overlap.";
  else
    s += "**Not supported**.";
  return s;
}

std::string suites_dir_of(const ReproduceOptions& o) {
  if (!o.suites_dir.empty()) return o.suites_dir;
  std::error_code ec;
  if (fs::is_directory("scenarios/suites", ec)) return "scenarios/suites";
  return std::string(OCCNAV_SOURCE_DIR) + "/scenarios/suites";
}

}  // namespace

PaperClaims evaluate_claims(const Table* t1, const Table* t2, const std::string& scope,
                            const std::vector<EpisodeRow>* episodes) {
  PaperClaims c;
  // Collisions: the paper's Control-Tree and best-case MPC collide; the other three do not.
  if (t1) {
    const std::vector<std::pair<std::string, bool>> paper = {
        {"control-tree", true}, {"mpc-best", true}, {"mpc-worst", false}, {"cmpc0", false}, {"cmpc", false}};
    std::string ours, disagree, absent;
    for (const auto& [planner, collides] : paper) {
      const TableRow* r = row_of(t1, planner);
      if (!r) {
        absent += (absent.empty() ? "" : ", ") + ("`" + planner + "`");
        continue;
      }
      const std::string mine = r->episodes == 1 ? (r->collisions ? "YES" : "NO")
                                                : std::to_string(r->collisions) + "/" + std::to_string(r->episodes);
      ours += (ours.empty() ? "" : ", ") + ("`" + planner + "` " + mine);
      if ((r->collisions > 0) != collides) disagree += (disagree.empty() ? "" : ", ") + ("`" + planner + "`");
    }
    std::string s = "**Collisions.** The paper reports collisions for Control-Tree and single-hypothesis MPC without "
                    "risk regions, and none for single-hypothesis MPC with risk regions, CMPC-0 and CMPC. On " +
                    scope + " we measure: " + (ours.empty() ? "nothing" : ours) + ". ";
    if (ours.empty()) s += "**Cannot be evaluated.**";
    else if (disagree.empty()) s += absent.empty() ? "**Supported.**" : "**Supported for the planners we have**.";
    else s += "**Not supported** for " + disagree + ".";
    if (!absent.empty()) s += " Not evaluated (planner missing): " + absent + ".";
    c.sentences.push_back(s);
    c.sentences.push_back(reduction_sentence(t1, episodes, "mpc-worst", "lat_vel_range", 38.0,
                                             "**38% lower lateral velocity variance than single-hypothesis MPC with risk regions.**", scope));
    c.sentences.push_back(reduction_sentence(t1, episodes, "mpc-worst", "peak_lat_acc", 51.7,
                                             "**51.7% lower peak lateral acceleration than single-hypothesis MPC with risk regions.**", scope));
    c.sentences.push_back(reduction_sentence(t1, episodes, "cmpc0", "lat_vel_range", 15.3,
                                             "**The consensus segment reduces lateral velocity variance by 15.3% (CMPC-0 → CMPC).** "
                                             "(The paper's own tables give 2.55 → 1.88, a 26.3% reduction; 15.3% is what "
                                             "T_c = 5 s → 2 s gives, 2.22 → 1.88.)", scope));
    c.sentences.push_back(reduction_sentence(t1, episodes, "cmpc0", "peak_lat_acc", 47.9,
                                             "**The consensus segment reduces peak lateral acceleration by 47.9% (CMPC-0 → CMPC).**", scope));
  }
  // T_c = 2 s best: lowest lat_vel_range and peak_lat_acc of the ablation rows.
  if (t2) {
    const TableRow* best_v = nullptr;
    const TableRow* best_a = nullptr;
    std::string values;
    for (const auto& r : t2->rows) {
      if (r.episodes == 0) continue;
      if (!best_v || r.lat_vel_range.estimate < best_v->lat_vel_range.estimate) best_v = &r;
      if (!best_a || r.peak_lat_acc.estimate < best_a->peak_lat_acc.estimate) best_a = &r;
      char buf[128];
      std::snprintf(buf, sizeof buf, "T_c = %g s: %.2f m/s, %.2f m/s²", r.t_c, r.lat_vel_range.estimate, r.peak_lat_acc.estimate);
      values += (values.empty() ? "" : "; ") + std::string(buf);
    }
    std::string s = "**T_c = 2 s is best** (lowest lateral velocity variance and peak lateral acceleration among 0, 1, 2 "
                    "and 5 s). On " + scope + " we measure " + (values.empty() ? "nothing" : values) + ". ";
    if (!best_v) s += "**Cannot be evaluated.**";
    else {
      // T_c = 2 s counts as best when its mean equals the lowest (ties are said so below).
      const TableRow* two = nullptr;
      int ties_v = 0, ties_a = 0;
      for (const auto& r : t2->rows) {
        if (r.episodes == 0) continue;
        if (std::abs(r.t_c - 2.0) < 1e-9) two = &r;
        ties_v += r.lat_vel_range.estimate == best_v->lat_vel_range.estimate;
        ties_a += r.peak_lat_acc.estimate == best_a->peak_lat_acc.estimate;
      }
      const bool v2 = two && two->lat_vel_range.estimate == best_v->lat_vel_range.estimate;
      const bool a2 = two && two->peak_lat_acc.estimate == best_a->peak_lat_acc.estimate;
      if (ties_v > 1 || ties_a > 1) s += "Several lengths tie for the lowest value. ";
      char buf[160];
      std::snprintf(buf, sizeof buf, "Lowest variance at T_c = %g s, lowest peak acceleration at T_c = %g s: ", best_v->t_c,
                    best_a->t_c);
      s += buf;
      const bool tie = ties_v > 1 || ties_a > 1;
      if (v2 && a2) s += tie ? "**not clearly supported** (T_c = 2 s ties with another length)." : "**supported**.";
      else s += v2 || a2 ? "**partly supported**." : "**not supported**.";
    }
    c.sentences.push_back(s);
  }
  return c;
}

ReproduceResult reproduce(const ReproduceOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  auto log = [&](const std::string& m) {
    if (o.log) o.log(m);
  };
  ReproduceResult res;
  std::error_code ec;
  // Refuse to write into a folder that reproduce did not make, unless forced.
  if (fs::exists(o.out_dir, ec)) {
    if (!fs::is_directory(o.out_dir, ec)) throw InputError(o.out_dir + ": exists and is not a folder");
    const bool empty = fs::directory_iterator(o.out_dir, ec) == fs::directory_iterator();
    if (!empty && !fs::exists(fs::path(o.out_dir) / kMarker, ec) && !o.force)
      throw InputError(o.out_dir + ": folder exists, is not empty and was not written by `occnav reproduce` "
                       "(use --force to write into it)");
  }
  fs::create_directories(fs::path(o.out_dir) / "sweeps", ec);
  if (ec) throw InputError(o.out_dir + ": cannot create folder: " + ec.message());
  write_file_atomic((fs::path(o.out_dir) / kMarker).string(), "written by occnav reproduce\n");
  if (!o.resume) fs::remove_all(fs::path(o.out_dir) / "episodes", ec);  // the notable episodes of an earlier run

  const std::string dir = suites_dir_of(o);
  struct Part {
    std::string name, file;
    TableLayout layout;
    std::string title;                    // the REPORT.md heading
    std::vector<ReportSection> sections;  // per family
    bool in_quick = true;                 // run by --quick too
    bool skipped = false;                 // not run this time (--quick)
  };
  std::vector<Part> parts = {
      {"table1", dir + "/paper-table1.yaml", TableLayout::kComparison, "Table I — comparison of approaches", {}},
      {"table2", dir + "/paper-table2.yaml", TableLayout::kAblation, "Table II — consensus segment length", {}},
      {"table1-literal", dir + "/paper-literal.yaml", TableLayout::kComparison,
       "Table I with the paper's printed solver settings (`PLANNER@paper-literal`)", {}, false}};
  for (auto& part : parts) {
    if (o.quick && !part.in_quick) {
      // Without a feasibility test the printed settings run every solve to the iteration limit
      // (≈ 20 s of CPU per episode): the full run only.
      part.skipped = true;
      log(part.file + ": not run with --quick");
      continue;
    }
    Suite suite = load_suite_file(part.file);
    for (const auto& m : drop_unregistered_planners(suite)) {
      if (std::find(res.missing_planners.begin(), res.missing_planners.end(), m) == res.missing_planners.end())
        res.missing_planners.push_back(m);
      log(part.file + ": planner '" + m + "' is not registered; its rows are left out");
    }
    if (suite.planners.empty()) {
      log(part.file + ": no registered planner; skipped");
      continue;
    }
    if (o.scenes > 0) limit_generated(suite, o.scenes);
    else if (o.quick) limit_generated(suite, 10);
    const auto cases = expand_suite(suite);
    const std::string db = (fs::path(o.out_dir) / "sweeps" / (part.name + (o.quick ? "-quick" : "") + ".db")).string();
    if (!o.resume)
      for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(db + suffix, ec);
    log("running " + part.file + ": " + std::to_string(cases.size()) + " episodes → " + db);
    SweepOptions so;
    so.jobs = o.jobs;
    so.on_progress = o.on_progress;
    so.episode = o.episode;
    const SweepSummary sum = run_sweep(suite, cases, db, so);
    res.episodes += sum.ran + sum.skipped;
    res.failed += sum.failed;
    const ResultsDb rdb = ResultsDb::open_existing(db);
    const auto rows = rdb.episodes();
    part.sections = summarize_part(part.name, part.layout, rows);
    for (const ReportSection& sec : part.sections) {
      const std::string stem = part.name + "-" + sec.family;
      for (TableFormat f : {TableFormat::kMarkdown, TableFormat::kCsv, TableFormat::kLatex, TableFormat::kJson}) {
        const std::string path = (fs::path(o.out_dir) / (stem + "." + extension(f))).string();
        write_file_atomic(path, format_table(sec.table, f));
        res.written.push_back(path);
      }
    }
    if (o.notable_per_kind > 0) {
      const auto kept = record_notable(pick_notable(rows, cases, o.notable_per_kind), cases, rows,
                                       (fs::path(o.out_dir) / "episodes").string(), o.episode);
      log(part.name + ": " + std::to_string(kept.size()) + " notable episodes kept with their steps in " +
          (fs::path(o.out_dir) / "episodes").string());
      res.notable.insert(res.notable.end(), kept.begin(), kept.end());
    }
  }
  res.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // REPORT.md.
  const nlohmann::json m = sweep_manifest();
  std::string r = "# Reproduction of the paper's Tables I and II\n\n";
  const std::string flags = std::string(o.quick ? " --quick" : "") + (o.scenes > 0 ? " --scenes " + std::to_string(o.scenes) : "");
  r += "Written by `occnav reproduce" + flags + "` on " + utc_now() + " — occnav " +
       m.value("occnav_version", "?") + ", commit " + m.value("git_commit", "?") +
       (m.value("git_dirty", false) ? " (working tree modified)" : "") + ", " + m.value("build_type", "?") + " build, " +
       m.value("compiler", "?") + ", CPU " + m.value("cpu", m.value("cpu_model", "?")) + ". ";
  char buf[256];
  std::snprintf(buf, sizeof buf, "%zu episodes (%zu failed) in %.1f s.\n\n", res.episodes, res.failed, res.elapsed_s);
  r += buf;
  std::string registered;
  for (const auto& p : planner_registry()) registered += (registered.empty() ? "" : ", ") + ("`" + p.name + "`");
  r += "Registered planners: " + registered + ".";
  if (!res.missing_planners.empty()) {
    std::string miss;
    for (const auto& p : res.missing_planners) miss += (miss.empty() ? "" : ", ") + ("`" + p + "`");
    r += " **Missing** (named by the suites but not registered, so left out): " + miss + ".";
  }
  r += "\n\nThe paper's numbers come from one Gazebo scenario and are quoted from its Tables I and II. Ours come from "
       "the paper-like scenario `scenarios/paper.yaml` (one episode per row, plain values, directly comparable) and "
       "from generated scenes (`occnav generate --family NAME`; means with 95% Student-t intervals, collisions with "
       "Wilson 95% intervals). Two families: `dense`, the paper's obstacle-dense area (Section V-A, Fig. 3: rows of "
       "1.5 m blocks on both sides of a 3–6 m lane, occluders jutting into it, each hiding a mover that crosses the "
       "lane once the robot is within 2 m and stops short of the far row), and `crossing`, a route past "
       "occluder/mover pairs on alternate sides with room to swing out (the scenes of earlier versions of this "
       "report). Placement, offsets, speeds and the other blocks are drawn per seed, without regard to any planner. "
       "\"Max Lat. Vel. Variance\" is `lat_vel_range` (max − min lateral velocity, docs/DESIGN.md §4).\n\n";

  for (const auto& part : parts) {
    const bool t1 = part.layout == TableLayout::kComparison;
    const bool literal = part.name == "table1-literal";
    r += "## " + part.title + "\n\n";
    if (literal)
      r += "The CMPC family with every solver value and rule as printed (all penalties 1, fixed rho_cons, the "
           "printed stopping rule alone, so no feasibility test before a plan is executed, eq. risk_radius at every "
           "step, no recovery bound; `include/occnav/planners/presets.hpp` lists what is kept and why), on the "
           "scenes of Table I; the control-tree baseline as in Table I. Compare with Table I above for what "
           "occnav's defaults change.\n\n";
    else
      r += "The paper's numbers (its Table " + std::string(t1 ? "I" : "II") + "):\n\n" + paper_table_md(part.layout) + "\n";
    for (const ReportSection& sec : part.sections) {
      r += "Ours, on " + sec.scope + " (`" + part.name + "-" + sec.family + ".{md,csv,tex,json}`):\n\n" +
           format_table(sec.table, TableFormat::kMarkdown) + "\n" + sec.goal_reached + "\n\n" +
           (sec.encounters.empty() ? "" : sec.encounters + "\n\n") +
           (sec.collision_causes.empty() ? "" : sec.collision_causes + "\n\n");
      res.summary_text += (literal ? "Table I (paper-literal)" : t1 ? "Table I" : "Table II") + std::string(" — ") + sec.scope + "\n" +
                          format_table(sec.table, TableFormat::kMarkdown) + "\n";
    }
    if (part.skipped) r += "Not run with `--quick` (its solves run to the iteration limit); `occnav reproduce` runs it.\n\n";
    else if (part.sections.empty()) r += "Not run: no registered planner.\n\n";
  }

  r += "## The paper's claims, checked against our run\n\n";
  for (const FamilyClaims& fc : claims_by_family(parts[0].sections, parts[1].sections)) {
    r += "### On " + fc.scope + "\n\n";
    for (const auto& s : fc.claims.sentences) r += "- " + s + "\n";
    r += "\n";
  }
  r += "## How to regenerate\n\n```\nscripts/run" + flags + "            # or: occnav reproduce" + flags + " --out " +
       o.out_dir +
       "\n```\n\nResults databases (SQLite) are in `" + o.out_dir + "/sweeps/`; `occnav table DB --layout comparison "
       "--format tex` reprints any table.\n";
  res.report_path = (fs::path(o.out_dir) / "REPORT.md").string();
  write_file_atomic(res.report_path, r);
  res.written.push_back(res.report_path);
  return res;
}

}  // namespace occnav
