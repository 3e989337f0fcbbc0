// The self-contained HTML report (`occnav report`, and the end of `occnav reproduce`): one file,
// no network — its JavaScript, CSS, SVG plots and data are inline. For a reproduce folder: both
// tables with their intervals beside the paper's numbers, the claim verdicts (the same summary
// as REPORT.md, report_summary.hpp), Fig. 4, per-planner distributions across scenes (strip
// plots of lat_vel_range, peak_lat_acc and solve_ms_mean, SVG), the Fig. 3 episode's replay and
// links to the replay of every kept notable episode. For a folder written by `occnav run`: that
// episode's replay.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "occnav/episode/record.hpp"
#include "occnav/scenario/scenario.hpp"
#include "occnav/report/notable.hpp"
#include "occnav/report/report_summary.hpp"

namespace occnav {

// One recorded episode as the replay viewer needs it.
struct ReplayEpisode {
  std::string title;             // "cmpc on paper (seed 1)"
  Scenario scenario;
  EpisodeRecord record;          // steps, the trace (t, pose, v, v_lat) and events
  nlohmann::json result;         // result.json
};

// Reads a folder written by `occnav run` (or a kept notable episode): result.json, steps.json,
// trace.csv and the scenario named in result.json (absolute, or relative to the folder).
// InputError naming the file when one is missing or malformed.
ReplayEpisode load_replay_episode(const std::string& dir);

// The viewer's data: the scene (robot size, goal, reference path, obstacle names), every step
// (pose, steer, velocity, obstacles with visibility, branches, consensus length, risk and
// occluded regions, guidance path and point, status), the trace's t, x, y, v, v_lat, the events
// and the palette, numbers rounded to 1 mm / 1 mrad.
nlohmann::json replay_data(const ReplayEpisode& episode);

// A page with one replay (and the episode's metrics), self-contained (viewer and data inline).
std::string replay_page(const ReplayEpisode& episode);

// The same page for a folder of many replays (a sweep's or reproduce's episodes/<id>/): the
// viewer is not inlined but loaded from `viewer_prefix`replay.js and `viewer_prefix`report.css
// (written once per output folder by write_viewer_files), and the episode's data from
// replay-data.js beside the page (replay_data_script). Still no network: relative file paths,
// which a browser loads from file:// without any flag.
std::string replay_page_linked(const ReplayEpisode& episode, const std::string& viewer_prefix);
// replay-data.js: the viewer's data as a script that hands it to the viewer.
std::string replay_data_script(const ReplayEpisode& episode);
// Writes DIR/replay.js and DIR/report.css, the viewer the linked pages load.
void write_viewer_files(const std::string& dir);

struct ReportInput {
  std::string title = "occnav report";
  std::string header;                          // one line: command, commit, machine
  std::vector<ReportSection> table1, table2;   // summarize_part() of each database
  std::vector<NotableEpisode> notable;         // with `dir` relative to the report's folder
  const ReplayEpisode* fig3 = nullptr;         // the Fig. 3 episode, replayed inline
  std::string fig3_video;                      // its video, relative path ("" for none)
  std::string fig4_png;                        // Fig. 4 as PNG, embedded ("" for none)
};
std::string report_page(const ReportInput& input);

// `occnav report DIR`: writes DIR/report.html (and DIR/episodes/<id>/replay.html for each kept
// episode) and returns the report's path. DIR is a reproduce folder (sweeps/table1*.db,
// table2*.db), a sweep folder (one *.db), or a run folder (result.json + steps.json).
std::string write_report(const std::string& dir);

// HTML text escaping (&, <, >, ", ').
std::string html_escape(const std::string& text);

}  // namespace occnav
