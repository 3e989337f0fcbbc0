// The OSMesa back end: llvmpipe, compatibility-profile OpenGL, client-side vertex arrays, drawn
// into a 4× multisampled framebuffer object that is resolved (blit) into a single-sample one and
// read back. One context per process, created on first use and kept (docs/DESIGN.md §6: creation
// ≈ 40 ms, first frame ≈ 120 ms); calls are serialised by a mutex and the context is made current
// on the calling thread each time, so any thread may render.
//
// Built as its own module, loaded on first use (gl_module_abi.hpp says why); exceptions stay inside.
//
// Gotchas handled here (docs/DESIGN.md §6): only OSMesa is linked for GL symbols (never libGL);
// glFinish() before reading; GL rows come bottom first — the projection maps our y-down pixel
// rows onto GL rows 0..h-1 in order, so glReadPixels returns the top image row first, no flip.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <string>
#include <vector>

#include "../common/font.hpp"
#include "gl_module_abi.hpp"
#include "occnav/render/renderer.hpp"

namespace occnav {

namespace {

class GlContext {
 public:
  static GlContext& instance() {
    // Never destroyed: tearing down GL during static destruction gains nothing.
    static GlContext* context = new GlContext();
    return *context;
  }

  bool ok() const { return ok_; }
  const std::string& description() const { return description_; }

  Image draw(const DrawList& list) {
    std::lock_guard lock(mutex_);
    if (!ok_) throw RenderUnavailable(description_);
    if (!OSMesaMakeCurrent(ctx_, dummy_.data(), GL_UNSIGNED_BYTE, kDummySize, kDummySize))
      throw RenderUnavailable("OSMesaMakeCurrent failed");
    const int w = list.width(), h = list.height();
    ensure_framebuffers(w, h);

    // Draw into the multisampled target.
    glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
    glViewport(0, 0, w, h);
    const Rgba bg = list.background();
    glClearColor(bg.r / 255.0f, bg.g / 255.0f, bg.b / 255.0f, bg.a / 255.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, w, 0.0, h, -1.0, 1.0);  // pixel y (down) → GL row y: rows read back top first
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    const auto& vs = list.vertices();
    if (!vs.empty()) {
      constexpr GLsizei kStride = sizeof(DrawVertex);
      glEnableClientState(GL_VERTEX_ARRAY);
      glEnableClientState(GL_COLOR_ARRAY);
      glVertexPointer(2, GL_FLOAT, kStride, &vs[0].x);
      glColorPointer(4, GL_UNSIGNED_BYTE, kStride, &vs[0].color);
      glTexCoordPointer(2, GL_FLOAT, kStride, &vs[0].u);
      for (const DrawBatch& b : list.batches()) {
        if (b.text) {
          glEnable(GL_TEXTURE_2D);
          glBindTexture(GL_TEXTURE_2D, font_texture_);
          glEnableClientState(GL_TEXTURE_COORD_ARRAY);
        }
        glDrawArrays(GL_TRIANGLES, static_cast<GLint>(b.first), static_cast<GLsizei>(b.count));
        if (b.text) {
          glDisableClientState(GL_TEXTURE_COORD_ARRAY);
          glDisable(GL_TEXTURE_2D);
        }
      }
      glDisableClientState(GL_COLOR_ARRAY);
      glDisableClientState(GL_VERTEX_ARRAY);
    }

    // Resolve the samples and read the pixels back.
    glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    Image image;
    image.width = w;
    image.height = h;
    image.rgba.resize(static_cast<std::size_t>(w) * h * 4);
    glFinish();
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (const GLenum err = glGetError(); err != GL_NO_ERROR)
      throw InternalError("OpenGL error 0x" + to_hex(err) + " while rendering");
    return image;
  }

 private:
  static constexpr int kDummySize = 16;  // the context's own framebuffer; we draw into FBOs

  GlContext() : dummy_(kDummySize * kDummySize * 4) {
    // llvmpipe rasterises in the calling thread, unless the user says otherwise. Its worker
    // threads are joined by Mesa's own exit handler, which now and then deadlocks on their
    // barrier (seen: `occnav render` hung after printing its exit-2 error, both threads in
    // futex waits inside libOSMesa). Without workers there is nothing to join. Cost, measured
    // with bench_render: a 1024² snapshot 28.6 → 33.7 ms median (rasterisation 18 → 24 ms).
    setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
    // Compatibility profile (immediate-style client arrays), the newest version llvmpipe offers.
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                           OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_COMPAT_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 0, 0};
    ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx_) {
      description_ = "rendering unavailable (OSMesa could not create an OpenGL 3.0 context)";
      return;
    }
    if (!OSMesaMakeCurrent(ctx_, dummy_.data(), GL_UNSIGNED_BYTE, kDummySize, kDummySize)) {
      description_ = "rendering unavailable (OSMesaMakeCurrent failed)";
      return;
    }
    const auto str = [](GLenum e) {
      const auto* s = reinterpret_cast<const char*>(glGetString(e));
      return std::string(s ? s : "?");
    };
    GLint max_samples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    samples_ = std::min(4, static_cast<int>(max_samples));
    description_ = "OSMesa, " + str(GL_RENDERER) + ", OpenGL " + str(GL_VERSION) + ", " +
                   std::to_string(samples_) + "x MSAA";
    upload_font();
    ok_ = glGetError() == GL_NO_ERROR;
    if (!ok_) description_ = "rendering unavailable (OpenGL error during set-up)";
  }

  static std::string to_hex(unsigned v) {
    static const char* digits = "0123456789abcdef";
    std::string s;
    do {
      s.insert(s.begin(), digits[v & 15]);
      v >>= 4;
    } while (v);
    return s;
  }

  // The glyph atlas as an alpha texture with mipmaps (text is drawn smaller than the atlas).
  void upload_font() {
    using render_detail::kFontAtlas;
    glGenTextures(1, &font_texture_);
    glBindTexture(GL_TEXTURE_2D, font_texture_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA8, kFontAtlas.width, kFontAtlas.height, 0, GL_ALPHA, GL_UNSIGNED_BYTE,
                 render_detail::atlas_pixels().data());
    glGenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, -0.4f);  // a little sharper when minified
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glBindTexture(GL_TEXTURE_2D, 0);
  }

  // (Re)creates the multisampled and the resolve framebuffers when the size changes.
  void ensure_framebuffers(int w, int h) {
    if (w == fbo_w_ && h == fbo_h_) return;
    if (msaa_fbo_) {
      glDeleteFramebuffers(1, &msaa_fbo_);
      glDeleteFramebuffers(1, &resolve_fbo_);
      glDeleteRenderbuffers(1, &msaa_rb_);
      glDeleteRenderbuffers(1, &resolve_rb_);
    }
    glGenRenderbuffers(1, &msaa_rb_);
    glBindRenderbuffer(GL_RENDERBUFFER, msaa_rb_);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_RGBA8, w, h);
    glGenFramebuffers(1, &msaa_fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_rb_);
    const GLenum s1 = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glGenRenderbuffers(1, &resolve_rb_);
    glBindRenderbuffer(GL_RENDERBUFFER, resolve_rb_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glGenFramebuffers(1, &resolve_fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_rb_);
    const GLenum s2 = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (s1 != GL_FRAMEBUFFER_COMPLETE || s2 != GL_FRAMEBUFFER_COMPLETE)
      throw InternalError("incomplete framebuffer for " + std::to_string(w) + "x" + std::to_string(h) + " px");
    fbo_w_ = w;
    fbo_h_ = h;
  }

  std::mutex mutex_;
  OSMesaContext ctx_ = nullptr;
  std::vector<unsigned char> dummy_;
  bool ok_ = false;
  std::string description_;
  int samples_ = 4;
  GLuint font_texture_ = 0;
  GLuint msaa_fbo_ = 0, msaa_rb_ = 0, resolve_fbo_ = 0, resolve_rb_ = 0;
  int fbo_w_ = 0, fbo_h_ = 0;
};

int module_available() { return GlContext::instance().ok() ? 1 : 0; }

const char* module_description() { return GlContext::instance().description().c_str(); }

int module_draw(const DrawList* list, Image* out, char* err, std::size_t err_size) {
  try {
    *out = GlContext::instance().draw(*list);
    return kOccnavGlOk;
  } catch (const RenderUnavailable& e) {
    std::snprintf(err, err_size, "%s", e.what());
    return kOccnavGlUnavailable;
  } catch (const std::exception& e) {
    std::snprintf(err, err_size, "%s", e.what());
    return kOccnavGlFailed;
  }
}

}  // namespace

}  // namespace occnav

extern "C" __attribute__((visibility("default"))) const OccnavGlModule* occnav_gl_module() {
  static const OccnavGlModule module{kOccnavGlModuleAbi, occnav::module_available, occnav::module_description,
                                     occnav::module_draw};
  return &module;
}
