// Small crafted problems shared by the solver tests and the solver benchmark.
#pragma once

#include "occnav/solver/consensus_solver.hpp"
#include "support/problem_io.hpp"

#include <cmath>

namespace occnav::solver::testing {

// One branch from rest at the origin heading +x, guidance point straight ahead, no circles.
inline ProblemSpec straight_run(double guidance_x = 10.8) {
  ProblemSpec p;
  p.n_branches = 1;
  p.limits.v_max = 3.0;
  p.branches[0].guidance = {guidance_x, 0.0};
  return p;
}

// Three CMPC-like branches: common visible obstacles (one moving), per-branch risk circles,
// `circles_per_branch` circles in all for each branch.
inline ProblemSpec three_branch(int circles_per_branch = 10, double x0 = 0.0) {
  ProblemSpec p;
  p.n_branches = 3;
  p.s0 = {x0, 0.0, 0.0};
  p.u_prev = {1.2, 0.0};
  p.limits.v_max = 2.5;
  p.limits.kappa_max = 1.5;
  for (int z = 0; z < 3; ++z) {
    BranchSpec& b = p.branches[z];
    b.guidance = {x0 + 11.0, 0.3};
    b.consensus_weight = 1.0 / 3.0;
    const int n_risk = z == 0 ? 0 : 4;
    const int n_obs = circles_per_branch - n_risk;
    for (int j = 0; j < n_obs; ++j) {
      MovingCircle c;
      // Obstacles staggered on both sides of the lane, a few ahead of the robot, one moving.
      const double side = (j % 2 == 0) ? 1.0 : -1.0;
      c.c0 = {3.0 + 2.5 * j, side * (1.6 + 0.3 * (j % 3))};
      c.r = 0.9;
      if (j == 1) c.vel = {0.0, 0.3};
      demand_ok(b.add_obstacle(c));
    }
    const double risk_r = z == 1 ? 0.5 : 0.9;  // branch 2 assumes the faster hidden obstacle
    for (int j = 0; j < n_risk; ++j)
      demand_ok(b.add_risk({4.5 + 1.5 * j, (j % 2 == 0 ? 1.0 : -1.0) * 1.3}, risk_r));
  }
  return p;
}

// Advances a problem one control step along the solver's branch-0 first input (closed loop).
inline void advance(ProblemSpec& p, const ConsensusSolver& s) {
  const Input u = s.input(0, 0);
  p.s0 = unicycle_step(p.s0, u, p.dt);
  p.u_prev = u;
  for (int z = 0; z < p.n_branches; ++z) {
    BranchSpec& b = p.branches[z];
    b.guidance.x() += u(0) * p.dt;
    for (int j = 0; j < b.n_obstacles; ++j) b.circles[j].c0 += b.circles[j].vel * p.dt;
  }
}

}  // namespace occnav::solver::testing
