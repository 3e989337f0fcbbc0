// `occnav report DIR`: finds what DIR holds (a reproduce folder, a sweep folder, one run) and
// writes report.html, plus for each kept notable episode a replay.html and its replay-data.js
// (the viewer, replay.js and report.css, once in DIR).
#include <algorithm>
#include <filesystem>
#include <fstream>

#include "occnav/episode/result_io.hpp"
#include "occnav/report/html_report.hpp"

namespace occnav {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The newest of `dir`/PREFIX.db and PREFIX-quick.db ("" when neither exists); other databases
// beside them (e.g. table1-literal.db) are not this part's.
std::string newest_db(const fs::path& dir, const std::string& prefix) {
  std::string best;
  fs::file_time_type best_time{};
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return best;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string stem = e.path().stem().string();
    if (e.path().extension() != ".db" || (stem != prefix && stem != prefix + "-quick")) continue;
    const auto t = fs::last_write_time(e.path(), ec);
    if (best.empty() || t > best_time) best = e.path().string(), best_time = t;
  }
  return best;
}

std::string header_of(const std::vector<std::string>& dbs) {
  std::string h = "Written by `occnav report` on " + utc_now() + " from";
  for (const auto& d : dbs) h += " `" + fs::path(d).filename().string() + "`";
  const ResultsDb db = ResultsDb::open_existing(dbs.front());
  const json ex = db.experiments();
  if (!ex.empty()) {
    const json& last = ex.back();
    h += "; sweep ran " + last.value("start_time", std::string("?")) + " – " + last.value("end_time", std::string("?")) +
         ", occnav " + last.value("occnav_version", std::string("?")) + ", commit `" + last.value("git_commit", std::string("?")) +
         "`, " + last.value("build_type", std::string("?")) + " build, CPU " + last.value("cpu", std::string("?"));
  }
  return h + ".";
}

}  // namespace

std::string write_report(const std::string& dir_text) {
  const fs::path dir(dir_text);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError("'" + dir_text + "' is not a folder");
  const std::string out = (dir / "report.html").string();

  // One run: its replay.
  if (fs::exists(dir / "result.json", ec)) {
    const ReplayEpisode e = load_replay_episode(dir.string());
    write_file_atomic(out, replay_page(e));
    return out;
  }

  // A reproduce folder (sweeps/table1*.db, table2*.db) or a sweep folder (its *.db files).
  ReportInput in;
  std::vector<std::string> dbs;
  const std::string t1 = newest_db(dir / "sweeps", "table1"), t2 = newest_db(dir / "sweeps", "table2");
  if (!t1.empty() || !t2.empty()) {
    in.title = "occnav — reproduction of the paper's Tables I and II";
    if (!t1.empty()) {
      in.table1 = summarize_part("table1", TableLayout::kComparison, ResultsDb::open_existing(t1).episodes());
      dbs.push_back(t1);
    }
    if (!t2.empty()) {
      in.table2 = summarize_part("table2", TableLayout::kAblation, ResultsDb::open_existing(t2).episodes());
      dbs.push_back(t2);
    }
  } else {
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.path().extension() == ".db") dbs.push_back(e.path().string());
    std::sort(dbs.begin(), dbs.end());
    if (dbs.empty())
      throw InputError("'" + dir_text + "' holds no result.json, no sweeps/table1*.db and no *.db: nothing to report on");
    in.title = "occnav — sweep report";
    for (const auto& db : dbs) {
      auto secs = summarize_part(fs::path(db).stem().string(), TableLayout::kComparison, ResultsDb::open_existing(db).episodes());
      in.table1.insert(in.table1.end(), secs.begin(), secs.end());
    }
  }
  in.header = header_of(dbs);

  // Kept notable episodes: their replay pages, linked from the report.
  const fs::path episodes = dir / "episodes";
  if (fs::is_directory(episodes, ec)) {
    std::vector<fs::path> folders;
    for (const auto& e : fs::directory_iterator(episodes, ec))
      if (fs::exists(e.path() / "notable.json")) folders.push_back(e.path());
    std::sort(folders.begin(), folders.end());
    if (!folders.empty()) write_viewer_files(dir.string());
    for (const fs::path& f : folders) {
      std::ifstream note_in(f / "notable.json");
      json note;
      try {
        note = json::parse(note_in);
      } catch (const json::exception& x) {
        throw InputError("'" + (f / "notable.json").string() + "' is not valid JSON: " + x.what());
      }
      NotableEpisode n;
      n.case_id = note.value("case_id", f.filename().string());
      n.planner = note.value("planner", std::string());
      n.group = note.value("group", n.planner);
      n.family = note.value("family", std::string());
      n.seed = note.value("seed", std::uint64_t{0});
      n.reasons = note.value("reasons", std::vector<std::string>{});
      n.metrics_match = note.value("metrics_match", false);
      n.dir = "episodes/" + f.filename().string();
      // The viewer once in DIR (replay.js, report.css), each episode's data beside its page. A
      // folder whose steps.json was dropped after its replay was written (`occnav reproduce`
      // without --keep-steps) keeps the replay it has.
      const bool replay_only = !fs::exists(f / "steps.json", ec) && fs::exists(f / "replay-data.js", ec) &&
                               fs::exists(f / "replay.html", ec);
      if (!replay_only) {
        const ReplayEpisode e = load_replay_episode(f.string());
        write_file_atomic((f / "replay-data.js").string(), replay_data_script(e));
        write_file_atomic((f / "replay.html").string(), replay_page_linked(e, "../../"));
      }
      in.notable.push_back(std::move(n));
    }
  }

  // The Fig. 3 episode and the figures `occnav reproduce` writes.
  std::unique_ptr<ReplayEpisode> fig3;
  if (fs::exists(dir / "figures" / "fig3-cmpc" / "episode" / "steps.json", ec)) {
    fig3 = std::make_unique<ReplayEpisode>(load_replay_episode((dir / "figures" / "fig3-cmpc" / "episode").string()));
    in.fig3 = fig3.get();
  }
  if (fs::exists(dir / "figures" / "fig3-cmpc.mp4", ec)) in.fig3_video = "figures/fig3-cmpc.mp4";
  in.fig4_png = (dir / "figures" / "fig4-velocity.png").string();
  write_file_atomic(out, report_page(in));
  return out;
}

}  // namespace occnav
