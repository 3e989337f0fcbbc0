// A hand-made recorded step in the paper's setting (robot entering a field of 1.5 m boxes, three
// CMPC branches with a consensus segment, risk regions, occluded regions, a guidance path), for
// the render tests and benchmark. Deterministic: no RNG, no clock.
#pragma once

#include <cmath>
#include <vector>

#include "occnav/episode/record.hpp"
#include "occnav/scenario/scenario.hpp"

namespace occnav::test {

inline Scenario demo_scenario() {
  Scenario s;
  s.name = "render-demo";
  s.robot.start = {{0.0, 0.0}, 0.0};
  s.robot.goal = {24.0, 0.0};
  s.reference_path = {{0.0, 0.0}, {24.0, 0.0}};
  const Vec2 centres[] = {{9.0, 1.6}, {9.5, -1.9}, {12.5, 0.3}, {13.0, 3.2}, {15.5, -2.2}, {16.0, 1.8}, {11.0, -4.5}};
  for (int i = 0; i < 7; ++i) {
    ObstacleSpec o;
    o.name = "box_" + std::to_string(i);
    o.box = {centres[i], {1.5, 1.5}, 0.0};
    if (i == 3) o.motion = LateralMotion{2.0, -0.8, 4.0};
    s.obstacles.push_back(o);
  }
  return s;
}

// The step at t = 8 s of a made-up episode: robot at (6, 0.2), obstacles 0, 1 visible.
inline RecordedStep demo_step(const Scenario& s) {
  RecordedStep st;
  st.t = 8.0;
  st.pose = {{6.0, 0.2}, 0.08};
  st.v = 1.6;
  st.steer = 0.25;
  st.velocity = unit(st.pose.theta) * st.v;
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    RecordedObstacle o;
    o.box = s.obstacles[i].box;
    o.visible = i <= 1 || i == 6;
    o.moving = s.obstacles[i].motion.has_value();
    st.obstacles.push_back(o);
  }
  Plan& p = st.plan;
  p.consensus_steps = 8;
  const char* labels[] = {"no risk", "v_obs=0.5", "v_obs=1.0"};
  const double bend[] = {0.02, -0.05, -0.11};
  for (int b = 0; b < 3; ++b) {
    PlannedTrajectory tr;
    tr.label = labels[b];
    Pose q = st.pose;
    for (int k = 0; k <= 24; ++k) {
      tr.states.push_back(q);
      const double omega = k < 8 ? 0.05 : bend[b] * (k - 7) * 0.25;
      q.theta += omega * 0.25;
      q.p += unit(q.theta) * (1.6 * 0.25 * (1.0 - 0.01 * b * k));
      if (k < 24) tr.inputs.push_back({1.6, omega});
    }
    p.branches.push_back(tr);
  }
  // Two occluded regions (behind boxes 0 and 1) and two risk circles per tangent line and branch.
  for (int i = 0; i < 2; ++i) {
    const Circle occ = s.obstacles[i].box.bounding_circle();
    const Vec2 d = occ.c - st.pose.p;
    const double a = std::atan2(d.y, d.x), half = std::asin(occ.r / norm(d));
    p.occluded_regions.push_back({st.pose.p, a - half, a + half, occ, 9.0});
    for (int b = 1; b < 3; ++b)
      for (double side : {-1.0, 1.0})
        for (int k = 0; k < 2; ++k) {
          const double dist = std::sqrt(squared_norm(d) - occ.r * occ.r) + 0.8 * k;
          const Vec2 c = st.pose.p + unit(a + side * half) * dist;
          p.risk_regions.push_back({b, {c, 0.35 + 0.25 * b * (1 + k) * 0.5}});
        }
  }
  p.guidance_path = {st.pose.p, {10.8, -0.2}, {14.2, -0.9}, {18.0, 0.0}, {24.0, 0.0}};
  p.guidance_point = {12.4, -0.5};
  return st;
}

// Driven path from the start to the demo step.
inline std::vector<Vec2> demo_driven_path() {
  std::vector<Vec2> path;
  for (int i = 0; i <= 60; ++i) {
    const double x = 6.0 * i / 60.0;
    path.push_back({x, 0.2 * std::pow(x / 6.0, 2.0)});
  }
  return path;
}

}  // namespace occnav::test
