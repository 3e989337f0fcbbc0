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
