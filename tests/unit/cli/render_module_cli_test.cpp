// The OSMesa back end is a module loaded on first use: a process that does not render never loads
// OSMesa (or the libLLVM behind it), one that renders does, and a module that cannot be loaded
// makes rendering unavailable with exit 2 and a message, writing nothing. Shared objects loaded
// by the child are read from the dynamic loader's own report (LD_DEBUG=files).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "occnav_process.hpp"

namespace occnav::testing {
namespace {

class RenderModule : public TempDirTest {
 protected:
  RenderModule() : TempDirTest("render-module") {}

  // One short tracker episode with its steps, to render from.
  std::filesystem::path episode() {
    const std::filesystem::path out = dir_ / "episode";
    const ProcessResult r = run_occnav({"run", std::string(OCCNAV_SOURCE_DIR) + "/scenarios/paper.yaml", "--planner",
                                        "tracker", "--out", out.string()},
                                       dir_);
    EXPECT_EQ(r.code(), 0) << r.text;
    return out;
  }
};

TEST_F(RenderModule, ARunWithoutRenderingNeverLoadsOsmesa) {
  const ProcessResult r = run_occnav({"planners"}, dir_, false, {"LD_DEBUG=files"});
  ASSERT_EQ(r.code(), 0) << r.text;
  EXPECT_NE(r.text.find("libtbb"), std::string::npos) << "the loader's report is missing";
  EXPECT_EQ(r.text.find("libOSMesa"), std::string::npos);
  EXPECT_EQ(r.text.find("libLLVM"), std::string::npos);
}

#ifdef OCCNAV_HAVE_OSMESA
TEST_F(RenderModule, RenderingLoadsTheModuleOnFirstUse) {
  const std::filesystem::path ep = episode();
  const ProcessResult r = run_occnav({"render", ep.string(), "--times", "5", "--out", (dir_ / "png").string()}, dir_,
                                     false, {"LD_DEBUG=files"});
  ASSERT_EQ(r.code(), 0) << r.text;
  EXPECT_NE(r.text.find("liboccnav_render_osmesa.so"), std::string::npos);
  EXPECT_NE(r.text.find("libOSMesa"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir_ / "png" / "snapshot_t005.00.png"));
}

TEST_F(RenderModule, AModuleThatCannotBeLoadedIsExitTwoAndWritesNothing) {
  const std::filesystem::path ep = episode();
  const std::filesystem::path not_a_module = dir_ / "not-a-module.so";
  std::ofstream(not_a_module) << "not an ELF file\n";
  for (const std::string& module : {not_a_module.string(), (dir_ / "missing.so").string()}) {
    const std::filesystem::path out = dir_ / "png";
    const ProcessResult r =
        run_occnav({"render", ep.string(), "--times", "5", "--out", out.string()}, dir_, false,
                   {"OCCNAV_RENDER_MODULE=" + module});
    EXPECT_EQ(r.code(), 2) << r.text;
    EXPECT_NE(r.text.find("rendering unavailable"), std::string::npos) << r.text;
    EXPECT_NE(r.text.find(module), std::string::npos) << r.text;
    EXPECT_FALSE(std::filesystem::exists(out)) << module;
  }
}
#endif

}  // namespace
}  // namespace occnav::testing
