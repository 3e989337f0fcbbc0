// External programs (git, gnuplot, ffmpeg) are started with argument vectors, never through a
// shell (issue 8): no source file under src/ calls system(), popen() or execl*("/bin/sh", ...).
// A source scan, so a new call fails this test before it ships.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

namespace {

namespace fs = std::filesystem;

TEST(NoShell, SourcesNeverStartProgramsThroughAShell) {
  const fs::path src = fs::path(OCCNAV_SOURCE_DIR) / "src";
  ASSERT_TRUE(fs::is_directory(src));
  const std::regex banned(R"((^|[^A-Za-z0-9_])(system|popen|wordexp)\s*\(|"/bin/sh"|execl[p]?\s*\()");
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(src)) {
    const std::string ext = e.path().extension().string();
    if (ext != ".cpp" && ext != ".hpp" && ext != ".h" && ext != ".cc") continue;
    ++files;
    std::ifstream in(e.path());
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
      const auto comment = line.find("//");
      const std::string code = comment == std::string::npos ? line : line.substr(0, comment);
      EXPECT_FALSE(std::regex_search(code, banned)) << e.path().string() << ":" << n << ": " << line;
    }
  }
  EXPECT_GT(files, 20);
}

}  // namespace
