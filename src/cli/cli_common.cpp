#include "cli_common.hpp"

#include <filesystem>

#include "occnav/core/error.hpp"
#include "occnav/core/format.hpp"

namespace occnav::cli {

std::vector<std::pair<std::string, std::string>> parse_set_options(const std::vector<std::string>& args) {
  static const std::string kPrefix = "planner.";
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& a : args) {
    const auto eq = a.find('=');
    if (eq == std::string::npos)
      throw InputError("--set '" + a + "': expected planner.KEY=VALUE");
    const std::string key = a.substr(0, eq);
    if (key.rfind(kPrefix, 0) != 0 || key.size() == kPrefix.size())
      throw InputError("--set key '" + key + "' must start with 'planner.' (e.g. --set planner.lookahead=2)");
    out.emplace_back(key.substr(kPrefix.size()), a.substr(eq + 1));
  }
  return out;
}

std::string fmt(double x, int digits) { return format_fixed(x, digits); }

std::string collision_text(const EpisodeMetrics& m) {
  if (!m.collision) return "no";
  return "yes (t=" + fmt(m.first_collision_t, 2) + " s, " +
         (m.first_collision_obstacle.empty() ? std::string("?") : m.first_collision_obstacle) + ")";
}

std::string summary_line(const EpisodeResult& r) {
  const EpisodeMetrics& m = r.metrics;
  std::string s = r.planner + ": collision " + collision_text(m) + ", success " + (m.success ? "yes" : "no") +
                  ", time_to_goal " + (m.success ? fmt(m.time_to_goal, 2) + " s" : std::string("-")) +
                  ", lat_vel_range " + fmt(m.lat_vel_range) + " m/s" + ", peak_lat_acc " + fmt(m.peak_lat_acc) +
                  " m/s^2" + ", solve_ms p50 " + fmt(m.solve_ms_p50) + " p99 " + fmt(m.solve_ms_p99);
  if (r.status != "ok") s += ", status " + r.status;
  return s;
}

void check_output_dir(const std::string& dir, bool force) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (!fs::exists(st)) return;
  if (!fs::is_directory(st)) throw InputError("output path '" + dir + "' exists and is not a folder");
  if (!force && !fs::is_empty(dir, ec))
    throw InputError("output folder '" + dir + "' exists and is not empty (use --force to overwrite)");
}

}  // namespace occnav::cli
