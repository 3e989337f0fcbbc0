// `occnav validate FILE...`: loads and checks each scenario file without running it. Prints
// "FILE: ok" or the error (which names file, line, key and value); exit 2 if any file is bad.
#include <exception>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "occnav/core/error.hpp"
#include "occnav/scenario/loader.hpp"

namespace occnav::cli {

namespace {

int validate(const std::vector<std::string>& files) {
  int bad = 0;
  for (const auto& f : files) {
    try {
      load_scenario_file(f);
      std::cout << f << ": ok\n";
    } catch (const InputError& e) {
      ++bad;
      std::cout << std::flush;
      std::cerr << "occnav: error: " << e.what() << "\n";
    } catch (const std::exception& e) {  // a loader gap must still name the file, not crash
      ++bad;
      std::cout << std::flush;
      std::cerr << "occnav: error: " << f << ": " << e.what() << "\n";
    }
  }
  return bad ? 2 : 0;
}

}  // namespace

Command make_validate_command() {
  return {"validate", [](CLI::App& app) -> std::function<int()> {
            auto files = std::make_shared<std::vector<std::string>>();
            CLI::App* sub = app.add_subcommand("validate", "Check scenario files without running them");
            sub->add_option("files", *files, "Scenario YAML files")->required();
            return [files] { return validate(*files); };
          }};
}

}  // namespace occnav::cli
