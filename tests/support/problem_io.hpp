// Recorded solver problems as text: one ProblemSpec per "problem" record with its branches and
// circles, at full double precision, so a problem met in an episode can be solved again later
// (bench_ipopt_compare --save/--problems, regression tests under tests/data/solver/). Lines
// starting with '#' are comments.
//
//   problem SOURCE STEP N dt N_c consensus_on_inputs x y theta v omega v_ref w_acc w_vel w_guide
//           rho_kin rho_obs rho_risk rho_input v_min v_max kappa_max a_max n_branches
//   branch gx gy consensus_weight n_obstacles n_risk        (n_branches times)
//   circle cx cy vx vy r                                    (n_obstacles + n_risk times)
//   gcircle cx cy vx vy r r_start growth                    (in place of circle: a growing risk circle)
//   scircle cx cy vx vy r speed_gain speed_gain2            (in place of circle: a speed-dependent one)
//   ... segment a [offset o]                                (any circle record may end so: body_half_length, body_offset)
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "occnav/solver/problem.hpp"

namespace occnav::solver {

struct RecordedProblem {
  std::string source;  // where it was met (a scenario name), one word
  int step = 0;        // control step
  ProblemSpec problem;
};

void write_problems(std::ostream& out, const std::vector<RecordedProblem>& problems);
// Throws std::runtime_error naming `name` on a malformed or invalid record.
std::vector<RecordedProblem> read_problems(std::istream& in, const std::string& name);
std::vector<RecordedProblem> read_problems_file(const std::string& path);

// Set-up of hand-built test and benchmark problems: throws std::runtime_error with
// check.describe() (prefixed by `what`) when `check` is not ok.
void demand_ok(const InputCheck& check, const std::string& what = "test problem");

}  // namespace occnav::solver
