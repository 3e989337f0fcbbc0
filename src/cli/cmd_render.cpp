// `occnav render RESULT_DIR... [--times 8,10,13,17 | --events] [--size WxH] [--out DIR]
//                [--scenario FILE] [--view X,Y,WIDTH] [--extent M] [--no-legend]
//                [--video FILE.mp4 [--fps N]] [--velocity-figure FILE.png [--velocity-vector FILE.svg]]`
// Re-renders a recorded episode (steps.json + result.json from `occnav run`) without re-running
// it: PNG snapshots (paper Fig. 3 style), an ffmpeg video, and with several result folders the
// paper's Fig. 4 (longitudinal and lateral velocity of each planner, hidden movers marked).
// Exit 2 when rendering is unavailable (no OSMesa, no ffmpeg, no gnuplot) or an input is bad.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "output_staging.hpp"
#include "occnav/core/format.hpp"
#include "occnav/episode/result_io.hpp"
#include "occnav/render/figures.hpp"
#include "occnav/render/video.hpp"
#include "occnav/render/snapshot.hpp"
#include "occnav/scenario/loader.hpp"

namespace occnav::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct RenderArgs {
  std::vector<std::string> dirs;
  std::string times;
  bool events = false;
  std::string size = "1024x1024";
  std::string out;
  std::string scenario;
  std::string view;
  double extent = 12.0;
  bool no_legend = false;
  std::string video;
  double fps = 10.0;
  std::string velocity_png;
  std::string velocity_vector;
  bool force = false;
};

json read_json(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot open '" + path.string() + "' (is this a folder written by `occnav run`?)");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw InputError("'" + path.string() + "' is not valid JSON: " + e.what());
  }
}

// One recorded episode: its scenario, steps, trace (only what Fig. 4 needs) and events.
struct LoadedEpisode {
  Scenario scenario;
  EpisodeRecord record;
  std::string label;
};

// trace.csv columns t, v_lon, v_lat (by header name).
std::vector<TraceRow> read_trace_velocities(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError("cannot open '" + file.string() + "'");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string h; std::getline(hs, h, ',');) header.push_back(h);
  const auto col = [&](const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    throw InputError("'" + file.string() + "' has no column '" + name + "'");
  };
  const int ct = col("t"), clon = col("v_lon"), clat = col("v_lat");
  std::vector<TraceRow> rows;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
    TraceRow r;
    try {
      r.t = std::stod(cells.at(ct));
      r.v_lon = std::stod(cells.at(clon));
      r.v_lat = std::stod(cells.at(clat));
    } catch (const std::exception&) {
      throw InputError(file.string() + ":" + std::to_string(line_no) + ": malformed trace row");
    }
    rows.push_back(r);
  }
  return rows;
}

LoadedEpisode load_episode(const fs::path& dir, const std::string& scenario_override, bool need_steps) {
  LoadedEpisode e;
  const json result = read_json(dir / "result.json");
  // The scenario: --scenario, else the file named in result.json (as given, or beside the folder).
  std::string scenario_file = scenario_override;
  if (scenario_file.empty()) {
    scenario_file = result.value("/scenario/file"_json_pointer, std::string());
    if (scenario_file.empty())
      throw InputError("'" + (dir / "result.json").string() + "' names no scenario file; give --scenario FILE");
    if (!fs::exists(scenario_file) && fs::exists(dir / scenario_file)) scenario_file = (dir / scenario_file).string();
  }
  e.scenario = load_scenario_file(scenario_file);
  const std::string result_file = (dir / "result.json").string();
  ResultForDrawing drawn = result_for_drawing(result, e.scenario, result_file, scenario_file, dir.filename().string());
  e.label = std::move(drawn.label);
  e.record.events = std::move(drawn.events);
  if (need_steps) {
    const std::string steps_file = (dir / "steps.json").string();
    if (!fs::exists(dir / "steps.json"))
      throw InputError("'" + dir.string() + "' has no steps.json (written by `occnav run`)");
    try {
      e.record.steps = steps_from_json(read_json(dir / "steps.json"));
    } catch (const InputError& ex) {
      throw InputError("'" + steps_file + "': " + ex.what());
    }
    for (std::size_t i = 0; i < e.record.steps.size(); ++i)
      if (e.record.steps[i].obstacles.size() != e.scenario.obstacles.size())
        throw InputError("'" + steps_file + "': step " + std::to_string(i) + " records " +
                         std::to_string(e.record.steps[i].obstacles.size()) + " obstacles, the scenario has " +
                         std::to_string(e.scenario.obstacles.size()));
  }
  return e;
}

RenderOptions render_options(const RenderArgs& a) {
  RenderOptions o;
  parse_image_size(a.size, o.width, o.height);
  // Declared ranges: 1 cm to 100 km across the image (drawing cost depends on the image size
  // only, but a view narrower than a centimetre shows nothing of a car).
  if (!(a.extent >= 0.01 && a.extent <= 1e5))
    throw InputError("bad --extent " + std::to_string(a.extent) + ": expected metres in [0.01, 100000]");
  o.follow_extent = a.extent;
  o.legend = !a.no_legend;
  if (!a.view.empty()) {
    double x = 0, y = 0, w = 0;
    char c1 = 0, c2 = 0;
    std::stringstream ss(a.view);
    if (!(ss >> x >> c1 >> y >> c2 >> w) || c1 != ',' || c2 != ',' || !ss.eof() || !(w >= 0.01 && w <= 1e5) ||
        !(std::abs(x) <= kMaxRecordedMagnitude) || !(std::abs(y) <= kMaxRecordedMagnitude))
      throw InputError("bad --view '" + a.view +
                       "': expected X,Y,WIDTH in metres (|X|, |Y| ≤ 1e9, WIDTH in [0.01, 100000]), e.g. 10,0,14");
    o.view = ViewWindow{{x, y}, w};
  }
  return o;
}

int run(const RenderArgs& a) {
  const RenderOptions ro = render_options(a);
  const bool figure = !a.velocity_png.empty() || !a.velocity_vector.empty();
  if (a.dirs.size() > 1 && !figure)
    throw InputError("several result folders are only for --velocity-figure; snapshots take one folder");
  // Snapshots are drawn when asked for (--times, --events) or when nothing else is.
  const bool want_snapshots = !a.times.empty() || a.events || (!figure && a.video.empty());
  const std::string snapshot_dir = a.out.empty() ? (fs::path(a.dirs.front()) / "snapshots").string() : a.out;

  // Outputs: none replaced without --force, none equal to an input.
  std::vector<std::string> inputs;
  for (const std::string& d : a.dirs)
    for (const char* f : {"result.json", "trace.csv", "steps.json"}) inputs.push_back((fs::path(d) / f).string());
  inputs.insert(inputs.end(), a.dirs.begin(), a.dirs.end());
  if (!a.scenario.empty()) inputs.push_back(a.scenario);
  for (const auto& [path, option] : std::vector<std::pair<std::string, std::string>>{
           {a.velocity_png, "--velocity-figure"}, {a.velocity_vector, "--velocity-vector"}, {a.video, "--video"}}) {
    if (path.empty()) continue;
    if (fs::is_directory(path)) throw InputError(option + " '" + path + "' is a folder; give a file name");
    check_replace(path, a.force, option);
    check_not_an_input(path, inputs, option);
  }
  if (want_snapshots) {
    check_replace(snapshot_dir, a.force, "--out");
    check_not_an_input(snapshot_dir, inputs, "--out");
    if (fs::exists(snapshot_dir) && !fs::is_directory(snapshot_dir))
      throw InputError("--out '" + snapshot_dir + "' exists and is not a folder");
  }

  // Fig. 4: one curve per folder, hidden movers as first seen in the first folder's episode.
  if (figure) {
    std::vector<VelocitySeries> series;
    std::vector<double> events;
    for (std::size_t i = 0; i < a.dirs.size(); ++i) {
      LoadedEpisode e = load_episode(a.dirs[i], a.scenario, false);
      series.push_back({e.label, read_trace_velocities(fs::path(a.dirs[i]) / "trace.csv")});
      if (i == 0) events = hidden_mover_appearances(e.scenario, e.record);
    }
    VelocityFigureOptions fo;
    fo.png_path = a.velocity_png;
    fo.vector_path = a.velocity_vector;
    write_velocity_figure(series, events, fo);
    for (const std::string& p : {a.velocity_png, a.velocity_vector})
      if (!p.empty()) std::cout << "wrote " << p << "\n";
    if (a.times.empty() && !a.events && a.video.empty()) return 0;
  }

  // Check what is needed before loading a large steps.json.
  auto renderer = make_renderer();
  if (!renderer->available()) throw RenderUnavailable(renderer->description());
  if (!a.video.empty() && !program_on_path("ffmpeg"))
    throw RenderUnavailable("video unavailable: ffmpeg is not on PATH (Debian: apt-get install ffmpeg)");
  LoadedEpisode e = load_episode(a.dirs.front(), a.scenario, true);
  if (e.record.steps.empty()) {
    // An episode that ended before its first plan (an error at t = 0) recorded no step: draw the
    // start (robot at its start pose, every obstacle where the scenario puts it, none seen yet).
    std::cout << "no steps recorded (the episode ended before its first plan); rendering the start\n";
    RecordedStep start;
    start.pose = e.scenario.robot.start;
    for (const ObstacleSpec& o : e.scenario.obstacles) start.obstacles.push_back({o.box, false, false});
    e.record.steps.push_back(start);
  }

  if (!a.video.empty()) {
    VideoOptions vo;
    vo.path = a.video;
    vo.fps = a.fps;
    vo.render = ro;
    const VideoInfo info = write_episode_video(e.scenario, e.record, vo);
    std::printf("wrote %s (%d frames, %.1f s)\n", a.video.c_str(), info.frames, info.duration_s);
    if (a.times.empty() && !a.events) return 0;
  }

  SnapshotOptions so;
  so.render = ro;
  if (!a.times.empty()) so.times = parse_time_list(a.times);
  const double t_end = e.record.steps.back().t;
  for (double t : so.times)
    if (t < 0.0 || t > t_end + 1e-9)
      throw InputError("--times: " + format_general(t, 6) + " s is outside the recorded episode (0 to " + format_general(t_end, 6) + " s)");
  so.events = a.events || a.times.empty();  // default: the event moments
  if (so.times.empty() && event_snapshot_times(e.scenario, e.record).empty()) {
    std::cout << "no events recorded; rendering the last step\n";
    so.times = {t_end};
  }
  // Drawn into a staging folder beside the target, swapped in when every file is there.
  StagedFolder stage(snapshot_dir, "render");
  so.out_dir = stage.path();
  std::vector<SnapshotFile> files = render_snapshots(e.scenario, e.record, so);
  stage.commit_folder();
  for (SnapshotFile& f : files) {
    f.path = (fs::path(snapshot_dir) / fs::path(f.path).filename()).string();
    std::cout << f.path << "  (" << f.reason << ")\n";
  }
  return 0;
}

}  // namespace

Command make_render_command() {
  return {"render", [](CLI::App& app) -> std::function<int()> {
            auto a = std::make_shared<RenderArgs>();
            CLI::App* sub = app.add_subcommand(
                "render", "Re-render a recorded episode: PNG snapshots (Fig. 3), video, velocity figure (Fig. 4)");
            sub->add_option("result_dir", a->dirs, "Folder(s) written by `occnav run` (several only for Fig. 4)")
                ->required();
            auto* times = sub->add_option("--times", a->times, "Snapshot times in s, e.g. 8,10,13,17");
            sub->add_flag("--events", a->events,
                          "Snapshots at the events: first sight of each hidden mover, collision, closest approach "
                          "(the default without --times)")
                ->excludes(times);
            sub->add_option("--size", a->size, "Image size WxH in px (default 1024x1024)");
            sub->add_option("--out,-o", a->out, "Snapshot folder (default RESULT_DIR/snapshots)");
            sub->add_option("--scenario", a->scenario, "Scenario file (default: the one named in result.json)");
            sub->add_option("--view", a->view, "Fixed view window X,Y,WIDTH in m (default: follow the robot)");
            sub->add_option("--extent", a->extent, "Metres across the shorter image side when following")
                ->check(CLI::PositiveNumber);
            sub->add_flag("--no-legend", a->no_legend, "Leave the legend out");
            sub->add_option("--video", a->video, "Also write an ffmpeg video of every step (e.g. episode.mp4)");
            sub->add_option("--fps", a->fps, "Video frame rate (default 10: real time at 10 Hz control)")
                ->check(CLI::PositiveNumber);
            sub->add_option("--velocity-figure", a->velocity_png,
                            "Write Fig. 4 (velocity vs time, one curve per result folder) as PNG");
            sub->add_option("--velocity-vector", a->velocity_vector, "Write Fig. 4 as SVG or PDF");
            sub->add_flag("--force", a->force,
                          "Replace existing outputs (figure files, video, a non-empty snapshot folder)");
            return [a] { return run(*a); };
          }};
}

}  // namespace occnav::cli
