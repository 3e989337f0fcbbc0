// `occnav reproduce [--quick] [--scenes N] [--out DIR]`: the paper's Tables I and II from one command —
// runs scenarios/suites/paper-table{1,2}.yaml on scenarios/paper.yaml and on 100 generated
// scenes (10 with --quick), writes the tables in every format and REPORT.md into DIR.
#include <cstdio>
#include <iostream>
#include <memory>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "commands.hpp"
#include "occnav/episode/episode.hpp"
#include "occnav/episode/result_io.hpp"
#include "occnav/planners/registry.hpp"
#include "occnav/render/figures.hpp"
#include "occnav/render/snapshot.hpp"
#include "occnav/render/video.hpp"
#include "occnav/report/html_report.hpp"
#include "occnav/scenario/loader.hpp"
#include "occnav/report/reproduce.hpp"

namespace occnav::cli {

std::function<void(const SweepProgress&)> make_progress_printer(const std::string& label);  // cmd_sweep.cpp

namespace {

// The paper's figures into OUT/figures: Fig. 3 (cmpc on scenarios/paper.yaml at the paper's
// t = 8, 10, 13, 17 s) and Fig. 4 (velocity profiles of cmpc, mpc-worst and control-tree on the
// same scenario, the moments hidden movers are first seen marked). Episodes are re-run with their
// steps recorded (the sweeps keep metrics only); they are the same episodes, deterministic.
void write_paper_figures(const std::string& out_dir) {
  const Scenario scenario = load_scenario_file(std::string(OCCNAV_SOURCE_DIR) + "/scenarios/paper.yaml");
  const std::filesystem::path dir = std::filesystem::path(out_dir) / "figures";
  std::vector<VelocitySeries> series;
  std::vector<double> events;
  for (const char* name : {"cmpc", "mpc-worst", "control-tree"}) {
    bool registered = false;
    for (const auto& p : planner_registry()) registered = registered || p.name == name;
    if (!registered) continue;
    EpisodeOptions eo;
    eo.planner = name;
    eo.record_steps = true;
    const EpisodeResult r = run_episode(scenario, eo);
    if (series.empty()) {
      // The Fig. 3 episode kept as `occnav run` writes one (the report replays it) and as a video.
      const std::filesystem::path ep = dir / ("fig3-" + std::string(name)) / "episode";
      std::filesystem::create_directories(ep);
      write_file_atomic((ep / "result.json").string(), result_to_json(r, scenario).dump(2) + "\n");
      write_file_atomic((ep / "trace.csv").string(), trace_to_csv(r.record));
      write_file_atomic((ep / "steps.json").string(), steps_to_json(r.record).dump() + "\n");
      if (program_on_path("ffmpeg")) {
        VideoOptions vo;
        vo.path = (dir / ("fig3-" + std::string(name) + ".mp4")).string();
        vo.render.width = 960;
        vo.render.height = 540;
        vo.render.follow_extent = 16.0;
        const VideoInfo info = write_episode_video(scenario, r.record, vo);
        std::fprintf(stderr, "reproduce: %s (%d frames, %.1f s)\n", vo.path.c_str(), info.frames, info.duration_s);
      } else {
        std::cerr << "reproduce: Fig. 3 video skipped: ffmpeg is not on PATH\n";
      }
      SnapshotOptions so;
      so.times = {8.0, 10.0, 13.0, 17.0};
      so.out_dir = (dir / ("fig3-" + std::string(name))).string();
      so.render.follow_extent = 16.0;
      for (const SnapshotFile& f : render_snapshots(scenario, r.record, so))
        std::cerr << "reproduce: " << f.path << " (" << f.reason << ")\n";
      events = hidden_mover_appearances(scenario, r.record);
    }
    series.push_back({find_planner(name).paper_name, r.record.trace});
  }
  VelocityFigureOptions fo;
  fo.png_path = (dir / "fig4-velocity.png").string();
  fo.vector_path = (dir / "fig4-velocity.pdf").string();
  write_velocity_figure(series, events, fo);
  std::cerr << "reproduce: " << fo.png_path << ", " << fo.vector_path << "\n";

  // REPORT.md shows them.
  const std::string report_path = (std::filesystem::path(out_dir) / "REPORT.md").string();
  std::ifstream in(report_path);
  std::stringstream report;
  report << in.rdbuf();
  report << "\n## Figures\n\nFig. 3 style: `cmpc` on `scenarios/paper.yaml` at the paper's snapshot times "
            "(t = 8, 10, 13, 17 s; `figures/fig3-cmpc/`).\n\n";
  for (const char* t : {"008.00", "010.00", "013.00", "017.00"})
    report << "![cmpc at t = " << t << " s](figures/fig3-cmpc/snapshot_t" << t << ".png)\n";
  report << "\nFig. 4 style: longitudinal and lateral velocity of " << series.size()
         << " planners on the same scenario; dotted lines mark the moments hidden movers are first seen "
            "(`figures/fig4-velocity.{png,pdf}`).\n\n![velocity profiles](figures/fig4-velocity.png)\n";
  write_file_atomic(report_path, report.str());
}

// Removes steps.json from each kept notable episode's folder (its replay page and replay-data.js,
// result.json, trace.csv and scenario.yaml stay; the episode is deterministic, so `occnav run
// scenario.yaml --planner P --seed S` writes the same steps again).
void drop_notable_steps(const std::vector<NotableEpisode>& notable) {
  for (const NotableEpisode& n : notable) {
    const std::filesystem::path dir(n.dir);
    std::error_code ec;
    if (std::filesystem::exists(dir / "replay-data.js", ec)) std::filesystem::remove(dir / "steps.json", ec);
  }
}

struct ReproduceArgs {
  bool quick = false, force = false, resume = false, quiet = false, keep_steps = false;
  std::uint64_t scenes = 0;
  std::string out = "results", suites;
  int jobs = 0;
};

}  // namespace

Command make_reproduce_command() {
  return {"reproduce", [](CLI::App& app) -> std::function<int()> {
            auto a = std::make_shared<ReproduceArgs>();
            CLI::App* sub = app.add_subcommand("reproduce", "Reproduce the paper's Tables I and II into results/");
            sub->add_flag("--quick", a->quick, "10 generated scenes instead of 100");
            sub->add_option("--scenes", a->scenes, "Generated scenes per suite (overrides --quick's 10)")
                ->check(CLI::Range(1, 100000));
            sub->add_option("--out", a->out, "Output folder (default results)");
            sub->add_option("--suites", a->suites, "Folder with paper-table1.yaml and paper-table2.yaml");
            sub->add_option("--jobs,-j", a->jobs, "Worker threads (0: all cores)")->check(CLI::Range(0, 1024));
            sub->add_flag("--force", a->force, "Write into a non-empty folder not made by reproduce");
            sub->add_flag("--resume", a->resume, "Keep finished episodes of an earlier run");
            sub->add_flag("--quiet,-q", a->quiet, "No progress output");
            sub->add_flag("--keep-steps", a->keep_steps,
                          "Keep each notable episode's steps.json after its replay page is written (about 2-7 MB each)");
            return [a] {
              ReproduceOptions o;
              o.quick = a->quick;
              o.scenes = a->scenes;
              o.out_dir = a->out;
              o.suites_dir = a->suites;
              o.jobs = a->jobs;
              o.force = a->force;
              o.resume = a->resume;
              o.log = [](const std::string& m) { std::cerr << "reproduce: " << m << "\n"; };
              if (!a->quiet) o.on_progress = make_progress_printer("reproduce");
              const ReproduceResult r = reproduce(o);
              try {
                write_paper_figures(o.out_dir);
              } catch (const RenderUnavailable& e) {
                std::cerr << "reproduce: figures skipped: " << e.what() << "\n";
              }
              std::cerr << "reproduce: " << write_report(o.out_dir) << "\n";
              // The notable episodes' replays now carry their data (replay-data.js); their steps.json
              // (the bulk of the folder) is dropped unless asked for: `occnav run` re-creates it.
              if (!a->keep_steps) drop_notable_steps(r.notable);
              // The tables last, so a run ends with them on the terminal.
              std::cerr.flush();
              std::cout << "\n" << r.summary_text;
              if (!r.missing_planners.empty()) {
                std::cout << "missing planners (not registered, left out):";
                for (const auto& p : r.missing_planners) std::cout << " " << p;
                std::cout << "\n";
              }
              std::printf("%zu episodes (%zu failed) in %.1f s; report: %s\n", r.episodes, r.failed, r.elapsed_s,
                          r.report_path.c_str());
              return 0;
            };
          }};
}

}  // namespace occnav::cli
