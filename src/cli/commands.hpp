// The occnav command line. Each subcommand lives in its own file cmd_<name>.cpp and registers
// itself here; main.cpp is the only place that turns errors into exit codes:
//   0 success (a collision is a result, not an error), 1 a regression found by `check`,
//   2 bad input (file, key, value named in the message), 3 an internal error.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace occnav::cli {

// A seed as written: decimal digits only, at most 18446744073709551615 (2^64 − 1). CLI11 alone
// would wrap "-1" and saturate "1e23" or "2^64" to the largest value; this check refuses them
// (exit 2, naming the option and the value) before any conversion.
inline CLI::Validator seed_validator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        if (text.empty() || text.size() > 20 || text.find_first_not_of("0123456789") != std::string::npos)
          return "seed '" + text + "' is not a whole number in [0, 18446744073709551615] (decimal digits only)";
        if (text.size() == 20 && text > "18446744073709551615")
          return "seed '" + text + "' is above 18446744073709551615 (2^64 - 1)";
        return "";
      },
      "UINT64");
}

// A subcommand: `add` declares its options on `app` and returns the action run when chosen;
// the action returns the exit code.
struct Command {
  std::string name;
  std::function<std::function<int()>(CLI::App& app)> add;
};

// Every subcommand, in the order `occnav --help` lists them. Each cmd_<name>.cpp defines one
// `Command make_<name>_command()`; commands.cpp lists them.
std::vector<Command> all_commands();

}  // namespace occnav::cli
