// Episode videos: frames rendered in memory and piped to ffmpeg as raw RGBA.
#include "occnav/render/video.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "occnav/render/snapshot.hpp"
#include "occnav/core/process.hpp"

namespace occnav {

bool program_on_path(const std::string& program) { return !find_program(program).empty(); }

VideoInfo write_episode_video(const Scenario& scenario, const EpisodeRecord& record, const VideoOptions& o) {
  if (o.path.empty()) throw InputError("video: no output path");
  if (!(o.fps > 0.0) || o.every < 1) throw InputError("video: fps must be > 0 and every ≥ 1");
  if (!program_on_path("ffmpeg"))
    throw RenderUnavailable("video unavailable: ffmpeg is not on PATH (Debian: apt-get install ffmpeg)");
  auto renderer = make_renderer();
  if (!renderer->available()) throw RenderUnavailable(renderer->description());
  if (record.steps.empty()) throw InputError("video: no recorded steps to render");

  // The first frame fixes the size ffmpeg is told; H.264 in yuv420p needs even sizes (padded).
  const auto frame = [&](int i) {
    const std::vector<Vec2> driven = driven_path_until(record, i);
    return renderer->render(SnapshotScene{scenario, record.steps[i], driven}, o.render);
  };
  Image first = frame(0);
  const int width = first.width, height = first.height;
  std::string ext = std::filesystem::path(o.path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  // Encoded beside the target under a temporary name with the same extension (ffmpeg picks the
  // container from it), renamed over the target on success.
  const std::string tmp = o.path + ".tmp." + std::to_string(static_cast<long>(::getpid())) + ext;
  char fps[32], size[32];
  std::snprintf(fps, sizeof fps, "%g", o.fps);
  std::snprintf(size, sizeof size, "%dx%d", width, height);
  std::vector<std::string> argv = {"ffmpeg", "-hide_banner", "-loglevel", "error", "-nostdin", "-y",
                                   "-f", "rawvideo", "-pix_fmt", "rgba", "-video_size", size, "-framerate", fps,
                                   "-i", "pipe:0", "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2"};
  if (ext == ".mp4" || ext == ".mkv" || ext == ".mov")
    argv.insert(argv.end(), {"-c:v", "libx264", "-pix_fmt", "yuv420p"});
  if (ext == ".mp4" || ext == ".mov") argv.insert(argv.end(), {"-movflags", "+faststart"});
  // "file:" so that ffmpeg reads no protocol or device name into the user's path.
  argv.push_back("file:" + tmp);

  VideoInfo info;
  ProcessResult r;
  bool fed = true;
  {
    SpawnOptions spawn;
    spawn.stdin_pipe = true;
    spawn.stdout_to = SpawnOptions::Output::capture;
    spawn.stderr_to = SpawnOptions::Output::merge;
    Process ffmpeg(argv, spawn);
    if (!ffmpeg.started()) throw InputError(ffmpeg.error());
    for (int i = 0; i < static_cast<int>(record.steps.size()) && fed; i += o.every) {
      const Image img = i == 0 ? std::move(first) : frame(i);
      if (img.width != width || img.height != height) break;  // cannot happen: one RenderOptions
      fed = ffmpeg.write(img.rgba.data(), img.rgba.size());
      if (fed) ++info.frames;
    }
    r = ffmpeg.wait();
  }
  if (r.exit_code != 0 || !fed) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw InputError("ffmpeg failed writing '" + o.path + "' (exit " + std::to_string(r.exit_code) + "): " + output_tail(r.out));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, o.path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw InputError("cannot write '" + o.path + "': " + ec.message());
  }
  info.duration_s = info.frames / o.fps;
  return info;
}

}  // namespace occnav
