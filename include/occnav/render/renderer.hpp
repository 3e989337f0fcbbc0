// Off-screen top-down rendering of a recorded step, in the style of the paper's Fig. 3: the robot
// (orange rectangle, black wheels, front wheels steered, velocity arrow), visible obstacles dark
// grey and hidden ones light grey, occluded regions shaded, risk regions as translucent circles
// per branch, each branch's trajectory in its own colour with the consensus segment green, the
// guidance path, the driven path, a scale bar, the time and a legend.
//
// The Renderer interface hides the back end: with OSMesa (OCCNAV_HAVE_OSMESA) it rasterises with
// llvmpipe into a 4× multisampled framebuffer; without it, make_renderer() returns a stub whose
// available() is false and whose render() throws RenderUnavailable. All OSMesa renderers of a
// process share one GL context, created on the first render and reused (docs/DESIGN.md §6); render()
// may be called from any thread (calls are serialised).
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string>

#include "occnav/core/error.hpp"
#include "occnav/episode/record.hpp"
#include "occnav/render/draw_list.hpp"
#include "occnav/render/image.hpp"
#include "occnav/scenario/scenario.hpp"

namespace occnav {

// Rendering was asked for but this build or machine cannot do it (no OSMesa, no ffmpeg, no
// gnuplot). An InputError, so the CLI reports it and exits with code 2.
class RenderUnavailable : public InputError {
 public:
  explicit RenderUnavailable(const std::string& message) : InputError(message) {}
};

// The part of the world shown: a window centred at `center`, `width` metres wide (its height
// follows the image's aspect ratio).
struct ViewWindow {
  Vec2 center;
  double width = 12.0;  // m
};

struct RenderOptions {
  int width = 1024;                  // image width, px
  int height = 1024;                 // image height, px
  std::optional<ViewWindow> view;    // fixed window; empty: follow the robot
  double follow_extent = 12.0;       // when following: metres across the image's shorter side
  double follow_ahead = 0.2;         // when following: view centre this fraction of the extent
                                     //   ahead of the robot along the reference path
  double velocity_arrow_s = 1.0;     // the velocity arrow is the distance covered in this time, s
  double text_scale = 1.0;           // text and line widths relative to the default for the size
  bool legend = true;
  bool scale_bar = true;
  bool time_label = true;
  bool reference_path = true;        // the scenario's reference path, thin light grey
  bool grid = true;                  // faint 1 m grid
  bool obstacle_labels = true;       // the scenario's obstacle names on the boxes, where they fit
};

// One moment to draw.
struct SnapshotScene {
  const Scenario& scenario;          // robot footprint and wheelbase, reference path, goal
  const RecordedStep& step;          // robot, obstacles and plan at this moment
  std::span<const Vec2> driven_path; // robot positions up to this moment, oldest first
};

// Paper-style colours, shared by the renderer, the legend and the figures.
namespace palette {
inline constexpr Rgba kBackground{255, 255, 255, 255};
inline constexpr Rgba kRobot{245, 151, 35, 255};
inline constexpr Rgba kRobotEdge{120, 62, 0, 255};
inline constexpr Rgba kWheel{20, 20, 20, 255};
inline constexpr Rgba kVisibleObstacle{85, 85, 85, 255};
inline constexpr Rgba kHiddenObstacle{205, 205, 205, 255};
inline constexpr Rgba kConsensus{34, 160, 44, 255};
inline constexpr Rgba kGuidance{70, 70, 70, 255};
inline constexpr Rgba kDriven{25, 25, 25, 255};
inline constexpr Rgba kOccluded{110, 120, 150, 46};
// Colour of branch `i` (cycles after eight): blue, red, orange, purple, brown, pink, olive, cyan.
Rgba branch_color(int i);
}  // namespace palette

// The primitives of a snapshot, in pixels (what every back end rasterises).
DrawList compose_snapshot(const SnapshotScene& scene, const RenderOptions& options);

class Renderer {
 public:
  virtual ~Renderer() = default;

  // False for the stub of a build without OSMesa (or when no context could be created).
  virtual bool available() const = 0;
  // The back end ("OSMesa, llvmpipe, OpenGL 4.5 ...") or why rendering is unavailable.
  virtual std::string description() const = 0;

  // Draws one moment. Throws RenderUnavailable from the stub, InputError for a bad size.
  Image render(const SnapshotScene& scene, const RenderOptions& options);
  // Rasterises an already composed draw list.
  Image rasterize(const DrawList& list);

 protected:
  virtual Image do_rasterize(const DrawList& list) = 0;
};

// The best renderer of this build: OSMesa when built with it, else the stub.
std::unique_ptr<Renderer> make_renderer();

}  // namespace occnav
