// `occnav check RESULTS --baseline baselines/NAME.json [--junit FILE]`: the regression gate.
// Exit 1 on a regression, 0 otherwise. `--update` writes the baseline from RESULTS instead
// (keeping the rules of an existing baseline file).
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "output_staging.hpp"
#include "occnav/episode/result_io.hpp"
#include "occnav/report/check.hpp"

namespace occnav::cli {

namespace {

struct CheckArgs {
  std::string results, baseline, junit;
  bool update = false, verbose = false, force = false;
};

int check(const CheckArgs& a) {
  check_not_an_input(a.baseline, {a.results}, "--baseline");
  if (!a.junit.empty()) {
    // The JUnit file is an output: never the baseline or the results, never replaced without --force.
    check_not_an_input(a.junit, {a.results, a.baseline}, "--junit");
    check_replace(a.junit, a.force, "--junit");
  }
  const ResultsDb db = ResultsDb::open_existing(a.results);
  if (a.update) {
    std::vector<MetricRule> rules = default_rules();
    std::error_code ec;
    if (std::filesystem::exists(a.baseline, ec)) rules = baseline_rules(load_baseline(a.baseline), a.baseline);
    write_file_atomic(a.baseline, make_baseline(db, rules).dump(2) + "\n");
    std::cout << "wrote baseline " << a.baseline << " from " << a.results << " (" << db.episodes().size()
              << " episodes)\n";
    return 0;
  }
  const auto baseline = load_baseline(a.baseline);
  const CheckReport rep = check_results(db, baseline, a.baseline);
  std::cout << format_check(rep, a.verbose);
  if (!a.junit.empty()) write_file_atomic(a.junit, check_junit(rep, db.suite_name()));
  return rep.regressions ? 1 : 0;
}

}  // namespace

Command make_check_command() {
  return {"check", [](CLI::App& app) -> std::function<int()> {
            auto a = std::make_shared<CheckArgs>();
            CLI::App* sub = app.add_subcommand("check", "Compare results with a baseline; exit 1 on a regression");
            sub->add_option("results", a->results, "Results database")->required();
            sub->add_option("--baseline", a->baseline, "Baseline JSON (baselines/NAME.json)")->required();
            sub->add_option("--junit", a->junit, "Also write JUnit XML here");
            sub->add_flag("--update", a->update, "Write the baseline from the results instead of checking");
            sub->add_flag("--verbose,-v", a->verbose, "List every comparison, not only groups and changes");
            sub->add_flag("--force", a->force, "Replace an existing --junit file");
            return [a] { return check(*a); };
          }};
}

}  // namespace occnav::cli
