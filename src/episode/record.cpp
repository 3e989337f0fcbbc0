#include "occnav/episode/record.hpp"

namespace occnav {

const char* to_string(EventKind k) {
  switch (k) {
    case EventKind::kFirstSeen: return "first_seen";
    case EventKind::kMoverStarted: return "mover_started";
    case EventKind::kCollision: return "collision";
    case EventKind::kClosestApproach: return "closest_approach";
    case EventKind::kGoalReached: return "goal_reached";
    case EventKind::kStalled: return "stalled";
  }
  return "unknown";
}

std::optional<EventKind> event_kind_from(std::string_view name) {
  for (EventKind k : kEventKinds)
    if (name == to_string(k)) return k;
  return std::nullopt;
}

}  // namespace occnav
