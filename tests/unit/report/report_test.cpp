// The report's pieces without a browser: the paper's tables as printed (the Markdown REPORT.md
// has always shown), HTML escaping, the viewer's data, and which episodes count as notable.
#include <gtest/gtest.h>

#include <memory>

#include "occnav/report/html_report.hpp"
#include "occnav/report/notable.hpp"
#include "occnav/report/report_summary.hpp"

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
