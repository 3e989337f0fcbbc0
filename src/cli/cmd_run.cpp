// `occnav run SCENARIO --planner NAME [--set planner.KEY=VALUE]... [--seed N] [--out DIR] [--force]`
// Runs one episode and writes result.json, trace.csv and steps.json into DIR. Every input is
// checked before anything is written; a collision is a result (exit 0), unless a format 2 scene
// declares `expect: {collision: false}` (or success) and the episode did otherwise (exit 1).
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "cli_common.hpp"
#include "signals.hpp"
#include "commands.hpp"
#include "output_staging.hpp"
#include "occnav/episode/expectations.hpp"
#include "occnav/episode/result_io.hpp"
#include "occnav/planners/registry.hpp"
#include "occnav/render/snapshot.hpp"
#include "occnav/scenario/loader.hpp"

namespace occnav::cli {

namespace {

struct RunOptions {
  std::string scenario;
  std::string planner;
  std::vector<std::string> sets;
  std::optional<std::uint64_t> seed;
  std::string out;
  bool force = false;
  double wall_clock_limit = 0.0;
  std::string snapshots;  // "8,10,13,17" (times, s) or "events"; "" for none
};

int run(const RunOptions& o) {
  // Validate everything first: overrides, scenario, planner and parameters, output folder.
  EpisodeOptions eo;
  eo.planner = o.planner;
  eo.overrides = parse_set_options(o.sets);
  eo.seed = o.seed;
  eo.record_steps = true;
  eo.wall_clock_limit_s = o.wall_clock_limit;
  const Scenario scenario = load_scenario_file(o.scenario);
  eo.params = resolve_params(eo.planner, scenario, eo.overrides);  // the set that runs and is stored
  std::string name = scenario.name;
  if (name.empty()) name = std::filesystem::path(o.scenario).stem().string();
  // The default folder is built from the scenario's name: only safe characters reach the path
  // (a name such as "../x" must not climb out of out/).
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
  if (!name.empty() && name.front() == '.') name.front() = '_';
  const std::uint64_t seed = eo.seed.value_or(scenario.seed);
  const std::string out = o.out.empty() ? "out/" + name + "-" + eo.planner + "-" + std::to_string(seed) : o.out;
  check_output_dir(out, o.force);
  // Snapshot request, checked before the run (renderer availability too, so nothing is half done).
  SnapshotOptions snap;
  if (!o.snapshots.empty()) {
    if (o.snapshots == "events") snap.events = true;
    else snap.times = parse_time_list(o.snapshots);
#ifndef OCCNAV_HAVE_OSMESA
    throw RenderUnavailable("--snapshots: rendering unavailable (built without OSMesa)");
#endif
  }

  // Run (SIGINT/SIGTERM stop it at the next control step, and nothing is written), then build
  // the complete output in a staging folder beside DIR and swap it in last: a failure (a full
  // disk, a renderer error) leaves an older run's files as they were.
  const CancelScope cancel;
  eo.cancel = &cancel.flag();
  const EpisodeResult result = run_episode(scenario, eo);
  if (cancel.requested()) {
    std::cerr << "occnav: run interrupted; nothing written\n";
    return 130;
  }
  {
    StagedFolder stage(out, "run");
    const std::filesystem::path dir(stage.path());
    write_file_atomic((dir / "result.json").string(), result_to_json(result, scenario).dump(2) + "\n");
    write_file_atomic((dir / "trace.csv").string(), trace_to_csv(result.record));
    write_file_atomic((dir / "steps.json").string(), steps_json_text(result.record));
    std::vector<SnapshotFile> files;
    if (!o.snapshots.empty()) {
      // Drawn from the recorded steps after the run, so snapshots never change the episode.
      snap.out_dir = (dir / "snapshots").string();
      files = render_snapshots(scenario, result.record, snap);
    }
    const SignalsHeld held;  // the swap itself is not interrupted half-way
    stage.commit_entries({"result.json", "trace.csv", "steps.json", "snapshots"});
    for (const SnapshotFile& f : files)
      std::cerr << "snapshot " << (std::filesystem::path(out) / "snapshots" / std::filesystem::path(f.path).filename()).string()
                << " (" << f.reason << ")\n";
  }
  std::cout << summary_line(result) << " -> " << out << "\n";
  // A format 2 scene's `expect:` is a gate: a declared outcome that did not happen is exit 1 (the
  // output is written all the same; result.json's "expect" says the same).
  const std::vector<std::string> failures = expectation_failures(scenario, result);
  for (const std::string& f : failures)
    std::cerr << "occnav: " << o.scenario << ": expectation not met: " << f << "\n";
  return failures.empty() ? 0 : 1;
}

}  // namespace

Command make_run_command() {
  return {"run", [](CLI::App& app) -> std::function<int()> {
            auto o = std::make_shared<RunOptions>();
            CLI::App* sub = app.add_subcommand("run", "Run one episode; write result.json, trace.csv, steps.json");
            sub->add_option("scenario", o->scenario, "Scenario YAML file")->required();
            sub->add_option("--planner,-p", o->planner, "Registered planner name (see `occnav planners`)")->required();
            sub->add_option("--set", o->sets, "Planner parameter override planner.KEY=VALUE (repeatable)")
                ->allow_extra_args(false);
            sub->add_option("--seed", o->seed, "Episode seed (replaces the scenario's)")
                ->check(seed_validator());
            sub->add_option("--out,-o", o->out, "Output folder (default out/<scenario>-<planner>-<seed>)");
            sub->add_flag("--force", o->force, "Write into an existing non-empty output folder");
            sub->add_option("--wall-clock-limit", o->wall_clock_limit,
                            "Stop the episode with an error status after this many seconds (0: none)")
                ->check(CLI::NonNegativeNumber);
            sub->add_option("--snapshots", o->snapshots,
                            "Also write PNG snapshots into DIR/snapshots: times in s (8,10,13,17) or 'events'");
            return [o] { return run(*o); };
          }};
}

}  // namespace occnav::cli
