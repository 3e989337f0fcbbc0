// A soft corridor around a bending reference path (ours; not in the paper, whose cost pulls only
// the last state s(N) to the guidance point, eq. (cost) C_guide).
//
// With only C_guide, the states between the robot and a guidance point around a corner lie on
// the chord: the plan cuts the corner, through anything the sensor has not shown (a building whose
// centre never comes into view under Assumption 1, the robustness family's L-turns and hairpins).
// The corridor adds, per planned state s(k+1), one soft half-plane, the linearisation at the
// warm start's point q_k of "at most `half_width` from the path":
//   r_k = the path's point nearest q_k (searched from the robot's progress along the path up to
//         `reach` ahead of it),   a_k = (q_k − r_k)/‖q_k − r_k‖,
//   g_k(p) = a_kᵀ(p − r_k) − half_width ≤ 0,
// priced by the solver as weight·max(0, g_k)² (solver::BranchSpec::keep_in). On a straight stretch
// this is the lateral offset. The path is taken with its corners rounded as the lateral metrics
// take it (scenario/path_frame.hpp: a fillet arc of radius `corner_radius`, shrunk where a leg is
// shorter than twice its tangent length), drawn as chords of at most 10°, so that the nearest point and a_k turn continuously around a corner; with the
// sharp polyline, states inside a turn jump from one leg's row to the other's. (Measured on the
// robustness suite, seeds 1–39: 33/33/33 goals for cmpc/cmpc0/mpc-worst with sharp corners,
// 34/33/32 rounded: no clear difference; rounding is kept for the continuity.) A point on the
// path (‖q_k − r_k‖ < 1 mm) gets no row.
//
// The caller lets a robot that is already outside back in gradually (CmpcPlanner::fill_keep_in:
// each row's edge moved out by the robot's present excess less 0.5 m/s·t_k).
//
// Only paths of three or more points bend; a straight reference path (the paper's scenes,
// `crossing`, `corridor`, `dense`) gets no corridor, as the guidance planner follows only a
// bending one (guidance.hpp).
#pragma once

#include <vector>

#include "occnav/core/geometry.hpp"
#include "occnav/scenario/path_frame.hpp"

namespace occnav {

struct PathCorridorParams {
  double half_width = 1.5;       // m; 0 turns the corridor off
  double weight = 10.0;          // price of a squared metre outside, per state
  double progress_window = 6.0;  // the robot's progress is searched up to this far ahead per call, m
  double corner_radius = PathFrame::kDefaultCornerRadius;  // fillet radius of the path's corners, m
};

// Largest angle an arc chord of the rounded path spans, rad.
inline constexpr double kCorridorChordAngle = 10.0 * kPi / 180.0;

// One half-plane aᵀp + b ≤ 0 (a = 0, b = −1: none).
struct KeepInHalfPlane {
  Vec2 a{};
  double b = -1.0;
};

class PathCorridor {
 public:
  explicit PathCorridor(PathCorridorParams p = {}) : params_(p) {}
  const PathCorridorParams& params() const { return params_; }

  // Whether the corridor applies to this path (on, and the path bends: three or more points).
  bool applies(const std::vector<Vec2>* path) const;

  // The robot's arc-length progress along the rounded `path` from its planned point: the nearest
  // point on the whole path when `first` (which also rounds the path anew), afterwards never
  // backwards and at most progress_window ahead.
  void update_progress(const std::vector<Vec2>& path, Vec2 robot, bool first);
  double progress() const { return progress_; }

  // The half-plane for a planned state whose warm-start point is `q`, its point on the rounded
  // path searched in [progress − 1 m, progress + reach]. update_progress must have been called.
  KeepInHalfPlane row(Vec2 q, double reach) const;

 private:
  PathCorridorParams params_;
  std::vector<Vec2> rounded_;  // the path's rounded polyline, made by the first update_progress
  bool rounded_ready_ = false;
  double progress_ = 0.0;
};

}  // namespace occnav
