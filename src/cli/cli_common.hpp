// Helpers shared by the subcommands: `--set` parsing, number formatting, the one-line summary
// of an episode, and output-folder checks. Only the CLI prints; these build strings.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "occnav/episode/episode.hpp"

namespace occnav::cli {

// Parses `--set planner.KEY=VALUE` arguments into (KEY, VALUE) pairs. Throws InputError naming
// the argument when it has no '=' or its key does not start with "planner.".
std::vector<std::pair<std::string, std::string>> parse_set_options(const std::vector<std::string>& args);

// A number with `digits` decimals (format_fixed: printf "%.*f", NaN as "nan").
std::string fmt(double x, int digits = 3);

// "yes (t=5.37 s, block_a)" or "no".
std::string collision_text(const EpisodeMetrics& m);

// One line: planner, collision (time, obstacle), success, time_to_goal, lat_vel_range,
// peak_lat_acc, solve_ms p50/p99, and the status when it is not "ok".
std::string summary_line(const EpisodeResult& r);

// Throws InputError unless `dir` is absent, an empty folder, or `force` is set (a folder with
// files in it is then reused). A path that exists and is not a folder is always an error.
void check_output_dir(const std::string& dir, bool force);

}  // namespace occnav::cli
