// `occnav compare SCENARIO [--planner A,B] [--seed N]`: one episode per planner (every
// registered one unless listed) on the scenario, printed as a Markdown table. Writes nothing.
#include <cstdint>
#include <iostream>
#include <memory>
#include <optional>

#include "cli_common.hpp"
#include "commands.hpp"
#include "occnav/planners/registry.hpp"
#include "occnav/scenario/loader.hpp"

namespace occnav::cli {

namespace {

struct CompareOptions {
  std::string scenario;
  std::vector<std::string> planners;
  std::optional<std::uint64_t> seed;
};

int compare(const CompareOptions& o) {
  // Validate the scenario and every planner name before running anything.
  const Scenario scenario = load_scenario_file(o.scenario);
  std::vector<std::string> names = o.planners;
  if (names.empty())
    for (const auto& info : planner_registry()) names.push_back(info.name);
  std::vector<ParamSet> params;
  for (const auto& n : names) params.push_back(resolve_params(n, scenario, {}));

  const std::uint64_t seed = o.seed.value_or(scenario.seed);
  std::cout << "Scenario `" << scenario.name << "` (" << o.scenario << "), seed " << seed << "\n\n";
  std::cout << "| planner | collision | success | lat_vel_range (m/s) | peak_lat_acc (m/s²) | solve_ms_mean | "
               "solve_ms_p50 | solve_ms_p99 | fallbacks |\n";
  std::cout << "|---|---|---|---:|---:|---:|---:|---:|---:|\n";
  std::vector<std::string> notes;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& n = names[i];
    EpisodeOptions eo;
    eo.planner = n;
    eo.params = params[i];
    eo.seed = o.seed;
    const EpisodeResult r = run_episode(scenario, eo);
    const EpisodeMetrics& m = r.metrics;
    std::cout << "| " << n << " | " << collision_text(m) << " | " << (m.success ? "yes" : "no") << " | "
              << fmt(m.lat_vel_range) << " | " << fmt(m.peak_lat_acc) << " | " << fmt(m.solve_ms_mean) << " | "
              << fmt(m.solve_ms_p50) << " | " << fmt(m.solve_ms_p99) << " | " << m.fallback_count << " |\n"
              << std::flush;
    if (r.status != "ok") notes.push_back(n + ": " + r.status);
  }
  for (const auto& note : notes) std::cout << "\n" << note;
  if (!notes.empty()) std::cout << "\n";
  return 0;
}

}  // namespace

Command make_compare_command() {
  return {"compare", [](CLI::App& app) -> std::function<int()> {
            auto o = std::make_shared<CompareOptions>();
            CLI::App* sub = app.add_subcommand("compare", "Run planners on one scenario; print a Markdown table");
            sub->add_option("scenario", o->scenario, "Scenario YAML file")->required();
            sub->add_option("--planner,-p", o->planners, "Planners to run, comma separated (default: all)")
                ->delimiter(',');
            sub->add_option("--seed", o->seed, "Episode seed (replaces the scenario's)")
                ->check(seed_validator());
            return [o] { return compare(*o); };
          }};
}

}  // namespace occnav::cli
