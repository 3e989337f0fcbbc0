// Guidance point for the horizon end (the target of C_guide in eq. (cost)) from a visibility-PRM
// over the visible obstacles (the paper's "Visual-PRM"; de Groot et al., ICRA 2023; Siméon,
// Laumond and Nissoux, 2000).
//
// One call of GuidancePlanner::plan():
//   1. Obstacles: the bounding circles of the visible obstacles at their current positions,
//      inflated by the robot's radius (its bounding radius, or W/2 with
//      GuidanceParams::footprint a capsule) + `margin`. (A snapshot: no space-time sampling.)
//      Obstacles whose inflated circle already contains the robot are ignored for the edges that
//      leave the start, so a robot brushing an inflated circle can still leave it.
//   2. Sampling window: a rectangle aligned with the robot→goal direction u, spanning
//      [−window_back, min(‖goal − p‖, sensor.range) + window_ahead] along u and
//      ±window_half_width across it. Samples are drawn uniformly from it with occnav::Rng seeded
//      by the caller's `seed` (use derive_seed(obs.seed, obs.step)); samples inside an inflated
//      circle are discarded. Exactly `samples` draws are made, so the cost is bounded.
//   3. Visibility-PRM: start and goal are the first two guards, each its own component. A free
//      sample that sees no guard becomes a new guard (new component); one that sees guards of two
//      or more different components becomes a connector, joined by an edge to one guard of each
//      such component, which are merged. Extension (Nieuwenhuisen and Overmars' "useful
//      cycles"): a sample that sees two guards g1, g2 of the SAME component is also kept as a
//      connector when the roadmap distance between them exceeds useful_cycle_ratio × (‖q − g1‖ +
//      ‖q − g2‖); without it the roadmap is a tree holding only the first topology found, and
//      with per-step seeds the guidance could flip between gaps from step to step. Every other
//      sample is discarded. "Sees" = the straight segment misses every inflated circle. If the
//      start sees the goal, the roadmap is skipped.
//   4. Path: Dijkstra (Euclidean edge lengths) from start to goal over the roadmap, then
//      deterministic shortcutting: the path is resampled every `shortcut_step` metres and, from
//      each kept point, the walk jumps to the last consecutive point it can still see.
//   5. Guidance point: the point at arc length v_ref·horizon_time from the robot along the path,
//      clamped to the goal.
//   Fallback (status kFallback, `fallback` true): goal inside an inflated circle, or start and
//   goal not connected after all samples. The path is then the straight segment robot → goal and
//   the guidance point is taken on it the same way.
//
// Workspace: all buffers are members sized at construction (samples + 2 nodes, and a
// (samples + 2)² table of guard-to-guard roadmap distances, ≈ 330 kB at 200 samples), so plan()
// does not allocate unless there are more than 64 obstacles or a path needs more than 256
// resampled points (then a buffer grows once and is reused).
//
// Cost: about 60 µs mean, 160 µs max, for 20 random obstacles and 200 samples (-O2, this
// machine, a throwaway timing loop; the Google Benchmark belongs in tests/bench/).
#pragma once

#include <cstdint>
#include <vector>

#include "occnav/core/geometry.hpp"
#include "occnav/planning/footprint.hpp"
#include "occnav/planning/observation.hpp"

namespace occnav {

struct GuidanceParams {
  int samples = 200;               // sample draws per call (free or not)
  double margin = 0.1;             // inflation beyond the robot's bounding radius, m
  // The robot's radius in the inflation: its footprint's (footprint.hpp) swept radius, so W/2 for
  // a capsule, the bounding radius for the circle. The path is the centre's and a car drives along
  // it nearly aligned, so its half-width, not its half-diagonal, must clear an obstacle beside it.
  FootprintModel footprint = FootprintModel::kCircle;
  double horizon_time = 6.0;       // T_h = N·dt, s (paper: 24 × 0.25 s)
  double window_back = 1.0;        // sampling window behind the robot, along robot→goal, m
  double window_ahead = 2.0;       // beyond min(goal distance, sensor range), m
  double window_half_width = 6.0;  // half width across robot→goal, m
  double shortcut_step = 0.5;      // resampling step of the shortcutting pass, m
  double useful_cycle_ratio = 1.05;  // keep a same-component connector when it shortens by this factor; ≤ 0 disables
  // Follow a bending reference path (three or more points): the target is the path's point
  // max(v_ref·T_h, lookahead_min) ahead of the robot's progress along it, and samples are drawn in
  // a corridor of ±path_half_width around the path (false: head for the goal, as with a straight path).
  bool follow_path = true;
  double lookahead_min = 4.0;      // m
  double path_half_width = 4.0;    // m
  double progress_window = 6.0;    // progress along the path is searched up to this far ahead per call, m
};

enum class GuidanceStatus {
  kDirect,    // the goal is visible from the start: straight path
  kRoadmap,   // path found through the visibility roadmap
  kFallback,  // no path (goal blocked or disconnected): straight line to the goal
};
const char* to_string(GuidanceStatus s);

struct GuidanceResult {
  Vec2 point;                 // guidance point for the horizon end, world, m
  GuidanceStatus status = GuidanceStatus::kFallback;
  bool fallback = true;       // status == kFallback
  double path_length = 0.0;   // length of the (smoothed) path, m
  int guards = 0;             // roadmap size (start and goal included)
  int connectors = 0;
};

class GuidancePlanner {
 public:
  explicit GuidancePlanner(GuidanceParams params = {});

  // Plans from obs.pose.p to obs.goal with speed obs.v_ref; `seed` seeds the sampler.
  GuidanceResult plan(const Observation& obs, std::uint64_t seed);

  const GuidanceParams& params() const { return params_; }
  // The path of the last call, robot first, goal last (smoothed; the straight line on fallback).
  const std::vector<Vec2>& path() const { return path_; }
  // Roadmap of the last call: nodes (0 = start, 1 = goal) and edges as node-index pairs.
  const std::vector<Vec2>& nodes() const { return nodes_; }
  struct Edge {
    int a = 0;
    int b = 0;
    double length = 0.0;  // m
  };
  const std::vector<Edge>& edges() const { return edges_; }
  // Inflated obstacle circles of the last call.
  const std::vector<Circle>& inflated() const { return inflated_; }

  // Point at arc length s (m) along a polyline, clamped to its ends.
  static Vec2 point_at_arc_length(const std::vector<Vec2>& polyline, double s);

 private:
  bool segment_free(Vec2 a, Vec2 b) const;
  bool segment_free_from_start(Vec2 b) const;
  bool point_free(Vec2 p) const;
  int find(int i);
  void add_guard(Vec2 q);
  void add_connector(Vec2 q);  // joins conn_guards_ (lengths conn_len_)
  double guard_distance(int g1, int g2) const;
  void smooth_path();

  GuidanceParams params_;
  std::vector<Circle> inflated_;
  double inflate_ = 0.0;                       // robot radius + margin, m
  double progress_ = -1.0;                     // arc length reached along the reference path, m
  std::vector<unsigned char> contains_start_;  // inflated_[k] contains the start
  std::vector<Vec2> nodes_;
  std::vector<int> parent_;                    // union-find over nodes
  std::vector<int> guards_;                    // node indices of the guards, in creation order
  std::vector<int> seen_roots_;                // per-sample scratch: components seen
  std::vector<int> seen_guards_;
  std::vector<double> seen_len_;               // per-sample scratch: distance to each seen guard
  std::vector<int> conn_guards_;               // guards the next connector joins
  std::vector<double> conn_len_;
  std::vector<int> guard_slot_;                // node index → row in guard_dist_ (−1 for connectors)
  std::vector<double> guard_dist_;             // roadmap distances between guards, (samples+2)² row-major
  std::size_t stride_ = 0;
  std::vector<Edge> edges_;
  std::vector<double> dist_;
  std::vector<int> prev_;
  std::vector<unsigned char> done_;
  std::vector<Vec2> raw_path_;
  std::vector<Vec2> dense_;
  std::vector<Vec2> path_;
};

}  // namespace occnav
