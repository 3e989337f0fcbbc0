// The renderer of a build without OSMesa (MuJoCo's render/noop): it builds and links, and says
// that rendering is unavailable.
#include "occnav/render/renderer.hpp"

namespace occnav {

namespace {

class NoopRenderer final : public Renderer {
 public:
  bool available() const override { return false; }
  std::string description() const override { return "rendering unavailable (built without OSMesa)"; }

 protected:
  Image do_rasterize(const DrawList&) override { throw RenderUnavailable(description()); }
};

}  // namespace

std::unique_ptr<Renderer> make_renderer() { return std::make_unique<NoopRenderer>(); }

}  // namespace occnav
