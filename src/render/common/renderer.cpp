#include "occnav/render/renderer.hpp"

#include <string>

namespace occnav {

namespace {

void check_size(int w, int h) {
  if (w < 16 || h < 16 || w > 8192 || h > 8192)
    throw InputError("image size " + std::to_string(w) + "x" + std::to_string(h) +
                     " px is out of range (16..8192 px a side)");
}

}  // namespace

Image Renderer::render(const SnapshotScene& scene, const RenderOptions& options) {
  check_size(options.width, options.height);
  if (options.view && !(options.view->width > 0.0 && std::isfinite(options.view->width)))
    throw InputError("view window width must be a positive number of metres");
  if (!(options.follow_extent > 0.0)) throw InputError("follow extent must be a positive number of metres");
  if (!available()) throw RenderUnavailable(description());
  return do_rasterize(compose_snapshot(scene, options));
}

Image Renderer::rasterize(const DrawList& list) {
  check_size(list.width(), list.height());
  if (!available()) throw RenderUnavailable(description());
  return do_rasterize(list);
}

}  // namespace occnav
