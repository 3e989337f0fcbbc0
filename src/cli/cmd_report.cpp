// `occnav report DIR`: writes DIR/report.html, one self-contained page (no network): for a
// reproduce folder the tables beside the paper's, the claim verdicts, Fig. 4, the distributions
// and the replays; for a folder written by `occnav run`, that episode's replay.
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "occnav/report/html_report.hpp"

namespace occnav::cli {

Command make_report_command() {
  return {"report", [](CLI::App& app) -> std::function<int()> {
            auto dir = std::make_shared<std::string>();
            CLI::App* sub = app.add_subcommand(
                "report", "Write DIR/report.html: tables, claims, figures and episode replays in one offline page");
            sub->add_option("dir", *dir, "A folder written by `occnav reproduce`, `occnav sweep --out` or `occnav run`")
                ->required();
            return [dir] {
              std::cout << "wrote " << write_report(*dir) << "\n";
              return 0;
            };
          }};
}

}  // namespace occnav::cli
