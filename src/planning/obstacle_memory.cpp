#include "occnav/planning/obstacle_memory.hpp"

#include <algorithm>

namespace occnav {

namespace {
constexpr double kAtRest = 1e-6;  // squared speed below which an obstacle is at rest, m²/s²
}  // namespace

void ObstacleMemory::clear() {
  entries_.clear();
  tracks_.clear();
  moved_.clear();
}

bool ObstacleMemory::remembers(int id) const {
  return std::any_of(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.last.id == id; });
}

void ObstacleMemory::update(const Observation& obs) {
  if (!params_.enabled) return;
  for (const VisibleObstacle& o : obs.obstacles) {
    const bool moving = squared_norm(o.velocity) > kAtRest;
    if (moving && std::find(moved_.begin(), moved_.end(), o.id) == moved_.end()) moved_.push_back(o.id);
    const auto it = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.last.id == o.id; });
    if (moving || std::find(moved_.begin(), moved_.end(), o.id) != moved_.end()) {
      if (it != entries_.end()) entries_.erase(it);
      // Tracks: refreshed while seen (a mover seen at rest again is tracked standing).
      const auto tr = std::find_if(tracks_.begin(), tracks_.end(), [&](const Entry& e) { return e.last.id == o.id; });
      if (tr != tracks_.end()) *tr = Entry{o, obs.t};
      else tracks_.push_back(Entry{o, obs.t});
      continue;
    }
    if (it != entries_.end()) *it = Entry{o, obs.t};
    else entries_.push_back(Entry{o, obs.t});
  }
  entries_.erase(std::remove_if(entries_.begin(), entries_.end(),
                                [&](const Entry& e) {
                                  return obs.t - e.t_seen > params_.forget_after ||
                                         distance(e.last.bound.c, obs.pose.p) - e.last.bound.r > params_.max_distance;
                                }),
                 entries_.end());
  tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(),
                               [&](const Entry& e) { return obs.t - e.t_seen > params_.track_time; }),
                tracks_.end());
}

const Observation& ObstacleMemory::augment(const Observation& obs, Observation& out) const {
  out = obs;
  if (!params_.enabled) return out;
  const auto in_view = [&](const Entry& e) {
    return std::any_of(obs.obstacles.begin(), obs.obstacles.end(), [&](const VisibleObstacle& o) { return o.id == e.last.id; });
  };
  for (const Entry& e : entries_)
    if (!in_view(e)) {
      out.obstacles.push_back(e.last);
      out.obstacles.back().remembered = true;
    }
  for (const Entry& e : tracks_) {
    if (in_view(e)) continue;
    // Constant velocity from where it was last seen.
    VisibleObstacle o = e.last;
    const Vec2 shift = o.velocity * (obs.t - e.t_seen);
    o.box.c = o.box.c + shift;
    o.bound.c = o.bound.c + shift;
    for (ObstaclePart& p : o.parts) p.box.c = p.box.c + shift;
    out.obstacles.push_back(o);
  }
  return out;
}

}  // namespace occnav
