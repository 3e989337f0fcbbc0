// make_renderer() of a build with OSMesa: a Renderer that loads the OSMesa module
// (liboccnav_render_osmesa.so, see src/render/osmesa/gl_module_abi.hpp) the first time anything
// asks about rendering, and keeps it loaded for the rest of the process. Where the module is:
//   1. $OCCNAV_RENDER_MODULE, when set (a path to the .so; then nothing else is tried);
//   2. beside the running executable, or one folder up (build/tests/* → build/);
//   3. the build folder the binary was built in (OCCNAV_RENDER_MODULE_BUILT).
// A module that cannot be loaded makes rendering unavailable (exit 2 from the CLI, saying why),
// never a crash.
#include <dlfcn.h>
#include <unistd.h>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "../osmesa/gl_module_abi.hpp"
#include "occnav/render/renderer.hpp"

namespace occnav {

namespace {

constexpr const char* kModuleFile = "liboccnav_render_osmesa.so";

std::vector<std::string> module_candidates() {
  std::vector<std::string> out;
  // An explicit choice is the only candidate: a wrong path is reported, not silently replaced.
  if (const char* env = std::getenv("OCCNAV_RENDER_MODULE"); env && *env) return {env};
  std::array<char, 4096> exe{};
  const ssize_t n = readlink("/proc/self/exe", exe.data(), exe.size() - 1);
  if (n > 0) {
    const std::filesystem::path dir = std::filesystem::path(std::string(exe.data(), static_cast<std::size_t>(n))).parent_path();
    out.push_back((dir / kModuleFile).string());
    out.push_back((dir.parent_path() / kModuleFile).string());
  }
#ifdef OCCNAV_RENDER_MODULE_BUILT
  out.emplace_back(OCCNAV_RENDER_MODULE_BUILT);
#endif
  return out;
}

// The loaded module, or why there is none; loaded once per process, never unloaded (the GL
// context it holds lives as long as the process).
struct Module {
  const OccnavGlModule* api = nullptr;
  std::string error;
};

const Module& module() {
  static const Module m = [] {
    Module r;
    std::string tried;
    for (const std::string& path : module_candidates()) {
      if (!std::filesystem::exists(path)) {
        tried += (tried.empty() ? "" : ", ") + path;
        continue;
      }
      void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (!handle) {
        const char* e = dlerror();
        r.error = "rendering unavailable (cannot load " + path + ": " + (e ? e : "unknown error") + ")";
        return r;
      }
      using Entry = const OccnavGlModule* (*)();
      const auto entry = reinterpret_cast<Entry>(dlsym(handle, "occnav_gl_module"));
      if (!entry) {
        r.error = "rendering unavailable (" + path + " is not occnav's OSMesa module)";
        return r;
      }
      const OccnavGlModule* api = entry();
      if (!api || api->abi != kOccnavGlModuleAbi) {
        r.error = "rendering unavailable (" + path + " is from another occnav build)";
        return r;
      }
      r.api = api;
      return r;
    }
    r.error = "rendering unavailable (the OSMesa module " + std::string(kModuleFile) + " was not found; tried " +
              tried + "; OCCNAV_RENDER_MODULE names it)";
    return r;
  }();
  return m;
}

class ModuleRenderer final : public Renderer {
 public:
  bool available() const override { return module().api && module().api->available() == 1; }
  std::string description() const override {
    return module().api ? std::string(module().api->description()) : module().error;
  }

 protected:
  Image do_rasterize(const DrawList& list) override {
    const Module& m = module();
    if (!m.api) throw RenderUnavailable(m.error);
    Image out;
    std::array<char, 512> err{};
    const int status = m.api->draw(&list, &out, err.data(), err.size());
    if (status == kOccnavGlUnavailable) throw RenderUnavailable(err.data());
    if (status != kOccnavGlOk) throw InternalError(err.data());
    return out;
  }
};

}  // namespace

std::unique_ptr<Renderer> make_renderer() { return std::make_unique<ModuleRenderer>(); }

}  // namespace occnav
