#include "support/problem_io.hpp"

#include <fstream>
#include <istream>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace occnav::solver {

void write_problems(std::ostream& f, const std::vector<RecordedProblem>& probs) {
  const auto old_precision = f.precision(17);
  f << "# occnav CMPC problems (tests/support/problem_io.hpp)\n";
  for (const RecordedProblem& r : probs) {
    const ProblemSpec& p = r.problem;
    f << "problem " << r.source << ' ' << r.step << ' ' << p.horizon << ' ' << p.dt << ' ' << p.n_consensus << ' '
      << p.consensus_on_inputs << ' ' << p.s0.transpose() << ' ' << p.u_prev.transpose() << ' ' << p.v_ref << ' '
      << p.weights.w_acc << ' ' << p.weights.w_vel << ' ' << p.weights.w_guide << ' ' << p.penalties.rho_kin << ' '
      << p.penalties.rho_obs << ' ' << p.penalties.rho_risk << ' ' << p.penalties.rho_input << ' ' << p.limits.v_min
      << ' ' << p.limits.v_max << ' ' << p.limits.kappa_max << ' ' << p.limits.a_max << ' ' << p.n_branches << '\n';
    for (int z = 0; z < p.n_branches; ++z) {
      const BranchSpec& b = p.branches[z];
      f << "branch " << b.guidance.transpose() << ' ' << b.consensus_weight << ' ' << b.n_obstacles << ' ' << b.n_risk
        << '\n';
      for (int j = 0; j < b.n_circles(); ++j) {
        const MovingCircle& c = b.circles[j];
        // A growing circle is written as "gcircle ... r r_start growth", a speed-dependent one as
        // "scircle ... r speed_gain speed_gain2"; a fixed one as "circle ... r".
        const char* kind = c.speed_dependent() ? "scircle " : c.growth > 0.0 ? "gcircle " : "circle ";
        f << kind << c.c0.transpose() << ' ' << c.vel.transpose() << ' ' << c.r;
        if (c.speed_dependent()) f << ' ' << c.speed_gain << ' ' << c.speed_gain2;
        else if (c.growth > 0.0) f << ' ' << c.r_start << ' ' << c.growth;
        if (c.body_half_length != 0.0 || c.body_offset != 0.0) f << " segment " << c.body_half_length;
        if (c.body_offset != 0.0) f << " offset " << c.body_offset;
        f << '\n';
      }
    }
  }
  f.precision(old_precision);
}

std::vector<RecordedProblem> read_problems(std::istream& f, const std::string& name) {
  std::vector<RecordedProblem> out;
  std::string word;
  auto expect = [&](const char* w) {
    if (!(f >> word) || word != w) throw std::runtime_error(name + ": expected '" + w + "', got '" + word + "'");
  };
  while (f >> std::ws && f.peek() != EOF) {
    if (f.peek() == '#') {
      std::getline(f, word);
      continue;
    }
    expect("problem");
    RecordedProblem r;
    ProblemSpec& p = r.problem;
    f >> r.source >> r.step >> p.horizon >> p.dt >> p.n_consensus >> p.consensus_on_inputs >> p.s0(0) >> p.s0(1) >>
        p.s0(2) >> p.u_prev(0) >> p.u_prev(1) >> p.v_ref >> p.weights.w_acc >> p.weights.w_vel >> p.weights.w_guide >>
        p.penalties.rho_kin >> p.penalties.rho_obs >> p.penalties.rho_risk >> p.penalties.rho_input >>
        p.limits.v_min >> p.limits.v_max >> p.limits.kappa_max >> p.limits.a_max >> p.n_branches;
    if (!f || p.n_branches < 1 || p.n_branches > kMaxBranches) throw std::runtime_error(name + ": bad problem header");
    for (int z = 0; z < p.n_branches; ++z) {
      expect("branch");
      BranchSpec& b = p.branches[z];
      int n_obs = 0, n_risk = 0;
      f >> b.guidance(0) >> b.guidance(1) >> b.consensus_weight >> n_obs >> n_risk;
      if (!f || n_obs < 0 || n_risk < 0 || n_obs + n_risk > kMaxCirclesPerStep)
        throw std::runtime_error(name + ": bad branch record");
      for (int j = 0; j < n_obs + n_risk; ++j) {
        if (!(f >> word) || (word != "circle" && word != "gcircle" && word != "scircle"))
          throw std::runtime_error(name + ": expected 'circle', 'gcircle' or 'scircle', got '" + word + "'");
        MovingCircle c;
        std::string line;
        std::getline(f, line);
        std::istringstream fields(line);
        fields >> c.c0(0) >> c.c0(1) >> c.vel(0) >> c.vel(1) >> c.r;
        if (word == "gcircle") fields >> c.r_start >> c.growth;
        if (word == "scircle") fields >> c.speed_gain >> c.speed_gain2;
        const auto bad = [&] { return std::runtime_error(name + ": bad circle record '" + word + line + "'"); };
        if (!fields) throw bad();
        std::string extra;
        if (fields >> extra) {  // an optional "segment a [offset o]" (MovingCircle::body_half_length, body_offset)
          if (extra != "segment" || !(fields >> c.body_half_length)) throw bad();
          if (fields >> extra && (extra != "offset" || !(fields >> c.body_offset) || (fields >> extra))) throw bad();
        }
        demand_ok(j < n_obs ? b.add_obstacle(c) : b.add_risk(c), name + ": problem " + std::to_string(out.size()));
      }
    }
    if (!f) throw std::runtime_error(name + ": truncated");
    demand_ok(p.validate(), name + ": problem " + std::to_string(out.size()));
    out.push_back(std::move(r));
  }
  return out;
}

void demand_ok(const InputCheck& check, const std::string& what) {
  if (!check.ok()) throw std::runtime_error(what + ": " + check.describe());
}

std::vector<RecordedProblem> read_problems_file(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("cannot read " + path);
  return read_problems(f, path);
}

}  // namespace occnav::solver
