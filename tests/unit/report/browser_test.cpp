// The report and the replay in a real browser (headless Chromium, skipped with a message when it
// is not installed): the report opens with no console message or script error, its tables match
// the database (`occnav table --format json`), a replay advances when played, and a screenshot
// of the replay at t = 10 s shows what the OSMesa snapshot of the same moment and window shows
// (robot position, the colours of robot, obstacles and consensus segment) within a tolerance.
//
// The pages come from the built binary, once per build (shared by the test processes under a
// lock): `occnav run` + `occnav report` of cmpc on scenarios/paper.yaml, `occnav render` of its
// t = 10 s snapshot, and `occnav reproduce --quick --scenes 2` (which writes report.html).
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/stat.h>

#include <cmath>
#include <regex>

#include <nlohmann/json.hpp>

#include "../cli/occnav_process.hpp"
#include "chromium.hpp"
#include "occnav/core/geometry.hpp"
#include "occnav/render/image.hpp"

namespace occnav {
namespace {

namespace fs = std::filesystem;
using testing::chromium_path;
using testing::console_lines;
using testing::run_chromium;
using testing::run_occnav;
using testing::slurp;

const std::string kPaper = std::string(OCCNAV_SOURCE_DIR) + "/scenarios/paper.yaml";

// The pages, made once per build of the binary.
const fs::path& work_dir() {
  static const fs::path dir = [] {
    struct stat st {};
    ::stat(OCCNAV_BINARY, &st);
    const fs::path d = fs::temp_directory_path() /
                       ("occnav-report-browser-" + std::to_string(st.st_mtime) + "-" + std::to_string(st.st_size));
    fs::create_directories(d);
    const int lock = ::open((d / ".lock").c_str(), O_CREAT | O_RDWR, 0644);
    ::flock(lock, LOCK_EX);
    if (!fs::exists(d / ".done")) {
      for (const char* sub : {"run", "snap", "repro"}) fs::remove_all(d / sub);
      const auto run = run_occnav({"run", kPaper, "--planner", "cmpc", "--out", (d / "run").string()}, d);
      const auto rep = run_occnav({"report", (d / "run").string()}, d);
      const auto snap = run_occnav({"render", (d / "run").string(), "--times", "10", "--view", "14,0,16", "--size",
                                    "480x360", "--no-legend", "--out", (d / "snap").string()},
                                   d);
      const auto repro = run_occnav({"reproduce", "--quick", "--scenes", "2", "--jobs", "2", "--quiet", "--out",
                                     (d / "repro").string()},
                                    d);
      if (run.code() == 0 && rep.code() == 0 && repro.code() == 0) std::ofstream(d / ".done") << "ok\n";
      else std::ofstream(d / "setup.log") << run.text << rep.text << snap.text << repro.text;
    }
    ::flock(lock, LOCK_UN);
    ::close(lock);
    return d;
  }();
  return dir;
}

class Browser : public ::testing::Test {
 protected:
  void SetUp() override {
    if (chromium_path().empty()) GTEST_SKIP() << "chromium is not installed (Debian: apt-get install chromium)";
    ASSERT_TRUE(fs::exists(work_dir() / ".done")) << slurp(work_dir() / "setup.log");
    scratch_ = work_dir() / ("scratch-" + std::to_string(::getpid()));
    fs::create_directories(scratch_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(scratch_, ec);
  }
  std::string url(const fs::path& page, const std::string& hash = "") {
    return "file://" + fs::absolute(page).string() + (hash.empty() ? "" : "#" + hash);
  }
  // The DOM after the scripts ran; fails the test on a console message or a script error.
  std::string dom(const fs::path& page, const std::string& hash = "", int virtual_ms = 2000) {
    const auto r = run_chromium(url(page, hash), {"--dump-dom"}, scratch_, virtual_ms);
    EXPECT_TRUE(r.ok) << r.log;
    for (const auto& line : console_lines(r)) ADD_FAILURE() << "console: " << line;
    EXPECT_NE(r.out.find("data-ready=\"1\""), std::string::npos) << "the viewer did not start";
    EXPECT_NE(r.out.find("<div id=\"js-errors\"></div>"), std::string::npos) << "script errors on the page";
    return r.out;
  }
  // The replay's state line: {"t":…, "index":…, "playing":…, "robot_px":[x, y], "errors":…}.
  static nlohmann::json replay_state(const std::string& html) {
    const std::regex re("<pre class=\"replay-state\">([^<]*)</pre>");
    std::smatch m;
    if (!std::regex_search(html, m, re)) return nullptr;
    return nlohmann::json::parse(m[1].str());
  }
  fs::path scratch_;
};

TEST_F(Browser, ReportOpensWithoutConsoleError) {
  const fs::path page = work_dir() / "repro" / "report.html";
  const std::string html = dom(page);
  for (const char* part : {"id=\"table1\"", "id=\"table2\"", "id=\"claims\"", "id=\"fig3\"", "id=\"fig4\"", "id=\"dist\"",
                           "id=\"notable\"", "data:image/png;base64,", "<svg"})
    EXPECT_NE(html.find(part), std::string::npos) << part;
  // Self-contained: nothing is fetched from anywhere.
  const std::string source = slurp(page);
  for (const char* remote : {"src=\"http", "href=\"http", "<link", "url(http", "@import"})
    EXPECT_EQ(source.find(remote), std::string::npos) << remote;
}

TEST_F(Browser, TablesMatchTheDatabase) {
  const fs::path page = work_dir() / "repro" / "report.html";
  const std::string html = dom(page);
  const std::regex table_re("<table class=\"ours\" data-part=\"(table[12])\" data-family=\"([^\"]*)\">([\\s\\S]*?)</table>");
  const std::regex row_re("<tr class=\"ours\" data-row=\"([^\"]*)\">([\\s\\S]*?)</tr>");
  const std::regex cell_re("data-metric=\"([a-z_]+)\" data-value=\"([^\"]*)\"");
  int tables = 0, cells = 0;
  for (std::sregex_iterator t(html.begin(), html.end(), table_re), end; t != end; ++t) {
    ++tables;
    const std::string part = (*t)[1], family = (*t)[2], body = (*t)[3];
    const std::string db = (work_dir() / "repro" / "sweeps" / (part + "-quick.db")).string();
    const auto out = run_occnav({"table", db, "--format", "json", "--family", family, "--layout",
                                 part == "table1" ? "comparison" : "ablation"},
                                scratch_);
    ASSERT_EQ(out.code(), 0) << out.text;
    const auto j = nlohmann::json::parse(out.text.substr(out.text.find('{')));
    std::size_t row_index = 0;
    for (std::sregex_iterator r(body.begin(), body.end(), row_re); r != end; ++r, ++row_index) {
      ASSERT_LT(row_index, j["rows"].size()) << part << " " << family;
      const auto& jr = j["rows"][row_index];
      const std::string key = (*r)[1], cells_html = (*r)[2];
      if (part == "table1") EXPECT_EQ(key.substr(0, key.find('[')), jr["planner"].get<std::string>());
      else EXPECT_NEAR(std::stod(key), jr["t_c_s"].get<double>(), 1e-9);
      for (std::sregex_iterator c(cells_html.begin(), cells_html.end(), cell_re); c != end; ++c) {
        const std::string metric = (*c)[1];
        const double shown = std::stod((*c)[2]);
        double expected = 0.0;
        if (metric == "collisions") expected = jr["collision"]["count"].get<double>();
        else if (metric == "episodes") expected = jr["episodes"].get<double>();
        else expected = jr[metric]["mean"].get<double>();
        EXPECT_NEAR(shown, expected, 1e-12 * std::max(1.0, std::abs(expected))) << part << " " << family << " " << key << " " << metric;
        ++cells;
      }
    }
    EXPECT_EQ(row_index, j["rows"].size()) << part << " " << family;
  }
  // Table I and II, each on the paper's scenario and the two generated families (dense, crossing).
  EXPECT_EQ(tables, 6);
  EXPECT_GE(cells, 4 * 4 * 5);
}

TEST_F(Browser, ReplayAdvancesWhenPlayed) {
  const fs::path page = work_dir() / "run" / "report.html";
  const auto still = replay_state(dom(page, "", 1500));
  ASSERT_FALSE(still.is_null());
  EXPECT_EQ(still["index"], 0);
  EXPECT_EQ(still["t"], 0.0);
  // Played at 1× for a 2.5 s budget of virtual time: the replay has moved on and is still
  // playing, not jumped to the end of the 21 s episode. How far it got depends on how much of the
  // budget start-up took on a loaded machine, so only the direction is checked.
  const auto played = replay_state(dom(page, "play", 2500));
  ASSERT_FALSE(played.is_null());
  EXPECT_GT(played["t"].get<double>(), 0.0) << played;
  EXPECT_LT(played["t"].get<double>(), 15.0) << played;
  EXPECT_GT(played["index"].get<int>(), 0) << played;
  EXPECT_TRUE(played["playing"].get<bool>()) << played;
  // Seeking: t = 10 s is control step 100 (10 Hz from t = 0).
  const auto at10 = replay_state(dom(page, "t=10", 1000));
  EXPECT_EQ(at10["index"], 100);
  EXPECT_NEAR(at10["t"].get<double>(), 10.0, 1e-9);
}

// Pixels within `tol` (per channel) of `c`: count and centroid.
struct Blob {
  long n = 0;
  double x = 0, y = 0;
};
Blob blob(const Image& img, Rgba c, int tol) {
  Blob b;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const Rgba p = img.at(x, y);
      if (std::abs(p.r - c.r) <= tol && std::abs(p.g - c.g) <= tol && std::abs(p.b - c.b) <= tol) {
        ++b.n;
        b.x += x;
        b.y += y;
      }
    }
  if (b.n) b.x /= b.n, b.y /= b.n;
  return b;
}

TEST_F(Browser, ScreenshotMatchesTheSnapshot) {
  const fs::path snap = work_dir() / "snap" / "snapshot_t010.00.png";
  if (!fs::exists(snap)) GTEST_SKIP() << "no OSMesa snapshot (rendering unavailable in this build)";
  const fs::path shot = scratch_ / "shot.png";
  const auto r = run_chromium(url(work_dir() / "run" / "report.html", "shot&t=10&view=14,0,16&w=480&h=360"),
                              {"--screenshot=" + shot.string(), "--window-size=480,360"}, scratch_, 1500);
  ASSERT_TRUE(r.ok) << r.log;
  for (const auto& line : console_lines(r)) ADD_FAILURE() << "console: " << line;
  const Image a = read_png(snap.string()), b = read_png(shot.string());
  ASSERT_EQ(b.width, 480);
  ASSERT_EQ(b.height, 360);
  // The robot: same place within 2 px, about the same area.
  const Blob ra = blob(a, {245, 151, 35, 255}, 8), rb = blob(b, {245, 151, 35, 255}, 8);
  ASSERT_GT(ra.n, 50);
  ASSERT_GT(rb.n, 50);
  EXPECT_NEAR(rb.x, ra.x, 2.0);
  EXPECT_NEAR(rb.y, ra.y, 2.0);
  EXPECT_NEAR(static_cast<double>(rb.n) / ra.n, 1.0, 0.3);
  // Hidden obstacles (light grey; the snapshot also prints their names on them), visible ones
  // (dark grey), the consensus segment (green): present in both, in similar amounts.
  for (const auto& [name, colour, tol, ratio] :
       std::vector<std::tuple<std::string, Rgba, int, double>>{{"hidden obstacle", {205, 205, 205, 255}, 4, 0.25},
                                                               {"visible obstacle", {85, 85, 85, 255}, 6, 0.35},
                                                               {"consensus", {34, 160, 44, 255}, 12, 0.6}}) {
    const Blob pa = blob(a, colour, tol), pb = blob(b, colour, tol);
    EXPECT_GT(pa.n, 20) << name;
    EXPECT_GT(pb.n, 20) << name;
    if (pa.n > 0) {
      EXPECT_NEAR(static_cast<double>(pb.n) / pa.n, 1.0, ratio) << name << ": " << pb.n << " vs " << pa.n;
    }
  }
}

// The replay draws format 2 shapes as themselves: in a screenshot of the bundled example at
// t = 0, points on each shape are obstacle grey and points inside its bounding box but off the
// shape are not (the points are worked out from the example's definitions).
TEST_F(Browser, ReplayDrawsShapesNotBoxes) {
  const std::string example = std::string(OCCNAV_SOURCE_DIR) + "/scenarios/format2-examples/shapes-and-motions.yaml";
  const auto run = run_occnav({"run", example, "--planner", "cmpc", "--out", (scratch_ / "run").string()}, scratch_);
  ASSERT_EQ(run.code(), 0) << run.text;
  const auto rep = run_occnav({"report", (scratch_ / "run").string()}, scratch_);
  ASSERT_EQ(rep.code(), 0) << rep.text;
  const fs::path shot = scratch_ / "shapes.png";
  const auto r = run_chromium(url(scratch_ / "run" / "report.html", "shot&t=0&view=18,0,36&w=1200&h=400"),
                              {"--screenshot=" + shot.string(), "--window-size=1200,400"}, scratch_, 1500);
  ASSERT_TRUE(r.ok) << r.log;
  for (const auto& line : console_lines(r)) ADD_FAILURE() << "console: " << line;
  const Image img = read_png(shot.string());
  ASSERT_EQ(img.width, 1200);
  const double k = 1200.0 / 36.0;  // px per m; x 0..36, y -6..6
  const auto at = [&](Vec2 p) { return img.at(static_cast<int>(600 + (p.x - 18.0) * k), static_cast<int>(200 - p.y * k)); };
  const auto near = [](Rgba a, Rgba b) { return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)}) <= 8; };
  const auto grey = [&](Rgba c) { return near(c, {85, 85, 85, 255}) || near(c, {205, 205, 205, 255}); };
  const auto light = [](Rgba c) { return c.r > 230 && c.g > 230 && c.b > 230; };  // background or grid
  // pillar: circle r 0.5 at (8, 2.2); (8.42, 2.62) is 0.59 m from its centre.
  EXPECT_TRUE(grey(at({8.0, 2.2})));
  EXPECT_TRUE(light(at({8.42, 2.62})));
  // building at (15, 3.2), vertices (-1.5,-1) (1.5,-1) (1.5,1) (-1.5,1.5): local (1.3, 1.4) is
  // above its top edge (y = 1.033 there).
  EXPECT_TRUE(grey(at({15.0, 3.2})));
  EXPECT_TRUE(light(at({16.3, 4.6})));
  // kerb: 0.2 thick along y = -2.5 (x 2..20), then down to y = -3.5: its box reaches y = -3.64.
  EXPECT_TRUE(grey(at({10.3, -2.5})));
  EXPECT_TRUE(light(at({10.3, -3.2})));
  EXPECT_TRUE(grey(at({31.3, -3.5})));
}

TEST_F(Browser, NotableEpisodesLinkToReplays) {
  const fs::path dir = work_dir() / "repro";
  const std::string source = slurp(dir / "report.html");
  const std::regex link_re("href=\"(episodes/[0-9a-f]+/replay\\.html)\"");
  int links = 0;
  std::string first;
  for (std::sregex_iterator l(source.begin(), source.end(), link_re), end; l != end; ++l, ++links) {
    EXPECT_TRUE(fs::exists(dir / (*l)[1].str())) << (*l)[1];
    if (first.empty()) first = (*l)[1];
  }
  // Every planner's worst peak lateral acceleration at least (Table I's five planners).
  EXPECT_GE(links, 5);
  ASSERT_FALSE(first.empty());
  const auto state = replay_state(dom(dir / first, "t=1", 1000));
  EXPECT_NEAR(state["t"].get<double>(), 1.0, 1e-9);
  // The viewer is written once, beside the report, and each replay page loads it and its own
  // data by relative paths instead of embedding them.
  const std::string page = slurp(dir / first);
  EXPECT_TRUE(fs::exists(dir / "replay.js"));
  EXPECT_TRUE(fs::exists(dir / "report.css"));
  EXPECT_TRUE(fs::exists((dir / first).parent_path() / "replay-data.js"));
  EXPECT_NE(page.find("<script src=\"../../replay.js\">"), std::string::npos);
  EXPECT_NE(page.find("<script src=\"replay-data.js\">"), std::string::npos);
  EXPECT_EQ(page.find("occnav-replay-data"), std::string::npos) << "data embedded in the page";
  EXPECT_LT(page.size(), slurp(dir / "replay.js").size()) << "viewer embedded in the page";
}

}  // namespace
}  // namespace occnav
