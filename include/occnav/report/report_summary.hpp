// What the reports show, computed once from the results databases of `occnav reproduce`: the
// paper's printed tables as data, one section per table and scene family (our table, the
// "goal reached" counts, its episodes) and the claim verdicts per family. REPORT.md
// (reproduce.cpp) and report.html (src/report/) are two renderings of the same summary.
#pragma once

#include <string>
#include <vector>

#include "occnav/report/reproduce.hpp"
#include "occnav/report/table.hpp"

namespace occnav {

// One row of the paper's Table I or II as printed there.
struct PaperRow {
  std::string algorithm;       // Table I: the paper's algorithm name; Table II: the T_c in s
  std::string planner;         // our registered planner ("" for Table II)
  std::string collision;       // "YES" / "NO" (Table I), "" (Table II)
  double lat_vel_range = 0.0;  // m/s
  double peak_lat_acc = 0.0;   // m/s²
  double solve_ms = 0.0;       // ms
};
const std::vector<PaperRow>& paper_rows(TableLayout layout);
// The paper's table as Markdown (its best row in bold, as printed).
std::string paper_table_md(TableLayout layout);

struct ReportSection {
  std::string part;            // "table1" or "table2" (the suite's stem in file names)
  TableLayout layout = TableLayout::kComparison;
  std::string family;          // generated family or scenario name
  std::size_t scenes = 0;      // distinct scenes
  std::string scope;           // "10 generated `crossing` scenes" / "the scenario `paper`"
  Table table;
  std::string goal_reached;    // "Goal reached (episodes): `cmpc` 10/10, ..."
  // Did the episodes test the claim? Per planner, the hidden movers that started while still
  // ahead of the robot, of all movers in the episodes, and the mean distances at first sight and
  // at the start: "Movers met: `cmpc` 12/120 (10%; seen at 3.1 m, started at 1.8 m), ...".
  std::string encounters;
  // Per planner, the episodes with a contact, split by cause: "Collisions by cause ...:
  // `control-tree` 17 (10 / 9 / 6), ..." ("" when nothing collided).
  std::string collision_causes;
  std::vector<EpisodeRow> rows;  // the family's episodes
};

// The encounters line of ReportSection::encounters for `rows` ("" when no episode has a mover).
std::string encounter_line(const std::vector<EpisodeRow>& rows);

// The collision_causes line of ReportSection for `rows` ("" when no episode has a contact).
std::string collision_cause_line(const std::vector<EpisodeRow>& rows);

// "N generated `F` scenes" for a generated family, "the scenario `F`" otherwise.
std::string family_scope(const std::string& family, std::size_t scenes);

// One section per family of `rows` (in the order the families first appear).
std::vector<ReportSection> summarize_part(const std::string& part, TableLayout layout, const std::vector<EpisodeRow>& rows);

// The claims of the paper checked per family, from the Table I and II sections of that family
// (reduction claims paired over the Table I episodes).
struct FamilyClaims {
  std::string family, scope;
  PaperClaims claims;
};
std::vector<FamilyClaims> claims_by_family(const std::vector<ReportSection>& table1,
                                           const std::vector<ReportSection>& table2);

}  // namespace occnav
