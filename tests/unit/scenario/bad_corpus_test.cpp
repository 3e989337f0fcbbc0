// Every file of tests/data/bad/ is rejected with an InputError that names the file, quickly;
// files with "# expect-line:" / "# expect-text:" headers also get their message checked.
#include <gtest/gtest.h>

#include <ctime>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "occnav/scenario/loader.hpp"

namespace fs = std::filesystem;
using occnav::InputError;
using occnav::load_scenario_file;

namespace {

const fs::path kBadDir = fs::path(OCCNAV_TEST_DATA) / "bad";

// "Within a second" holds for optimised builds; sanitizer and -O0 builds run several times slower.
#if defined(__SANITIZE_ADDRESS__) || !defined(__OPTIMIZE__)
constexpr double kTimeLimit = 10.0;  // s
#else
constexpr double kTimeLimit = 1.0;  // s
#endif

struct Expectation {
  int line = 0;                    // 0: not checked
  std::vector<std::string> texts;  // substrings of the message
};

Expectation read_expectation(const fs::path& file) {
  Expectation e;
  std::ifstream in(file, std::ios::binary);
  std::string line;
  while (std::getline(in, line) && line.rfind("#", 0) == 0) {
    if (line.rfind("# expect-line: ", 0) == 0) e.line = std::stoi(line.substr(15));
    if (line.rfind("# expect-text: ", 0) == 0) e.texts.push_back(line.substr(15));
  }
  return e;
}

// CPU time of this thread, s: a hang shows in it as in wall time, but a loaded machine does not.
double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Loads `path` and returns the InputError message (fails the test when nothing is thrown or the
// load takes kTimeLimit or more of this thread's CPU time).
std::string rejection_of(const std::string& path) {
  const double t0 = thread_cpu_seconds();
  std::string message;
  try {
    (void)load_scenario_file(path);
    ADD_FAILURE() << path << " was accepted";
  } catch (const InputError& e) {
    message = e.what();
  }
  const double seconds = thread_cpu_seconds() - t0;
  EXPECT_LT(seconds, kTimeLimit) << path;
  return message;
}

std::vector<fs::path> corpus() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(kBadDir))
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST(BadCorpus, HasAtLeastFortyFiles) { EXPECT_GE(corpus().size(), 40u); }

TEST(BadCorpus, EveryFileIsRejectedWithItsNameLineKeyAndValue) {
  for (const fs::path& file : corpus()) {
    SCOPED_TRACE(file.filename().string());
    const std::string message = rejection_of(file.string());
    EXPECT_NE(message.find(file.string()), std::string::npos) << message;
    const Expectation e = read_expectation(file);
    if (e.line > 0) {
      const std::string at_line = file.string() + ":" + std::to_string(e.line) + ":";
      EXPECT_NE(message.find(at_line), std::string::npos) << "want " << at_line << " in: " << message;
    }
    for (const std::string& t : e.texts) EXPECT_NE(message.find(t), std::string::npos) << "want '" << t << "' in: " << message;
  }
}

TEST(BadCorpus, HeaderlessFilesSayWhatIsWrong) {
  EXPECT_NE(rejection_of((kBadDir / "empty.yaml").string()).find("empty"), std::string::npos);
  const std::string png = rejection_of((kBadDir / "binary-png.yaml").string());
  EXPECT_NE(png.find("binary"), std::string::npos) << png;
  EXPECT_NE(png.find("binary-png.yaml:1:1:"), std::string::npos) << png;  // 0x89 is the first byte
  // The NUL byte follows "  length: 0.8" on line 3: column 14.
  const std::string nul = rejection_of((kBadDir / "binary-nul.yaml").string());
  EXPECT_NE(nul.find("binary-nul.yaml:3:14:"), std::string::npos) << nul;
  EXPECT_NE(nul.find("0x00"), std::string::npos) << nul;
  // "name: caf" is 9 bytes: the 0xE9 byte is column 10 of line 1.
  const std::string latin1 = rejection_of((kBadDir / "invalid-utf8.yaml").string());
  EXPECT_NE(latin1.find("invalid-utf8.yaml:1:10:"), std::string::npos) << latin1;
}

TEST(BadCorpus, ADirectoryIsRejected) {
  const std::string message = rejection_of(kBadDir.string());
  EXPECT_NE(message.find(kBadDir.string()), std::string::npos);
  EXPECT_NE(message.find("directory"), std::string::npos) << message;
}

TEST(BadCorpus, AMissingFileIsRejected) {
  const std::string path = (fs::temp_directory_path() / "occnav-no-such-scenario.yaml").string();
  const std::string message = rejection_of(path);
  EXPECT_NE(message.find(path), std::string::npos);
  EXPECT_NE(message.find("no such file"), std::string::npos) << message;
}

// A temporary folder removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    path_ = fs::temp_directory_path() / ("occnav-scenario-test-" + std::to_string(::getpid()) + "-" +
                                         std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

TEST(BadCorpus, AFileLargerThan16MiBIsRejectedBeforeParsing) {
  TempDir dir;
  const fs::path file = dir / "scenario-huge.yaml";
  {
    std::ofstream out(file, std::ios::binary);
    const std::string comment_line = "# " + std::string(1022, 'x') + "\n";  // 1 KiB
    out << "name: huge\n";
    for (int i = 0; i < 17 * 1024; ++i) out << comment_line;
  }
  const std::string message = rejection_of(file.string());
  EXPECT_NE(message.find(file.string()), std::string::npos);
  EXPECT_NE(message.find("larger than the limit"), std::string::npos) << message;
}

TEST(BadCorpus, MoreThanTenThousandObstaclesAreRejected) {
  TempDir dir;
  const fs::path file = dir / "scenario-too-many-obstacles.yaml";
  {
    std::ofstream out(file);
    out << "name: many\nrobot:\n  start: {x: 0, y: 0}\n  goal: {x: 10, y: 0}\nobstacles:\n";
    for (int i = 0; i < 10001; ++i) out << "  - {name: o" << i << ", center: [" << 20 + i << ", 5]}\n";
  }
  const std::string message = rejection_of(file.string());
  // The list starts on line 6 (the first "- {" item).
  EXPECT_NE(message.find(file.string() + ":6:"), std::string::npos) << message;
  EXPECT_NE(message.find("too many obstacles: 10001"), std::string::npos) << message;
}
