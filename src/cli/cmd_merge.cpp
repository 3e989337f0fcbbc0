// `occnav merge OUT DB...`: merges shard databases of one suite into OUT (refuses shards of
// different suites; OUT must not exist unless --force).
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "occnav/sweep/results_db.hpp"

namespace occnav::cli {

Command make_merge_command() {
  return {"merge", [](CLI::App& app) -> std::function<int()> {
            auto out = std::make_shared<std::string>();
            auto inputs = std::make_shared<std::vector<std::string>>();
            auto force = std::make_shared<bool>(false);
            CLI::App* sub = app.add_subcommand("merge", "Merge shard results databases of one suite");
            sub->add_option("out", *out, "Merged database to write")->required();
            sub->add_option("dbs", *inputs, "Shard databases")->required();
            sub->add_flag("--force", *force, "Replace OUT when it exists");
            return [out, inputs, force] {
              const std::size_t n = merge_databases(*out, *inputs, *force);
              std::printf("merged %zu database(s) into %s: %zu episodes\n", inputs->size(), out->c_str(), n);
              return 0;
            };
          }};
}

}  // namespace occnav::cli
