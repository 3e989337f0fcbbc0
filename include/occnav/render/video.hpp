// Episode videos: every recorded step drawn as in the snapshots, the raw RGBA frames fed to
// ffmpeg through a pipe (an argument vector through posix_spawn, never a shell), encoded as
// H.264 in yuv420p for .mp4/.mkv/.mov. The file is written beside the target and renamed over it
// when ffmpeg has succeeded, so a failed encode leaves no half-written video.
#pragma once

#include <string>

#include "occnav/episode/record.hpp"
#include "occnav/render/renderer.hpp"
#include "occnav/scenario/scenario.hpp"

namespace occnav {

struct VideoOptions {
  std::string path;                  // output file, e.g. episode.mp4
  double fps = 10.0;                 // frames per second of the video (the control rate plays at 1×)
  int every = 1;                     // use every n-th recorded step
  RenderOptions render;
};

struct VideoInfo {
  int frames = 0;                    // frames written to ffmpeg
  double duration_s = 0.0;           // frames / fps
};

// True when `program` is an executable on PATH.
bool program_on_path(const std::string& program);

// Renders every `every`-th recorded step and encodes them. Throws RenderUnavailable when ffmpeg is
// not on PATH or the build has no renderer (checked before any frame is drawn), InputError when
// the options are bad, there are no steps or ffmpeg fails (its message included).
VideoInfo write_episode_video(const Scenario& scenario, const EpisodeRecord& record, const VideoOptions& options);

}  // namespace occnav
