// `occnav import commonroad FILE.xml [--planning-problem ID] [--scale S] --out scene.yaml`:
// a CommonRoad scenario as a format 2 scenario file. The summary (counts, movers hidden at the
// start, everything not mapped) goes to stderr and into the file's opening comment block. The
// file is written whole (a temporary beside it, then a rename) or not at all.
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "occnav/episode/result_io.hpp"
#include "occnav/import/commonroad.hpp"
#include "occnav/scenario/loader.hpp"
#include "output_staging.hpp"

namespace occnav::cli {

namespace {

struct ImportArgs {
  std::string file;
  CommonRoadOptions options;
  std::vector<double> start, goal;
  std::string out;
  bool force = false;
};

int import_commonroad(const ImportArgs& a) {
  check_not_an_input(a.out, {a.file}, "--out");
  CommonRoadOptions options = a.options;
  if (!a.start.empty()) {
    if (a.start.size() != 3) throw InputError("--start: expected X,Y,THETA_DEG, got " + std::to_string(a.start.size()) + " numbers");
    options.start = Pose{{a.start[0], a.start[1]}, a.start[2] * kPi / 180.0};
  }
  if (!a.goal.empty()) {
    if (a.goal.size() != 2) throw InputError("--goal: expected X,Y, got " + std::to_string(a.goal.size()) + " numbers");
    options.goal = Vec2{a.goal[0], a.goal[1]};
  }
  std::error_code ec;
  if (std::filesystem::exists(a.out, ec) && !a.force) throw InputError(a.out + ": exists (use --force to replace it)");
  const CommonRoadImport imp = import_commonroad_file(a.file, options);
  const std::string yaml = commonroad_import_yaml(imp, std::filesystem::path(a.file).filename().string());
  // The text must load back as the same scene before anything is written.
  load_scenario_text(yaml, a.out);
  write_file_atomic(a.out, yaml);
  std::cerr << a.out << ": " << imp.scenario.name << ": " << imp.lanelets << " lanelets, " << imp.walls << " walls, "
            << imp.static_obstacles << " static obstacles, " << imp.movers << " movers; hidden at start: "
            << (imp.hidden_at_start.empty() ? std::string("none") : std::to_string(imp.hidden_at_start.size())) << "\n";
  for (const std::string& h : imp.hidden_at_start) std::cerr << "  hidden at start: " << h << "\n";
  for (const std::string& u : imp.unmapped) std::cerr << "  unmapped: " << u << "\n";
  for (const std::string& n : imp.notes) std::cerr << "  approximation: " << n << "\n";
  return 0;
}

}  // namespace

Command make_import_command() {
  return {"import", [](CLI::App& app) -> std::function<int()> {
            auto a = std::make_shared<ImportArgs>();
            CLI::App* sub = app.add_subcommand("import", "Convert a scenario of another format to an occnav scenario");
            sub->require_subcommand(1);
            CLI::App* cr = sub->add_subcommand("commonroad", "A CommonRoad XML file (2020a, 2018b) as a format 2 scenario");
            cr->add_option("file", a->file, "CommonRoad XML file")->required();
            cr->add_option("--planning-problem", a->options.planning_problem, "planningProblem id (default: the first)");
            cr->add_option("--scale", a->options.scale, "Multiply every length by S (default 1)")->check(CLI::PositiveNumber);
            cr->add_option("--wall-thickness", a->options.wall_thickness, "Thickness of lanelet-bound walls, m before scaling (default 1)")
                ->check(CLI::PositiveNumber);
            cr->add_option("--sensor-range", a->options.sensor_range, "Sensor range, m before scaling (default 50)")
                ->check(CLI::PositiveNumber);
            cr->add_option("--start", a->start, "Start X,Y,THETA_DEG for a file without a planning problem (m before scaling)")
                ->delimiter(',');
            cr->add_option("--goal", a->goal, "Goal X,Y for a file without a planning problem (m before scaling)")->delimiter(',');
            cr->add_option("--out,-o", a->out, "Scenario YAML to write")->required();
            cr->add_flag("--force", a->force, "Replace an existing file");
            return [a] { return import_commonroad(*a); };
          }};
}

}  // namespace occnav::cli
