// `occnav reproduce [--quick] [--out DIR]`: the paper's Tables I and II from one command —
// runs scenarios/suites/paper-table{1,2}.yaml on scenarios/paper.yaml and on 100 generated
// scenes (10 with --quick), writes the tables in every format and REPORT.md into DIR.
#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "occnav/sweep/reproduce.hpp"

namespace occnav::cli {

std::function<void(const SweepProgress&)> make_progress_printer(const std::string& label);  // cmd_sweep.cpp

namespace {

struct ReproduceArgs {
  bool quick = false, force = false, resume = false, quiet = false;
  std::string out = "results", suites;
  int jobs = 0;
};

}  // namespace

Command make_reproduce_command() {
  return {"reproduce", [](CLI::App& app) -> std::function<int()> {
            auto a = std::make_shared<ReproduceArgs>();
            CLI::App* sub = app.add_subcommand("reproduce", "Reproduce the paper's Tables I and II into results/");
            sub->add_flag("--quick", a->quick, "10 generated scenes instead of 100");
            sub->add_option("--out", a->out, "Output folder (default results)");
            sub->add_option("--suites", a->suites, "Folder with paper-table1.yaml and paper-table2.yaml");
            sub->add_option("--jobs,-j", a->jobs, "Worker threads (0: all cores)")->check(CLI::Range(0, 1024));
            sub->add_flag("--force", a->force, "Write into a non-empty folder not made by reproduce");
            sub->add_flag("--resume", a->resume, "Keep finished episodes of an earlier run");
            sub->add_flag("--quiet,-q", a->quiet, "No progress output");
            return [a] {
              ReproduceOptions o;
              o.quick = a->quick;
              o.out_dir = a->out;
              o.suites_dir = a->suites;
              o.jobs = a->jobs;
              o.force = a->force;
              o.resume = a->resume;
              o.log = [](const std::string& m) { std::cerr << "reproduce: " << m << "\n"; };
              if (!a->quiet) o.on_progress = make_progress_printer("reproduce");
              const ReproduceResult r = reproduce(o);
              std::cout << r.summary_text;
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
