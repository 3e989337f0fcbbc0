// `occnav validate FILE...`: loads and checks each scenario or suite file without running it.
// Prints "FILE: ok" or the error (which names file, line, key and value); exit 2 if any file is bad.
// A file whose top level is a map with both `planners:` and `scenarios:` keys is a suite: it is
// loaded and expanded (planners, parameters, grid and every scenario file it names are checked);
// anything else is read as a scenario.
#include <exception>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "occnav/core/error.hpp"
#include "occnav/scenario/loader.hpp"
#include "occnav/scenario/yaml_reader.hpp"
#include "occnav/sweep/suite.hpp"

namespace occnav::cli {

namespace {

// True when `text` parses as YAML whose top level is a map with `planners` and `scenarios`
// (a suite); false for anything else, including text that does not parse (the scenario loader
// then reports the error).
bool looks_like_suite(const std::string& text, const std::string& file) {
  try {
    const YamlDocument doc = parse_yaml_text(text, file);
    const YamlValue root = doc.root();
    return root.is_map() && root.find("planners") && root.find("scenarios");
  } catch (const InputError&) {
    return false;
  }
}

int validate(const std::vector<std::string>& files) {
  int bad = 0;
  for (const auto& f : files) {
    try {
      const std::string text = read_input_file(f);
      if (looks_like_suite(text, f)) {
        // The checks a sweep makes before it runs (identify_suite), without expanding the cases.
        const Suite suite = load_suite_text(text, f);
        const SuiteCases cases(suite);
        const SuiteIdentity identity = identify_suite(cases);
        std::cout << f << ": ok (suite, " << cases.size() << " cases"
                  << (identity.every_case_resolved ? "" : "; checked per scene source, planner and grid value") << ")\n";
      } else {
        load_scenario_text(text, f);
        std::cout << f << ": ok\n";
      }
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
            CLI::App* sub = app.add_subcommand("validate", "Check scenario or suite files without running them");
            sub->add_option("files", *files, "Scenario or suite YAML files")->required();
            return [files] { return validate(*files); };
          }};
}

}  // namespace occnav::cli
