// The robustness table (`occnav table DB --layout robustness`): per planner, over the finished
// episodes of a results database (typically scenarios/suites/robustness.yaml),
//
//   safe          episodes that reached the goal without any collision
//   mover / static  episodes with a collision with a mover (an obstacle with a motion) / a static one
//   stalls        episodes ended by the stall rule; of them, those with more than 1 m of clearance
//                 when it fired (a robot with room to move that stood still)
//   timeouts      episodes that neither reached the goal nor stalled (time limit)
//   fallbacks     control steps that used the fallback, summed, and the episodes with any
//   reference-safe  of the scenes some reference planner (mpc-best or the tracker) got through
//                 safely, the share this planner got through safely too (scenes are matched by
//                 scenario name and episode seed; "n/a" without reference runs)
//
// Every cell is computed from the metrics the episodes stored (success, collision_mover,
// collision_static, stalled, stall_clearance, fallback_count).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "occnav/sweep/results_db.hpp"
#include "occnav/report/table.hpp"

namespace occnav {

struct RobustnessRow {
  std::string planner;
  std::string variant;              // grid point ("" when none)
  std::size_t episodes = 0;         // finished (ok) episodes
  std::size_t failed = 0;           // episodes stored as failed (not counted elsewhere)
  std::size_t safe = 0;             // goal reached, no collision
  std::size_t collision_mover = 0;
  std::size_t collision_static = 0;
  std::size_t stalls = 0;
  std::size_t stalls_with_room = 0; // stall_clearance > 1 m
  std::size_t timeouts = 0;         // neither goal nor stall
  long fallback_steps = 0;
  std::size_t fallback_episodes = 0;
  std::size_t reference_scenes = 0; // scenes a reference planner got through safely
  std::size_t reference_safe = 0;   // ... of which this planner too
};

struct RobustnessTable {
  TableFilter filter;
  std::vector<std::string> reference_planners;  // present in the data
  std::vector<RobustnessRow> rows;              // the paper's planner order, then the registry's
};

// The clearance above which a stall counts as "with room", m.
inline constexpr double kStallRoomClearance = 1.0;

// InputError when no episode matches the filter.
RobustnessTable build_robustness_table(const std::vector<EpisodeRow>& episodes, const TableFilter& filter = {});
std::string format_robustness_table(const RobustnessTable& table, TableFormat format);

}  // namespace occnav
