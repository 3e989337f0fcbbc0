// Writing an episode's outputs: result.json (metrics, resolved configuration, seed, versions,
// machine) and trace.csv; and reading them back (for rendering and checks).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "occnav/episode/episode.hpp"

namespace occnav {

// Build and machine facts for manifests: occnav version, git commit, build type, compiler, CPU.
nlohmann::json build_info();
// result.json content.
nlohmann::json result_to_json(const EpisodeResult& r, const Scenario& scenario);
// trace.csv content (header line first).
std::string trace_to_csv(const EpisodeRecord& record);
// Recorded steps (for `occnav render`) as JSON, and back. Reading checks the format version
// ("occnav-steps-1"), the shape of every entry, that every number is finite and within ±1e9 and
// that times do not decrease; InputError (naming the step and key) otherwise.
inline constexpr const char* kStepsFormat = "occnav-steps-1";
inline constexpr double kMaxRecordedMagnitude = 1e9;
nlohmann::json steps_to_json(const EpisodeRecord& record);
// The same document as steps_to_json(record).dump() + "\n" means, written directly as text
// without building the tree (one step a line; equal to the tree once parsed, number for number).
std::string steps_json_text(const EpisodeRecord& record);
std::vector<RecordedStep> steps_from_json(const nlohmann::json& j);
// Writes `content` to `path` atomically (temporary file in the same folder, then rename).
void write_file_atomic(const std::string& path, const std::string& content);
// Copies the finished file `from` to `to` the same way (a temporary beside `to`, then a rename):
// `to` is either its old content or the complete new one, never a partial file.
void install_file_atomic(const std::string& from, const std::string& to);

// What `occnav render` reads of a result.json to draw it on `scenario`: the legend label
// (planner.paper_name, else planner.name, else `fallback_label`) and the events. The result must
// be of that scenario (its name and obstacle count) and every event's kind and obstacle index
// valid; InputError naming `file` (and `scenario_file`) otherwise, never another exception.
struct ResultForDrawing {
  std::string label;
  std::vector<EpisodeEvent> events;
};
ResultForDrawing result_for_drawing(const nlohmann::json& result, const Scenario& scenario, const std::string& file,
                                    const std::string& scenario_file, const std::string& fallback_label);

}  // namespace occnav
