// Figures made with external tools, always called without a shell (an argument vector through
// posix_spawn): the paper's Fig. 4 with gnuplot (episode videos: video.hpp).
#pragma once

#include <string>
#include <vector>

#include "occnav/episode/record.hpp"
#include "occnav/render/renderer.hpp"
#include "occnav/render/video.hpp"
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

}  // namespace occnav
