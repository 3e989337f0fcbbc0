// Snapshots of a recorded episode: PNG files at chosen times or at the episode's events (first
// sight of each hidden mover, a collision, the closest approach). Needs EpisodeRecord::steps,
// i.e. an episode run with EpisodeOptions::record_steps, or steps read back from steps.json.
#pragma once

#include <string>
#include <vector>

#include "occnav/episode/record.hpp"
#include "occnav/render/renderer.hpp"
#include "occnav/scenario/scenario.hpp"

namespace occnav {

struct SnapshotOptions {
  std::vector<double> times;         // s; each uses the last recorded step at or before it
  bool events = false;               // add the event moments (event_snapshot_times)
  std::string out_dir = ".";         // created when missing
  std::string prefix = "snapshot";   // files are <out_dir>/<prefix>_t<ttt.tt>.png
  RenderOptions render;
};

struct SnapshotFile {
  double t = 0.0;                    // time of the step drawn, s
  std::string path;
  std::string reason;                // "t=8" or the event ("first_seen box_3", ...)
};

// Renders the requested snapshots and returns the files written, in time order. Throws
// RenderUnavailable when the build has no renderer, InputError when the record has no steps
// or a directory cannot be created.
std::vector<SnapshotFile> render_snapshots(const Scenario& scenario, const EpisodeRecord& record,
                                           const SnapshotOptions& options);

// The moments worth a snapshot: the first sight of each hidden mover (an obstacle with a lateral
// motion), the first collision and the closest approach, each with a short reason.
struct SnapshotMoment {
  double t = 0.0;
  std::string reason;
};
std::vector<SnapshotMoment> event_snapshot_times(const Scenario& scenario, const EpisodeRecord& record);

// Index of the last step with t ≤ `t` (the first step when `t` is earlier), -1 when no steps.
int step_index_at(const EpisodeRecord& record, double t);
// Robot positions up to and including step `index` (from the trace when it covers it, else from
// the steps).
std::vector<Vec2> driven_path_until(const EpisodeRecord& record, int index);

// Renders step `index` of `record` with `renderer` and writes it to `path` (PNG).
void render_step_png(Renderer& renderer, const Scenario& scenario, const EpisodeRecord& record, int index,
                     const RenderOptions& options, const std::string& path);

// Parses "8,10,13,17" (seconds) into times; throws InputError naming the bad item.
std::vector<double> parse_time_list(const std::string& text);
// Parses "1024x768"; throws InputError for a malformed or out-of-range size (16..8192 px).
void parse_image_size(const std::string& text, int& width, int& height);

}  // namespace occnav
