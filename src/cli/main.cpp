// occnav: simulate a car-like robot in occluded, obstacle-dense places and benchmark planners.
#include <cstdio>
#include <exception>
#include <iostream>

#include "commands.hpp"
#include "occnav/core/build_commit.hpp"
#include "occnav/core/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"occnav — occlusion-aware motion planning benchmark (CMPC and baselines)", "occnav"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(OCCNAV_VERSION) + " (" + occnav::build_git_commit() + ")");
  std::function<int()> action;
  for (const auto& cmd : occnav::cli::all_commands()) {
    // `add` creates the subcommand `cmd.name` on `app` and returns what running it does.
    auto run = cmd.add(app);
    app.get_subcommand(cmd.name)->callback([&action, run] { action = run; });
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    return action ? action() : 2;
  } catch (const occnav::InputError& e) {
    std::cerr << "occnav: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "occnav: internal error: " << e.what() << "\n";
    return 3;
  }
}
