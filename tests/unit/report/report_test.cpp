// The report's pieces without a browser: the paper's tables as printed (the Markdown REPORT.md
// has always shown), HTML escaping, the viewer's data, and which episodes count as notable.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "occnav/report/html_report.hpp"
#include "occnav/report/notable.hpp"
#include "occnav/report/report_summary.hpp"
#include "occnav/scenario/shape.hpp"

namespace occnav {
namespace {

TEST(ReportSummary, PaperTablesAsPrinted) {
  EXPECT_EQ(paper_table_md(TableLayout::kComparison),
            "| Algorithm | Collision | Max Lat. Vel. Variance (m/s) | Peak Lat. Acc. (m/s²) | Avg. Solving Time (ms) |\n"
            "|:---|:---:|---:|---:|---:|\n"
            "| Control-Tree | YES | 3.34 | 7.34 | 45.03 |\n"
            "| Single hypothesis MPC without risk region | YES | 2.27 | 3.67 | 19.84 |\n"
            "| Single hypothesis MPC with risk region | NO | 3.04 | 7.56 | 21.15 |\n"
            "| CMPC-0 | NO | 2.55 | 7.01 | 38.01 |\n"
            "| **CMPC** | **NO** | **1.88** | **3.65** | **40.78** |\n");
  EXPECT_EQ(paper_table_md(TableLayout::kAblation),
            "| Consensus Segment Length T_c (s) | Max Lat. Vel. Variance (m/s) | Peak Lat. Acc. (m/s²) | Avg. Solving Time (ms) |\n"
            "|---:|---:|---:|---:|\n"
            "| 0 | 2.55 | 7.01 | 38.01 |\n"
            "| 1 | 2.34 | 4.74 | 39.32 |\n"
            "| 2 | 1.88 | 3.65 | 40.78 |\n"
            "| 5 | 2.22 | 5.28 | 47.18 |\n");
}

TEST(Report, HtmlEscape) {
  EXPECT_EQ(html_escape("a<b>&\"c\"'"), "a&lt;b&gt;&amp;&quot;c&quot;&#39;");
  EXPECT_EQ(html_escape(""), "");
}

TEST(Report, ReplayDataKeepsEveryStep) {
  ReplayEpisode e;
  e.scenario.robot.goal = {10.0, 0.0};
  e.scenario.reference_path = {{0.0, 0.0}, {10.0, 0.0}};
  ObstacleSpec o;
  o.name = "Box";
  o.box = {{5.0, 1.0}, {1.5, 1.5}, 0.0};
  e.scenario.obstacles.push_back(o);
  for (int i = 0; i < 3; ++i) {
    RecordedStep s;
    s.t = 0.1 * i;
    s.pose = {{0.12345 * i, 0.0}, 0.0};
    s.obstacles.push_back({o.box, i == 2, false});
    s.plan.consensus_steps = 8;
    s.plan.branches.resize(2);
    s.plan.branches[0].states = {{{0, 0}, 0}, {{1, 0}, 0}};
    e.record.steps.push_back(s);
    TraceRow r;
    r.t = s.t;
    r.v_lat = -0.5 * i;
    e.record.trace.push_back(r);
  }
  e.record.events.push_back({0.2, EventKind::kStalled, -1, "stood still"});
  const auto j = replay_data(e);
  ASSERT_EQ(j["steps"].size(), 3u);
  EXPECT_EQ(j["steps"][1]["p"][0], 0.123);  // rounded to 1 mm
  EXPECT_EQ(j["steps"][2]["o"][0][5], 1);   // visible at the last step
  EXPECT_EQ(j["steps"][0]["o"][0][5], 0);
  EXPECT_EQ(j["steps"][0]["nc"], 8);
  EXPECT_EQ(j["steps"][0]["b"].size(), 2u);
  EXPECT_EQ(j["trace"]["v_lat"][2], -1.0);
  EXPECT_EQ(j["events"][0]["kind"], "stalled");
  EXPECT_EQ(j["scene"]["obstacles"][0], "Box");
  // A page holds the data; "</" inside strings cannot end its script element.
  e.title = "x</script><b>";
  const std::string page = replay_page(e);
  EXPECT_EQ(page.find("x</script><b>"), std::string::npos);
  EXPECT_NE(page.find("occnav-replay-data"), std::string::npos);
  // The linked page (episodes of a sweep) holds neither the viewer nor the data: it loads the
  // viewer from the prefix and the data from replay-data.js beside it, whose JSON is the same.
  const std::string linked = replay_page_linked(e, "../../");
  EXPECT_EQ(linked.find("x</script><b>"), std::string::npos);
  EXPECT_EQ(linked.find("occnav-replay-data"), std::string::npos);
  EXPECT_EQ(linked.find("function Replay"), std::string::npos);
  EXPECT_NE(page.find("function Replay"), std::string::npos);
  EXPECT_NE(linked.find("<script src=\"../../replay.js\"></script>"), std::string::npos);
  EXPECT_NE(linked.find("<link rel=\"stylesheet\" href=\"../../report.css\">"), std::string::npos);
  EXPECT_NE(linked.find("<script src=\"replay-data.js\"></script>"), std::string::npos);
  const std::string script = replay_data_script(e);
  const std::string head = "(function (s) { s.occnavReplayData = ", tail = "; })(document.currentScript);\n";
  ASSERT_EQ(script.rfind(head, 0), 0u) << script.substr(0, 80);
  ASSERT_GT(script.size(), head.size() + tail.size());
  EXPECT_EQ(script.substr(script.size() - tail.size()), tail);
  std::string data = script.substr(head.size(), script.size() - head.size() - tail.size());
  for (std::size_t i = data.find("<\\/"); i != std::string::npos; i = data.find("<\\/", i)) data.erase(i + 1, 1);
  EXPECT_EQ(nlohmann::json::parse(data), replay_data(e));
}

// The viewer draws each obstacle as its shape: the pieces in scene.shapes, placed by the step's
// recorded box, land where the shape's definition puts them (worked out here by hand).
TEST(Report, ReplayDataCarriesEachShape) {
  ReplayEpisode e;
  e.scenario.format = 2;
  e.scenario.robot.goal = {10.0, 0.0};
  e.scenario.reference_path = {{0.0, 0.0}, {10.0, 0.0}};
  ObstacleSpec box, circle, polygon, wall;
  box.name = "box";
  box.box = {{5.0, 1.0}, {1.5, 1.5}, 0.0};
  circle.name = "circle";
  circle.shape.kind = ShapeSpec::Kind::kCircle;
  circle.shape.radius = 0.5;
  circle.box.c = {2.0, 3.0};
  polygon.name = "polygon";
  polygon.shape.kind = ShapeSpec::Kind::kPolygon;
  polygon.shape.points = {{0.0, 0.0}, {2.0, 0.0}, {0.0, 1.0}};  // bounding box centre (1, 0.5)
  polygon.box = {{6.0, -2.0}, {}, kPi / 2.0};
  wall.name = "wall";
  wall.shape.kind = ShapeSpec::Kind::kWall;
  wall.shape.thickness = 0.2;
  wall.shape.points = {{0.0, -4.0}, {3.0, -4.0}, {3.0, -1.0}};
  for (ObstacleSpec* o : {&circle, &polygon, &wall}) {
    Vec2 offset;
    shape_local_bounds(o->shape, o->box.size, offset, o->box.size);
  }
  e.scenario.obstacles = {box, circle, polygon, wall};
  RecordedStep st;
  for (const ObstacleSpec& o : e.scenario.obstacles) st.obstacles.push_back({shape_bounds(o, obstacle_origin(o)), true, false});
  e.record.steps.push_back(st);
  const auto j = replay_data(e);
  const auto& shapes = j["scene"]["shapes"];
  ASSERT_EQ(shapes.size(), 4u);
  EXPECT_TRUE(shapes[0].is_null());  // a box: the recorded box itself
  // World point of local point (x, y) of obstacle i's box frame, with the step's box.
  const auto world = [&](int i, double x, double y) {
    const auto& o = j["steps"][0]["o"][i];
    const double c = std::cos(o[4].get<double>()), s = std::sin(o[4].get<double>());
    return Vec2{o[0].get<double>() + c * x - s * y, o[1].get<double>() + s * x + c * y};
  };
  const double tol = 3e-3;  // the data is rounded to 1 mm
  // Circle: one piece, radius 0.5, centred (2, 3).
  ASSERT_EQ(shapes[1]["pieces"].size(), 1u);
  const auto& pc = shapes[1]["pieces"][0];
  EXPECT_NEAR(pc["r"].get<double>(), 0.5, tol);
  const Vec2 cc = world(1, pc["c"][0].get<double>(), pc["c"][1].get<double>());
  EXPECT_NEAR(cc.x, 2.0, tol);
  EXPECT_NEAR(cc.y, 3.0, tol);
  // Polygon turned by 90 deg about (6, -2): (x, y) -> (6 - y, -2 + x): (6, -2), (6, 0), (5, -2).
  EXPECT_EQ(shapes[2]["kind"], "convex");
  const auto& pp = shapes[2]["pieces"][0]["p"];
  ASSERT_EQ(pp.size(), 6u);
  const Vec2 expect_poly[3] = {{6.0, -2.0}, {6.0, 0.0}, {5.0, -2.0}};
  for (int k = 0; k < 3; ++k) {
    const Vec2 w = world(2, pp[2 * k].get<double>(), pp[2 * k + 1].get<double>());
    EXPECT_NEAR(w.x, expect_poly[k].x, tol) << k;
    EXPECT_NEAR(w.y, expect_poly[k].y, tol) << k;
  }
  // Wall: two segments of thickness 0.2 with square caps: x -0.1..3.1 by y -4.1..-3.9, and
  // x 2.9..3.1 by y -4.1..-0.9.
  EXPECT_EQ(shapes[3]["kind"], "wall");
  ASSERT_EQ(shapes[3]["pieces"].size(), 2u);
  const double lo[2][2] = {{-0.1, -4.1}, {2.9, -4.1}}, hi[2][2] = {{3.1, -3.9}, {3.1, -0.9}};
  for (int seg = 0; seg < 2; ++seg) {
    const auto& p = shapes[3]["pieces"][seg]["p"];
    ASSERT_EQ(p.size(), 8u);
    double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
    for (int k = 0; k < 4; ++k) {
      const Vec2 w = world(3, p[2 * k].get<double>(), p[2 * k + 1].get<double>());
      x0 = std::min(x0, w.x), y0 = std::min(y0, w.y), x1 = std::max(x1, w.x), y1 = std::max(y1, w.y);
    }
    EXPECT_NEAR(x0, lo[seg][0], tol) << seg;
    EXPECT_NEAR(y0, lo[seg][1], tol) << seg;
    EXPECT_NEAR(x1, hi[seg][0], tol) << seg;
    EXPECT_NEAR(y1, hi[seg][1], tol) << seg;
  }
}

EpisodeRow row(const std::string& id, const std::string& planner, double collision, double success, double duration,
               double fallbacks, double acc) {
  EpisodeRow r;
  r.case_id = id;
  r.planner = planner;
  r.family = "crossing";
  r.metrics = {{"collision", collision}, {"success", success},       {"duration", duration},
               {"fallback_count", fallbacks}, {"peak_lat_acc", acc}};
  return r;
}

TEST(Notable, PicksFailuresCollisionsStallsFallbacksAndTheWorst) {
  auto scenario = std::make_shared<Scenario>();
  scenario->sim.time_limit = 40.0;
  std::vector<SweepCase> cases;
  for (const char* id : {"a1", "a2", "a3", "a4", "a5", "b1", "b2"}) {
    SweepCase c;
    c.id = id;
    c.scenario = scenario;
    cases.push_back(c);
  }
  std::vector<EpisodeRow> rows = {
      row("a1", "mpc", 1, 1, 20, 0, 1.0),   // collision
      row("a2", "mpc", 1, 1, 20, 0, 3.0),   // collision, worst
      row("a3", "mpc", 1, 1, 20, 0, 2.0),   // third collision: over the limit of two
      row("a4", "mpc", 0, 0, 12, 0, 0.5),   // stalled: no success before the time limit
      row("a5", "mpc", 0, 0, 40, 2, 0.5),   // time limit (not stalled) with fallbacks
      row("b1", "cmpc", 0, 1, 20, 0, 0.7),  // nothing but the worst of its planner
      row("b2", "cmpc", 0, 1, 20, 0, 0.6),
      row("zz", "cmpc", 1, 1, 20, 0, 9.0),  // no case: skipped
  };
  EpisodeRow failed = row("b2", "cmpc", 0, 0, 3, 0, 0.0);
  failed.status = "failed";
  rows[6] = failed;
  const auto picked = pick_notable(rows, cases, 2);
  std::map<std::string, std::vector<std::string>> why;
  for (const auto& n : picked) why[n.case_id] = n.reasons;
  EXPECT_EQ(why.size(), 6u);
  EXPECT_EQ(why["a1"], (std::vector<std::string>{"collision"}));
  EXPECT_EQ(why["a2"], (std::vector<std::string>{"collision", "worst peak_lat_acc"}));
  EXPECT_EQ(why.count("a3"), 0u);
  EXPECT_EQ(why["a4"], (std::vector<std::string>{"stalled"}));
  EXPECT_EQ(why["a5"], (std::vector<std::string>{"fallbacks"}));
  EXPECT_EQ(why["b1"], (std::vector<std::string>{"worst peak_lat_acc"}));
  EXPECT_EQ(why["b2"], (std::vector<std::string>{"failed"}));
  EXPECT_EQ(why.count("zz"), 0u);
}

}  // namespace
}  // namespace occnav
