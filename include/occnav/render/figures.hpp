// Figures made with external tools, always called without a shell (an argument vector through
// posix_spawn): the paper's Fig. 4 with gnuplot, and episode videos with ffmpeg.
#pragma once

#include <string>
#include <vector>

#include "occnav/episode/record.hpp"
#include "occnav/render/renderer.hpp"
#include "occnav/scenario/scenario.hpp"

namespace occnav {

// One planner's curve on Fig. 4.
struct VelocitySeries {
  std::string label;                 // legend text, e.g. "CMPC"
  std::vector<TraceRow> trace;       // t, v_lon, v_lat are plotted
};

struct VelocityFigureOptions {
  std::string png_path;              // raster output ("" for none)
  std::string vector_path;           // .svg or .pdf ("" for none)
  int width_px = 1200;               // PNG size, px (the vector output has the same aspect)
  int height_px = 800;
  std::string title;                 // "" for none
  std::string event_label = "hidden mover appears";
};

// Fig. 4: longitudinal (top) and lateral (bottom) velocity against time, one curve per series,
// a dashed vertical line at each event time. Throws RenderUnavailable when gnuplot is not on
// PATH, InputError when gnuplot fails (its message included) or nothing is asked for.
void write_velocity_figure(const std::vector<VelocitySeries>& series, const std::vector<double>& event_times,
                           const VelocityFigureOptions& options);

// Times a hidden mover (obstacle with a lateral motion) is first seen in `record`, s.
std::vector<double> hidden_mover_appearances(const Scenario& scenario, const EpisodeRecord& record);

struct VideoOptions {
  std::string path;                  // output file, e.g. episode.mp4
  double fps = 10.0;                 // frames per second of the video (the control rate plays at 1×)
  int every = 1;                     // use every n-th recorded step
  RenderOptions render;
};

// True when `program` is an executable on PATH.
bool program_on_path(const std::string& program);

// Renders every `every`-th recorded step into a temporary folder and assembles them with ffmpeg
// (H.264, yuv420p). Throws RenderUnavailable when ffmpeg is not on PATH or the build has no
// renderer (checked before any frame is drawn), InputError when ffmpeg fails.
void write_episode_video(const Scenario& scenario, const EpisodeRecord& record, const VideoOptions& options);

}  // namespace occnav
