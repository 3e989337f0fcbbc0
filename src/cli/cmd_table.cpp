// `occnav table DB --layout comparison|ablation [--format md|csv|tex|json]`: the paper's Table I
// or II from a results database, to stdout or --out FILE (written atomically: a temporary file,
// then a rename). An existing FILE is replaced only with --force.
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "output_staging.hpp"
#include "occnav/episode/result_io.hpp"
#include "occnav/report/robustness_table.hpp"
#include "occnav/report/table.hpp"

namespace occnav::cli {

namespace {

struct TableArgs {
  std::string db, layout = "comparison", format = "md", family, scenario, out;
  bool force = false;
};

}  // namespace

Command make_table_command() {
  return {"table", [](CLI::App& app) -> std::function<int()> {
            auto a = std::make_shared<TableArgs>();
            CLI::App* sub = app.add_subcommand("table", "Print the paper's tables from a results database");
            sub->add_option("db", a->db, "Results database")->required();
            sub->add_option("--layout", a->layout, "comparison (Table I), ablation (Table II) or robustness (goal, collisions, stalls, fallbacks)");
            sub->add_option("--format", a->format, "md, csv, tex or json");
            sub->add_option("--family", a->family, "Only this scenario family (crossing, corridor, or a scenario name)");
            sub->add_option("--scenario", a->scenario, "Only this scenario");
            sub->add_option("--out", a->out, "Write to this file instead of stdout");
            sub->add_flag("--force", a->force, "Replace an existing --out file");
            return [a] {
              const TableLayout layout = parse_table_layout(a->layout);
              const TableFormat format = parse_table_format(a->format);
              if (!a->out.empty()) {
                std::error_code ec;
                const auto st = std::filesystem::status(a->out, ec);
                if (std::filesystem::is_directory(st))
                  throw InputError("--out '" + a->out + "' is a folder; give a file name");
                if (std::filesystem::exists(st) && !a->force)
                  throw InputError("--out '" + a->out + "' exists (use --force to replace it)");
                check_not_an_input(a->out, {a->db}, "--out");
              }
              const ResultsDb db = ResultsDb::open_existing(a->db);
              const TableFilter filter{a->family, a->scenario};
              const std::string text =
                  layout == TableLayout::kRobustness
                      ? format_robustness_table(build_robustness_table(db.episodes(), filter), format)
                      : format_table(build_table(db.episodes(), layout, filter), format);
              if (a->out.empty()) std::cout << text;
              else write_file_atomic(a->out, text);
              return 0;
            };
          }};
}

}  // namespace occnav::cli
