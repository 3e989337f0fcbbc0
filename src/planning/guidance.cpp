// Visibility-PRM guidance (Siméon, Laumond and Nissoux 2000, as cited by the paper through de
// Groot et al., ICRA 2023); see guidance.hpp for the algorithm and its parameters.
#include "occnav/planning/guidance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "occnav/core/rng.hpp"
#include "occnav/planning/footprint.hpp"
#include "occnav/planning/occlusion.hpp"
#include "occnav/planning/polyline.hpp"

namespace occnav {

namespace {

// True when segment [a, b] comes within r of c (squared arithmetic, no sqrt).
bool segment_meets(Vec2 a, Vec2 b, const Circle& c) {
  const Vec2 ab = b - a;
  const double len2 = squared_norm(ab);
  double t = len2 > 0.0 ? dot(c.c - a, ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return squared_norm(c.c - (a + ab * t)) <= c.r * c.r;
}

}  // namespace

const char* to_string(GuidanceStatus s) {
  switch (s) {
    case GuidanceStatus::kDirect: return "direct";
    case GuidanceStatus::kRoadmap: return "roadmap";
    case GuidanceStatus::kFallback: return "fallback";
  }
  return "unknown";
}

GuidancePlanner::GuidancePlanner(GuidanceParams params) : params_(params) {
  // Workspace sized once: at most samples + 2 nodes, two edges per connector.
  const auto n = static_cast<std::size_t>(std::max(params_.samples, 0) + 2);
  inflated_.reserve(64);
  contains_start_.reserve(64);
  nodes_.reserve(n);
  parent_.reserve(n);
  guards_.reserve(n);
  seen_roots_.reserve(n);
  seen_guards_.reserve(n);
  edges_.reserve(2 * n);
  seen_len_.reserve(n);
  conn_guards_.reserve(n);
  conn_len_.reserve(n);
  guard_slot_.reserve(n);
  stride_ = n;
  guard_dist_.assign(n * n, 0.0);
  dist_.reserve(n);
  prev_.reserve(n);
  done_.reserve(n);
  raw_path_.reserve(n);
  dense_.reserve(256);
  path_.reserve(256);
}

bool GuidancePlanner::point_free(Vec2 p) const {
  for (const Circle& c : inflated_)
    if (squared_norm(p - c.c) <= c.r * c.r) return false;
  return true;
}

bool GuidancePlanner::segment_free(Vec2 a, Vec2 b) const {
  for (const Circle& c : inflated_)
    if (segment_meets(a, b, c)) return false;
  return true;
}

bool GuidancePlanner::segment_free_from_start(Vec2 b) const {
  // Circles that already contain the robot do not block its way out.
  const Vec2 a = nodes_.front();
  for (std::size_t k = 0; k < inflated_.size(); ++k)
    if (!contains_start_[k] && segment_meets(a, b, inflated_[k])) return false;
  return true;
}

int GuidancePlanner::find(int i) {
  // Union-find with path halving.
  while (parent_[static_cast<std::size_t>(i)] != i) {
    auto& pi = parent_[static_cast<std::size_t>(i)];
    pi = parent_[static_cast<std::size_t>(pi)];
    i = pi;
  }
  return i;
}

double GuidancePlanner::guard_distance(int g1, int g2) const {
  const auto a = static_cast<std::size_t>(guard_slot_[static_cast<std::size_t>(g1)]);
  const auto b = static_cast<std::size_t>(guard_slot_[static_cast<std::size_t>(g2)]);
  return guard_dist_[a * stride_ + b];
}

void GuidancePlanner::add_guard(Vec2 q) {
  const int id = static_cast<int>(nodes_.size());
  const std::size_t slot = guards_.size();
  nodes_.push_back(q);
  parent_.push_back(id);
  guard_slot_.push_back(static_cast<int>(slot));
  guards_.push_back(id);
  // A new guard is unreachable from every other guard so far.
  for (std::size_t k = 0; k < slot; ++k) {
    guard_dist_[slot * stride_ + k] = std::numeric_limits<double>::infinity();
    guard_dist_[k * stride_ + slot] = std::numeric_limits<double>::infinity();
  }
  guard_dist_[slot * stride_ + slot] = 0.0;
}

void GuidancePlanner::add_connector(Vec2 q) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.push_back(q);
  parent_.push_back(id);
  guard_slot_.push_back(-1);
  const std::size_t g_count = guards_.size();
  for (std::size_t k = 0; k < conn_guards_.size(); ++k) {
    const int g = conn_guards_[k];
    edges_.push_back({id, g, conn_len_[k]});
    parent_[static_cast<std::size_t>(find(g))] = find(id);
  }
  // Guard-to-guard roadmap distances through q: each pair (s, t) of its guards is an edge of
  // length l_s + l_t; relax every pair (a, b) over it (exact for a single inserted edge).
  for (std::size_t k = 0; k < conn_guards_.size(); ++k) {
    for (std::size_t m = k + 1; m < conn_guards_.size(); ++m) {
      const auto s = static_cast<std::size_t>(guard_slot_[static_cast<std::size_t>(conn_guards_[k])]);
      const auto t = static_cast<std::size_t>(guard_slot_[static_cast<std::size_t>(conn_guards_[m])]);
      const double via = conn_len_[k] + conn_len_[m];
      for (std::size_t a = 0; a < g_count; ++a) {
        const double as = guard_dist_[a * stride_ + s], at = guard_dist_[a * stride_ + t];
        for (std::size_t b = 0; b < g_count; ++b) {
          double& ab = guard_dist_[a * stride_ + b];
          ab = std::min({ab, as + via + guard_dist_[t * stride_ + b], at + via + guard_dist_[s * stride_ + b]});
        }
      }
    }
  }
}

Vec2 GuidancePlanner::point_at_arc_length(const std::vector<Vec2>& polyline, double s) {
  if (polyline.empty()) return {};
  if (s <= 0.0) return polyline.front();
  for (std::size_t k = 1; k < polyline.size(); ++k) {
    const double len = distance(polyline[k - 1], polyline[k]);
    if (s <= len && len > 0.0) return polyline[k - 1] + (polyline[k] - polyline[k - 1]) * (s / len);
    s -= len;
  }
  return polyline.back();
}

void GuidancePlanner::smooth_path() {
  // Resample the raw path every shortcut_step metres (vertices kept).
  dense_.clear();
  dense_.push_back(raw_path_.front());
  const double step = std::max(params_.shortcut_step, 1e-3);
  for (std::size_t k = 1; k < raw_path_.size(); ++k) {
    const Vec2 a = raw_path_[k - 1], b = raw_path_[k];
    const int n = std::max(1, static_cast<int>(std::ceil(distance(a, b) / step)));
    for (int m = 1; m <= n; ++m) dense_.push_back(a + (b - a) * (static_cast<double>(m) / n));
  }
  // Greedy shortcut: from each kept point, jump to the last consecutive point still in sight.
  path_.clear();
  path_.push_back(dense_.front());
  const std::size_t last = dense_.size() - 1;
  std::size_t i = 0;
  while (i < last) {
    std::size_t j = i + 1;  // always visible: a piece of a free roadmap edge
    const auto sees = [&](std::size_t to) {
      return i == 0 ? segment_free_from_start(dense_[to]) : segment_free(dense_[i], dense_[to]);
    };
    while (j < last && sees(j + 1)) ++j;
    path_.push_back(dense_[j]);
    i = j;
  }
}

GuidanceResult GuidancePlanner::plan(const Observation& obs, std::uint64_t seed) {
  GuidanceResult res;
  const Vec2 start = obs.pose.p;

  // 1. Visible obstacles' cover circles (box_cover) inflated by the robot's radius + margin.
  inflate_ = (obs.robot != nullptr ? body_shape(*obs.robot, params_.footprint).radius : 0.0) + params_.margin;
  inflated_.clear();
  contains_start_.clear();
  // Each obstacle as the circles of its cover (obstacle_cover: a square block is its bounding
  // circle, an elongated box or wall a row of small circles, another shape its parts' covers; the
  // circles the solver's obstacle constraints use; a building split into a grid with all its
  // cells, not only the ring the solver needs, so that a point inside it is not free).
  thread_local std::vector<Circle> cover;
  for (const VisibleObstacle& o : obs.obstacles) {
    obstacle_cover(o, cover, CoverFill::kFull);
    for (const Circle& piece : cover) {
      const Circle c{piece.c, piece.r + inflate_};
      inflated_.push_back(c);
      contains_start_.push_back(squared_norm(start - c.c) <= c.r * c.r ? 1 : 0);
    }
  }

  // The target: the goal, or with a bending reference path the point of the path v_ref·T_h
  // (at least lookahead_min) ahead of the robot's progress along it, moved forward or sideways to
  // the first free spot; the rest of the path from there is appended to the result.
  const std::vector<Vec2>* ref = obs.reference_path;
  const bool follow = params_.follow_path && ref != nullptr && ref->size() >= 3;
  Vec2 goal = obs.goal;
  double s_target = 0.0, ref_length = 0.0;
  if (follow) {
    ref_length = polyline_length(*ref);
    if (obs.step == 0 || !(progress_ >= 0.0)) progress_ = polyline_project(*ref, start, 1.0, 0.0);
    else progress_ = std::max(progress_, polyline_project(*ref, start, progress_ - 1.0, progress_ + params_.progress_window));
    const double reach = std::max(std::max(obs.v_ref, 0.0) * params_.horizon_time, params_.lookahead_min);
    s_target = std::min(progress_ + reach, ref_length);
    Vec2 n;
    polyline_frame_at(*ref, s_target, goal, n);
    if (!point_free(goal) && s_target < ref_length) {
      bool found = false;
      for (double ds = 0.0; ds <= params_.window_ahead + 4.0 && !found; ds += 0.5)
        for (double dd = 0.0; dd <= params_.path_half_width && !found; dd += 0.5)
          for (double side : {1.0, -1.0}) {
            Vec2 q, nq;
            polyline_frame_at(*ref, std::min(s_target + ds, ref_length), q, nq);
            q = q + nq * (side * dd);
            if (point_free(q)) {
              goal = q;
              s_target = std::min(s_target + ds, ref_length);
              found = true;
              break;
            }
          }
    }
  }

  // Start and goal are the first two guards, each its own component.
  nodes_.clear();
  parent_.clear();
  guards_.clear();
  edges_.clear();
  path_.clear();
  guard_slot_.clear();
  add_guard(start);
  add_guard(goal);

  const auto finish = [&](GuidanceStatus status) {
    if (status == GuidanceStatus::kFallback || status == GuidanceStatus::kDirect) {
      path_.clear();
      path_.push_back(start);
      path_.push_back(goal);
    }
    if (follow && s_target < ref_length) {
      // The reference path beyond the target, to its end (the goal).
      double s0 = 0.0;
      for (std::size_t k = 1; k < ref->size(); ++k) {
        s0 += distance((*ref)[k - 1], (*ref)[k]);
        if (s0 > s_target + 1e-9) path_.push_back((*ref)[k]);
      }
      if (path_.back() != obs.goal) path_.push_back(obs.goal);
    }
    res.status = status;
    res.fallback = status == GuidanceStatus::kFallback;
    res.path_length = 0.0;
    for (std::size_t k = 1; k < path_.size(); ++k) res.path_length += distance(path_[k - 1], path_[k]);
    // 5. Guidance point at arc length v_ref·T_h, clamped to the goal.
    res.point = point_at_arc_length(path_, std::max(obs.v_ref, 0.0) * params_.horizon_time);
    res.guards = static_cast<int>(guards_.size());
    res.connectors = static_cast<int>(nodes_.size() - guards_.size());
    return res;
  };

  if (!point_free(goal)) return finish(GuidanceStatus::kFallback);
  if (segment_free_from_start(goal)) return finish(GuidanceStatus::kDirect);

  // 2. Sampling window aligned with robot → goal, or the corridor along the reference path.
  const double goal_dist = distance(start, goal);
  const Vec2 u = (goal - start) / goal_dist;  // goal_dist > 0 here: a free zero-length path is direct
  const Vec2 n = perp(u);
  const double ahead = std::min(goal_dist, obs.sensor.range) + params_.window_ahead;
  const double s_lo = progress_ - params_.window_back, s_hi = s_target + params_.window_ahead;
  Rng rng(seed);

  // 3. Visibility-PRM: keep guards and connectors only.
  for (int s = 0; s < params_.samples; ++s) {
    Vec2 q;
    if (follow) {
      const double along = rng.uniform(s_lo, s_hi);
      const double across = rng.uniform(-params_.path_half_width, params_.path_half_width);
      Vec2 c, cn;
      polyline_frame_at(*ref, along, c, cn);
      q = c + cn * across;
    } else {
      const double a = rng.uniform(-params_.window_back, ahead);
      const double b = rng.uniform(-params_.window_half_width, params_.window_half_width);
      q = start + u * a + n * b;
    }
    if (!point_free(q)) continue;
    // Every guard q can see, with its component.
    seen_roots_.clear();
    seen_guards_.clear();
    seen_len_.clear();
    for (const int g : guards_) {
      const Vec2 pg = nodes_[static_cast<std::size_t>(g)];
      const bool visible = g == 0 ? segment_free_from_start(q) : segment_free(pg, q);
      if (!visible) continue;
      seen_guards_.push_back(g);
      seen_roots_.push_back(find(g));
      seen_len_.push_back(distance(q, pg));
    }
    if (seen_guards_.empty()) {
      // Guard: sees no guard; a new component.
      add_guard(q);
      continue;
    }
    // Connector: the first visible guard of each distinct component, when there are two or more.
    conn_guards_.clear();
    conn_len_.clear();
    for (std::size_t k = 0; k < seen_guards_.size(); ++k) {
      bool first = true;
      for (std::size_t m = 0; m < k; ++m) first = first && seen_roots_[m] != seen_roots_[k];
      if (!first) continue;
      conn_guards_.push_back(seen_guards_[k]);
      conn_len_.push_back(seen_len_[k]);
    }
    if (conn_guards_.size() >= 2) {
      add_connector(q);
      continue;
    }
    // Useful cycle: two guards of one component much farther apart on the roadmap than via q.
    if (params_.useful_cycle_ratio <= 0.0 || seen_guards_.size() < 2) continue;  // discarded
    double best_ratio = params_.useful_cycle_ratio;
    int best_a = -1, best_b = -1;
    for (std::size_t k = 0; k < seen_guards_.size(); ++k) {
      for (std::size_t m = k + 1; m < seen_guards_.size(); ++m) {
        const double via = seen_len_[k] + seen_len_[m];
        const double on_map = guard_distance(seen_guards_[k], seen_guards_[m]);
        if (via > 0.0 && on_map > best_ratio * via) {
          best_ratio = on_map / via;
          best_a = static_cast<int>(k);
          best_b = static_cast<int>(m);
        }
      }
    }
    if (best_a < 0) continue;  // discarded
    conn_guards_.clear();
    conn_len_.clear();
    for (const int k : {best_a, best_b}) {
      conn_guards_.push_back(seen_guards_[static_cast<std::size_t>(k)]);
      conn_len_.push_back(seen_len_[static_cast<std::size_t>(k)]);
    }
    add_connector(q);
  }
  if (find(0) != find(1)) return finish(GuidanceStatus::kFallback);

  // 4. Dijkstra from the start (node 0) to the goal (node 1); O(V·E), the roadmap is small.
  const std::size_t v = nodes_.size();
  dist_.assign(v, std::numeric_limits<double>::infinity());
  prev_.assign(v, -1);
  done_.assign(v, 0);
  dist_[0] = 0.0;
  for (;;) {
    int best = -1;
    for (std::size_t k = 0; k < v; ++k)
      if (!done_[k] && (best < 0 || dist_[k] < dist_[static_cast<std::size_t>(best)])) best = static_cast<int>(k);
    if (best < 0 || !std::isfinite(dist_[static_cast<std::size_t>(best)]) || best == 1) break;
    done_[static_cast<std::size_t>(best)] = 1;
    for (const Edge& e : edges_) {
      const int other = e.a == best ? e.b : (e.b == best ? e.a : -1);
      if (other < 0) continue;
      const double d = dist_[static_cast<std::size_t>(best)] + e.length;
      if (d < dist_[static_cast<std::size_t>(other)]) {
        dist_[static_cast<std::size_t>(other)] = d;
        prev_[static_cast<std::size_t>(other)] = best;
      }
    }
  }
  raw_path_.clear();
  for (int k = 1; k >= 0; k = prev_[static_cast<std::size_t>(k)]) raw_path_.push_back(nodes_[static_cast<std::size_t>(k)]);
  std::reverse(raw_path_.begin(), raw_path_.end());

  // Shortcutting, then the guidance point.
  smooth_path();
  return finish(GuidanceStatus::kRoadmap);
}

}  // namespace occnav
