// The boundary between occnav and its OSMesa module (liboccnav_render_osmesa.so). OSMesa pulls in
// llvmpipe and libLLVM, whose loading costs ≈ 75 ms of CPU at every process start; occnav loads
// the module only when something is first rendered (src/render/module/module_renderer.cpp), so a
// run, sweep or table without rendering never pays it.
//
// The boundary is plain C: no exception and no allocation crosses it. Both sides are built from
// the same headers by the same compiler, so DrawList and Image are passed by pointer.
#pragma once

#include <cstddef>

namespace occnav {
class DrawList;
struct Image;
}  // namespace occnav

extern "C" {

inline constexpr int kOccnavGlModuleAbi = 1;

// Results of OccnavGlModule::draw.
enum OccnavGlStatus { kOccnavGlOk = 0, kOccnavGlUnavailable = 1, kOccnavGlFailed = 2 };

struct OccnavGlModule {
  int abi;                            // kOccnavGlModuleAbi of the module's build
  int (*available)();                 // 1 when the module's GL context exists and works
  const char* (*description)();       // the back end ("OSMesa, llvmpipe, OpenGL 4.5 ..."), or why not
  // Rasterises `list` into `out`; on failure writes a message of at most err_size bytes into err.
  int (*draw)(const occnav::DrawList* list, occnav::Image* out, char* err, std::size_t err_size);
};

// The module's one exported symbol.
const OccnavGlModule* occnav_gl_module();
}
