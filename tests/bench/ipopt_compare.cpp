// occnav's consensus ADMM solver against Ipopt on the CMPC problems of real control steps.
//
// Records the ProblemSpec the `cmpc` planner builds at control steps of episodes (scenarios/
// paper.yaml and generated corridor scenes), or reads them from a file, then solves each one
// twice from the same cold start (occnav's: u_prev clamped and rolled out): with occnav's
// ConsensusSolver (paper options, single thread unless --parallel) and with Ipopt on the stacked
// NLP of support/ipopt_oracle.hpp (exact Hessian, MUMPS). Both solutions are judged by the
// same measures (oracle::assess): the objective J = Σ_z ŵ_z·J_z, occnav's constraint violation
// (m, rad, m/s), the consensus residual. Prints one line per problem, an aggregate, and as its
// last line:
//   speedup_median=<x> objective_gap_median=<y> violation_max=<z> same_solution_fraction=<w>
// with
//   speedup     t_ipopt / t_occnav per problem, median over all problems;
//   gap         (J_occnav − J_ipopt) / max(|J_ipopt|, --gap-floor), median of |gap| over the
//               problems with the same solution;
//   violation   occnav's largest constraint violation over all problems;
//   same        both converged and max position difference < --same-tol (0.3 m) over every
//               branch and state s(1…N).
//
// Usage: bench_ipopt_compare [--scenario FILE]... [--generated N] [--stride S] [--max-problems M]
//          [--problems FILE] [--save FILE] [--csv FILE] [--tol T] [--mu-strategy S] [--parallel]
//          [--same-tol D] [--gap-floor F] [--repeats R] [--driver tracker|cmpc] [--diagnose N]
//          [--ipopt-print-level L] [--quiet]
// Defaults: scenarios/paper.yaml plus 4 generated corridor scenes, every control step, 200
// problems, the robot driven by the cmpc planner itself (see record_episode), Ipopt tol 1e-6.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/ipopt_oracle.hpp"
#include "occnav/planners/cmpc.hpp"
#include "occnav/planning/episode_observation.hpp"
#include "occnav/planners/registry.hpp"
#include "occnav/solver/consensus_solver.hpp"
#include "support/problem_io.hpp"
#include "occnav/scenario/loader.hpp"
#include "occnav/sim/perception.hpp"
#include "occnav/sim/vehicle.hpp"
#include "occnav/sim/world.hpp"
#include "occnav/scenegen/scene_family.hpp"

namespace {

using namespace occnav;
using oracle::CmpcNlp;

struct Recorded {
  std::string source;  // scenario name
  int step = 0;        // control step
  solver::ProblemSpec problem;
  // The planner's own (warm-started) solve of this problem in the episode; -1 when read from file.
  int episode_converged = -1;
  double episode_solve_ms = 0.0;
};

bool same_problem(const solver::ProblemSpec& a, const solver::ProblemSpec& b) {
  if (a.n_branches != b.n_branches || a.s0 != b.s0 || a.u_prev != b.u_prev) return false;
  for (int z = 0; z < a.n_branches; ++z) {
    const solver::BranchSpec &x = a.branches[z], &y = b.branches[z];
    if (x.n_obstacles != y.n_obstacles || x.n_risk != y.n_risk || x.guidance != y.guidance) return false;
    for (int j = 0; j < x.n_circles(); ++j)
      if (x.circles[j].c0 != y.circles[j].c0 || x.circles[j].vel != y.circles[j].vel || x.circles[j].r != y.circles[j].r)
        return false;
  }
  return true;
}

// ---- recording: run an episode (the loop of episode.cpp, reduced to what produces
// observations), give every observation to a CmpcPlanner and keep the problem it built every
// `stride` control steps (exact repeats of the previous kept problem are skipped). The robot is
// moved by the `driver` planner: "cmpc" itself, or "tracker" (reference path at v_ref, blind to
// obstacles; the recording then stops at its first contact), which keeps the robot moving through
// the scene when the cmpc planner stalls ----
void record_episode(const Scenario& scenario, const std::string& driver_name, int stride, int quota,
                    std::vector<Recorded>& out) {
  std::unique_ptr<Planner> planner = make_planner("cmpc", scenario);
  std::unique_ptr<Planner> driver = driver_name == "cmpc" ? nullptr : make_planner(driver_name, scenario);
  if (driver) driver->reset(scenario.seed);
  auto* cmpc = dynamic_cast<CmpcPlanner*>(planner.get());
  if (!cmpc) throw std::runtime_error("planner 'cmpc' is not a CmpcPlanner");
  const double dt = 1.0 / scenario.sim.physics_rate;
  const long substeps = std::max(1L, std::lround(scenario.sim.physics_rate / scenario.sim.control_rate));
  const long max_steps = std::lround(std::ceil(scenario.sim.time_limit / dt - 1e-9));
  World world(scenario);
  AckermannVehicle vehicle(scenario.robot);
  vehicle.reset(scenario.robot.start);
  const Perception perception(scenario.sensor, world);
  planner->reset(scenario.seed);
  Observation obs = episode_observation(scenario, scenario.seed, dt * static_cast<double>(substeps));
  std::vector<char> visible;
  int taken = 0, control_step = 0, last_call = -1;
  for (long ps = 0; ps < max_steps && taken < quota; ++ps) {
    if (ps % substeps == 0) {
      const VehicleState& vs = vehicle.state();
      if (distance(vs.pose.p, scenario.robot.goal) <= scenario.robot.goal_tolerance) break;
      perception.observe(vs.pose, obs.obstacles, visible);
      obs.t = static_cast<double>(ps) * dt;
      obs.step = control_step;
      obs.pose = vs.pose;
      obs.v = vs.v;
      obs.omega = vs.omega;
      obs.steer = vs.steer;
      const Plan& plan = planner->plan(obs);
      const Plan& drive = driver ? driver->plan(obs) : plan;
      // The problem of this step (solver().problem() is a copy of the last one solved; a step
      // whose solve threw or was skipped would leave a stale copy, so take only solved steps).
      const int call = cmpc->solver().report().call_index;
      const bool solved_now = call != last_call;
      last_call = call;
      if (control_step % stride == 0 && solved_now &&
          (taken == 0 || !same_problem(out.back().problem, cmpc->solver().problem()))) {
        const solver::SolveReport& rep = cmpc->solver().report();
        out.push_back({scenario.name, control_step, cmpc->solver().problem(), rep.converged ? 1 : 0,
                       1e3 * rep.solve_time_s});
        ++taken;
      }
      vehicle.set_command(drive.v_cmd, drive.omega_cmd);
      ++control_step;
    }
    vehicle.step(dt);
    world.step(dt, vehicle.state().pose, vehicle.state().velocity);
    if (driver && !world.new_contacts().empty()) break;  // a blind driver stops at its first contact
  }
}

// ---- a plain text file of problems (full precision; one "problem" record after another) ----
void write_problems(const std::string& path, const std::vector<Recorded>& probs) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  std::vector<solver::RecordedProblem> out;
  for (const Recorded& r : probs) out.push_back({r.source, r.step, r.problem});
  solver::write_problems(f, out);
}

std::vector<Recorded> read_problems(const std::string& path) {
  std::vector<Recorded> out;
  for (auto& r : solver::read_problems_file(path)) {
    Recorded rec;
    rec.source = r.source;
    rec.step = r.step;
    rec.problem = r.problem;
    out.push_back(std::move(rec));
  }
  return out;
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5))];
}

struct Row {
  const Recorded* rec = nullptr;
  int n_circles = 0;
  oracle::SolutionQuality occ, ip;
  solver::SolveReport occ_report;
  oracle::OracleResult ipopt;
  double t_occ = 0.0, t_ip = 0.0;  // s (min over repeats)
  double gap = 0.0, max_dp = 0.0;
  bool same = false;
  // For problems without the same solution: Ipopt restarted from occnav's point.
  bool polished = false, polish_converged = false;
  double polish_dp = 0.0, polish_objective = 0.0;
};

struct Args {
  std::vector<std::string> scenarios;
  int generated = 4;
  int stride = 1;
  int max_problems = 200;
  std::string driver = "cmpc";
  int diagnose = 10;
  std::string problems_file, save_file, csv_file;
  oracle::OracleOptions ipopt;
  bool parallel = false;
  double same_tol = 0.3;
  double gap_floor = 1.0;
  int repeats = 1;
  bool quiet = false;
  std::string family = "corridor";  // generated scenes: corridor or crossing
  int max_iterations = -1;          // occnav's ADMM iteration cap (-1: the planner's default)
  double rho_growth = -1.0;         // ρ_cons growth per ADMM iteration (-1: the cmpc planner's default)
};

Args parse(int argc, char** argv) {
  Args a;
  auto need = [&](int& i) -> std::string {
    if (i + 1 >= argc) throw std::invalid_argument(std::string(argv[i]) + " needs a value");
    return argv[++i];
  };
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    if (k == "--scenario") a.scenarios.push_back(need(i));
    else if (k == "--generated") a.generated = std::stoi(need(i));
    else if (k == "--driver") a.driver = need(i);
    else if (k == "--diagnose") a.diagnose = std::stoi(need(i));
    else if (k == "--ipopt-print-level") a.ipopt.print_level = std::stoi(need(i));
    else if (k == "--stride") a.stride = std::max(1, std::stoi(need(i)));
    else if (k == "--max-problems") a.max_problems = std::stoi(need(i));
    else if (k == "--problems") a.problems_file = need(i);
    else if (k == "--save") a.save_file = need(i);
    else if (k == "--csv") a.csv_file = need(i);
    else if (k == "--tol") a.ipopt.tol = std::stod(need(i));
    else if (k == "--mu-strategy") a.ipopt.mu_strategy = need(i);
    else if (k == "--parallel") a.parallel = true;
    else if (k == "--same-tol") a.same_tol = std::stod(need(i));
    else if (k == "--gap-floor") a.gap_floor = std::stod(need(i));
    else if (k == "--repeats") a.repeats = std::max(1, std::stoi(need(i)));
    else if (k == "--quiet") a.quiet = true;
    else if (k == "--family") a.family = need(i);
    else if (k == "--max-iterations") a.max_iterations = std::stoi(need(i));
    else if (k == "--rho-growth") a.rho_growth = std::stod(need(i));
    else if (k == "--help" || k == "-h") {
      std::printf("usage: bench_ipopt_compare [--scenario FILE]... [--generated N] [--stride S] [--max-problems M]\n"
                  "         [--driver tracker|cmpc] [--diagnose N] [--ipopt-print-level L]\n"
                  "         [--problems FILE] [--save FILE] [--csv FILE] [--tol T] [--mu-strategy S] [--parallel]\n"
                  "         [--same-tol D] [--gap-floor F] [--repeats R] [--quiet] [--family corridor|crossing]\n"
                  "         [--max-iterations N] [--rho-growth G]\n");
      std::exit(0);
    } else throw std::invalid_argument("unknown argument " + k);
  }
  if (a.scenarios.empty() && a.problems_file.empty()) a.scenarios.push_back(std::string(OCCNAV_SOURCE_DIR) + "/scenarios/paper.yaml");
  return a;
}

int run(int argc, char** argv) {
  const Args args = parse(argc, argv);
  const auto wall0 = std::chrono::steady_clock::now();

  // ---- the problems ----
  std::vector<Recorded> probs;
  if (!args.problems_file.empty()) {
    probs = read_problems(args.problems_file);
  } else {
    std::vector<Scenario> scenes;
    for (const std::string& f : args.scenarios) scenes.push_back(load_scenario_file(f));
    for (int g = 0; g < args.generated; ++g) {
      Scenario s = SceneFamily::named(args.family).generate(1000 + g);
      s.name = args.family + "-" + std::to_string(1000 + g);
      scenes.push_back(std::move(s));
    }
    // Each scene gets an equal share of the budget; a scene that ends early leaves its share to
    // the later ones.
    for (std::size_t i = 0; i < scenes.size(); ++i) {
      const int left = args.max_problems - static_cast<int>(probs.size());
      const int quota = i + 1 == scenes.size() ? left : left / static_cast<int>(scenes.size() - i);
      record_episode(scenes[i], args.driver, args.stride, quota, probs);
    }
  }
  if (static_cast<int>(probs.size()) > args.max_problems) probs.resize(args.max_problems);
  if (!args.save_file.empty()) write_problems(args.save_file, probs);
  const double record_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  std::printf("# %zu problems (%.1f s to record/read); Ipopt %s, tol %.0e, mu_strategy %s, linear solver %s; "
              "occnav %s\n",
              probs.size(), record_s, oracle::ipopt_version().c_str(), args.ipopt.tol, args.ipopt.mu_strategy.c_str(),
              args.ipopt.linear_solver.c_str(), args.parallel ? "parallel branches (TBB)" : "single thread");

  // ---- solve each problem with both ----
  solver::SolverOptions occ_opt;  // the cmpc planner's defaults (paper tolerances, ρ_cons growth)
  occ_opt.parallel = args.parallel;
  if (args.max_iterations > 0) occ_opt.max_iterations = args.max_iterations;
  occ_opt.schedule.rho_growth = args.rho_growth > 0.0 ? args.rho_growth
                                                      : ParamSet(find_planner("cmpc").declare()).number("rho_cons_growth");
  solver::ConsensusSolver occ(occ_opt);
  oracle::IpoptOracle ipopt(args.ipopt);
  std::vector<Row> rows(probs.size());
  int diagnosed = 0;
  for (std::size_t i = 0; i < probs.size(); ++i) {
    Row& r = rows[i];
    r.rec = &probs[i];
    const solver::ProblemSpec& p = probs[i].problem;
    for (int z = 0; z < p.n_branches; ++z) r.n_circles += p.branches[z].n_circles();
    const CmpcNlp nlp(p);
    const std::vector<double> x0 = nlp.cold_start();

    r.t_occ = r.t_ip = 1e300;
    for (int rep = 0; rep < args.repeats; ++rep) {
      occ.reset();  // cold: the same initial point as Ipopt's x0
      const auto t0 = std::chrono::steady_clock::now();
      r.occ_report = occ.solve(p);
      r.t_occ = std::min(r.t_occ, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      r.ipopt = ipopt.solve(nlp, x0);
      r.t_ip = std::min(r.t_ip, r.ipopt.solve_time_s);
    }
    std::vector<const solver::StageVec*> st;
    for (int z = 0; z < p.n_branches; ++z) st.push_back(occ.stages(z));
    const std::vector<double> x_occ = nlp.pack(st);
    r.occ = oracle::assess(nlp, x_occ.data());
    r.ip = oracle::assess(nlp, r.ipopt.x.data());
    r.gap = (r.occ.objective - r.ip.objective) / std::max(std::abs(r.ip.objective), args.gap_floor);
    r.max_dp = oracle::max_position_difference(nlp, x_occ.data(), r.ipopt.x.data());
    r.same = r.occ_report.converged && r.ipopt.converged && r.max_dp < args.same_tol;

    // Why they differ: is occnav's point near a local optimum? Ipopt from occnav's point tells.
    if (!r.same && diagnosed < args.diagnose) {
      ++diagnosed;
      const oracle::OracleResult pol = ipopt.solve(nlp, x_occ);
      r.polished = true;
      r.polish_converged = pol.converged;
      r.polish_dp = oracle::max_position_difference(nlp, x_occ.data(), pol.x.data());
      r.polish_objective = oracle::assess(nlp, pol.x.data()).objective;
    }
  }

  // ---- per problem ----
  std::FILE* csv = args.csv_file.empty() ? nullptr : std::fopen(args.csv_file.c_str(), "w");
  if (!args.csv_file.empty() && !csv) throw std::runtime_error("cannot write " + args.csv_file);
  if (csv)
    std::fprintf(csv, "id,source,step,branches,circles,J_occnav,J_ipopt,rel_gap,viol_occnav,viol_ipopt,cons_occnav,"
                      "cons_ipopt,t_occnav_ms,t_ipopt_ms,speedup,status_occnav,status_ipopt,it_occnav,it_ipopt,"
                      "max_dp_m,same,polish_converged,polish_dp_m,J_polish\n");
  if (!args.quiet)
    std::printf("%4s %-15s %4s %2s %3s %10s %10s %8s %8s %8s %6s %6s %8s %8s %7s %-14s %-12s %5s %4s %6s %s\n", "id", "source",
                "step", "nb", "nc", "J_occnav", "J_ipopt", "gap%", "viol_occ", "viol_ip", "cons_o", "cons_i", "t_occ_ms",
                "t_ip_ms", "speedup", "occnav", "ipopt", "it_o", "it_i", "max_dp", "same");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    const char* occ_status = solver::to_string(r.occ_report.status);
    if (!args.quiet)
      std::printf("%4zu %-15s %4d %2d %3d %10.4f %10.4f %+8.3f %8.2e %8.2e %6.3f %6.3f %8.3f %8.3f %7.1f %-14s %-12.12s %5d %4d "
                  "%6.3f %s%s\n",
                  i, r.rec->source.c_str(), r.rec->step, r.rec->problem.n_branches, r.n_circles, r.occ.objective,
                  r.ip.objective, 100 * r.gap, r.occ.max_violation, r.ip.max_violation, r.occ.consensus_residual,
                  r.ip.consensus_residual, 1e3 * r.t_occ, 1e3 * r.t_ip, r.t_ip / r.t_occ, occ_status,
                  r.ipopt.status_text.c_str(), r.occ_report.iterations, r.ipopt.iterations, r.max_dp,
                  r.same ? "yes" : "no",
                  r.polished ? (r.polish_converged && r.polish_dp < args.same_tol ? " (occnav near a local opt.)"
                                                                                  : " (occnav not near a local opt.)")
                             : "");
    if (csv)
      std::fprintf(csv, "%zu,%s,%d,%d,%d,%.9g,%.9g,%.6g,%.4g,%.4g,%.4g,%.4g,%.4f,%.4f,%.3f,%s,%s,%d,%d,%.4f,%d,%d,%.4f,%.9g\n", i,
                   r.rec->source.c_str(), r.rec->step, r.rec->problem.n_branches, r.n_circles, r.occ.objective,
                   r.ip.objective, r.gap, r.occ.max_violation, r.ip.max_violation, r.occ.consensus_residual,
                   r.ip.consensus_residual, 1e3 * r.t_occ, 1e3 * r.t_ip, r.t_ip / r.t_occ, occ_status,
                   r.ipopt.status_text.c_str(), r.occ_report.iterations, r.ipopt.iterations, r.max_dp, r.same ? 1 : 0,
                   r.polish_converged ? 1 : 0, r.polish_dp, r.polish_objective);
  }
  if (csv) std::fclose(csv);

  // ---- aggregate ----
  std::vector<double> speedup, speedup_same, t_occ, t_ip, gap_same_abs, gap_same, viol_occ_all, viol_occ_conv, viol_ip;
  std::vector<double> cons_occ;
  int occ_conv = 0, ip_conv = 0, both_conv = 0, same = 0, diff_local = 0, occ_not_near = 0, occ_near_other = 0;
  int gap_negative = 0;
  for (const Row& r : rows) {
    speedup.push_back(r.t_ip / r.t_occ);
    t_occ.push_back(1e3 * r.t_occ);
    t_ip.push_back(1e3 * r.t_ip);
    viol_occ_all.push_back(r.occ.max_violation);
    viol_ip.push_back(r.ip.max_violation);
    cons_occ.push_back(r.occ.consensus_residual);
    occ_conv += r.occ_report.converged;
    ip_conv += r.ipopt.converged;
    both_conv += r.occ_report.converged && r.ipopt.converged;
    if (r.occ_report.converged) viol_occ_conv.push_back(r.occ.max_violation);
    if (r.same) {
      ++same;
      speedup_same.push_back(r.t_ip / r.t_occ);
      gap_same.push_back(r.gap);
      gap_same_abs.push_back(std::abs(r.gap));
      gap_negative += r.gap < 0.0;
    } else if (r.occ_report.converged && r.ipopt.converged) {
      ++diff_local;
    }
    if (r.polished) {
      if (r.polish_converged && r.polish_dp < args.same_tol) ++occ_near_other;
      else ++occ_not_near;
    }
  }
  const auto vmax = [](const std::vector<double>& v) { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); };
  const int n = static_cast<int>(rows.size());
  std::printf("\n# aggregate over %d problems (%d from 1 branch, %d with consensus)\n", n,
              static_cast<int>(std::count_if(rows.begin(), rows.end(), [](const Row& r) { return r.rec->problem.n_branches == 1; })),
              static_cast<int>(std::count_if(rows.begin(), rows.end(), [](const Row& r) {
                return r.rec->problem.n_branches > 1 && r.rec->problem.n_consensus > 0; })));
  std::printf("converged: occnav %d, ipopt %d, both %d; same solution (max |dp| < %.2f m) %d; both converged but a "
              "different local solution %d\n", occ_conv, ip_conv, both_conv, args.same_tol, same, diff_local);
  std::printf("not the same solution: %d; of these, Ipopt restarted from occnav's point stays within %.2f m in %d "
              "(occnav near another local optimum) and moves away or fails in %d (occnav not at a local optimum)\n",
              n - same, args.same_tol, occ_near_other, occ_not_near);
  std::printf("solve time ms: occnav median %.3f p90 %.3f max %.3f | ipopt median %.3f p90 %.3f max %.3f\n", median(t_occ),
              quantile(t_occ, 0.9), vmax(t_occ), median(t_ip), quantile(t_ip, 0.9), vmax(t_ip));
  std::printf("speedup t_ipopt/t_occnav: median %.2f (p10 %.2f, p90 %.2f); same-solution problems median %.2f; ratio of "
              "median times %.2f\n", median(speedup), quantile(speedup, 0.1), quantile(speedup, 0.9), median(speedup_same),
              median(t_ip) / median(t_occ));
  std::printf("relative objective gap (J_occnav - J_ipopt)/max(|J_ipopt|, %.2g), same-solution problems: median %+.4f%%, "
              "median |gap| %.4f%%, p90 |gap| %.4f%%, max |gap| %.4f%%; occnav below Ipopt in %d of %d\n", args.gap_floor,
              100 * median(gap_same), 100 * median(gap_same_abs), 100 * quantile(gap_same_abs, 0.9),
              100 * vmax(gap_same_abs), gap_negative, same);
  std::printf("constraint violation (max of kinematic m/rad, circle penetration m, input m/s): occnav max %.4f over all, "
              "%.4f over converged (solver tolerance %.3f); ipopt max %.2e\n", vmax(viol_occ_all), vmax(viol_occ_conv),
              occ_opt.feasibility_tol, vmax(viol_ip));
  std::printf("consensus residual max_z ||x_z - x~||: occnav median %.4f max %.4f (tolerance xi_pri %.2f); ipopt exact "
              "(equality rows)\n", median(cons_occ), vmax(cons_occ), occ_opt.xi_pri);
  {
    std::vector<double> ep_ms;
    int ep_conv = 0, ep_n = 0;
    for (const Row& r : rows)
      if (r.rec->episode_converged >= 0) {
        ++ep_n;
        ep_conv += r.rec->episode_converged;
        ep_ms.push_back(r.rec->episode_solve_ms);
      }
    if (ep_n > 0)
      std::printf("for reference, the planner's own warm-started solves of the same problems in the episode: converged "
                  "%d of %d, median %.3f ms (TBB-parallel branches)\n", ep_conv, ep_n, median(ep_ms));
  }
  std::printf("wall time %.1f s\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count());
  std::printf("speedup_median=%.3f objective_gap_median=%.5f violation_max=%.5f same_solution_fraction=%.4f\n",
              median(speedup), median(gap_same_abs), vmax(viol_occ_all), n > 0 ? static_cast<double>(same) / n : 0.0);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_ipopt_compare: %s\n", e.what());
    return 2;
  }
}
