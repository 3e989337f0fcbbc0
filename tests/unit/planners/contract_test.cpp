// One contract for every registered planner, checked on its own output (Planner::plan_raw), before
// the base class repairs a non-finite control and clamps it to the car's limits: finite controls
// within the speed range and the steering limit, plans that start at the observed pose and span
// the declared horizon, and reset reproducibility (reset + the same observations = the same plans,
// bit for bit) - on an empty road, beside an occluder, and with a mover in view. Deliberately
// broken planners, defined below, show that the checker reports each breach.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "occnav/planners/registry.hpp"
#include "support/scene_builder.hpp"

namespace occnav {
namespace {

Scenario contract_scenario() { return test::straight_road("contract", 30.0); }

VisibleObstacle block(int id, Vec2 c, Vec2 vel = {}) { return test::visible_block(id, c, vel); }

struct Situation {
  const char* what;
  std::vector<VisibleObstacle> obstacles;
  double v;
};

// Everything a plan says, as exact text (doubles as %a, so equal text = equal bits), for comparing
// two runs bit for bit. Measured times are left out.
std::string plan_bits(const Plan& p) {
  std::ostringstream o;
  o << std::hexfloat << p.v_cmd << ' ' << p.omega_cmd << ' ' << to_string(p.status) << ' ' << p.consensus_steps << ' '
    << p.executed_branch << ' ' << p.telemetry.iterations << ' ' << p.telemetry.primal_residual << ' '
    << p.telemetry.max_violation << ' ' << p.telemetry.converged << p.telemetry.fallback << '|';
  for (const auto& b : p.branches) {
    o << b.label << ':' << b.probability << ':';
    for (const auto& s : b.states) o << s.p.x << ',' << s.p.y << ',' << s.theta << ';';
    for (const auto& u : b.inputs) o << u.x << ',' << u.y << ';';
    o << '|';
  }
  o << p.guidance_point.x << ',' << p.guidance_point.y << '|' << p.risk_regions.size() << ',' << p.occluded_regions.size();
  return o.str();
}

// The contract a planner's own output (Planner::plan_raw, before the base class repairs and clamps
// it) must meet for `obs`; each breach is one line naming it.
void check_raw_plan(const Planner& planner, const Observation& obs, const Plan& raw, const std::string& where,
                    std::vector<std::string>& out) {
  const RobotSpec& car = *obs.robot;
  const auto fail = [&](const std::string& what) { out.push_back(where + ": " + what); };
  if (!std::isfinite(raw.v_cmd) || !std::isfinite(raw.omega_cmd)) {
    fail("non-finite control");
    return;
  }
  if (raw.v_cmd < car.min_speed - 1e-9 || raw.v_cmd > car.max_speed + 1e-9)
    fail("speed command " + std::to_string(raw.v_cmd) + " outside [min_speed, max_speed]");
  // |ω| ≤ v·tan(δ_max)/L: the yaw rate the steering limit allows at the commanded speed.
  if (std::abs(raw.omega_cmd) > car.max_yaw_rate(raw.v_cmd) + 1e-9)
    fail("yaw-rate command " + std::to_string(raw.omega_cmd) + " beyond the steering limit");
  const ParamSet& params = planner.params();
  const int horizon = params.has("horizon_steps") ? params.integer("horizon_steps") : -1;
  if (raw.consensus_steps < 0 || (horizon >= 0 && raw.consensus_steps > horizon))
    fail("consensus_steps " + std::to_string(raw.consensus_steps) + " outside [0, horizon]");
  if (!raw.branches.empty() &&
      (raw.executed_branch < 0 || raw.executed_branch >= static_cast<int>(raw.branches.size())))
    fail("executed_branch " + std::to_string(raw.executed_branch) + " names no branch");
  for (std::size_t i = 0; i < raw.branches.size(); ++i) {
    const PlannedTrajectory& b = raw.branches[i];
    const std::string bw = "branch " + std::to_string(i) + ": ";
    if (b.states.empty()) {
      fail(bw + "no states");
      continue;
    }
    if (b.states.size() != b.inputs.size() + 1)
      fail(bw + std::to_string(b.states.size()) + " states for " + std::to_string(b.inputs.size()) + " inputs");
    if (horizon >= 0 && static_cast<int>(b.inputs.size()) != horizon)
      fail(bw + "plan length " + std::to_string(b.inputs.size()) + " steps, horizon " + std::to_string(horizon));
    if (!(b.probability >= 0.0 && b.probability <= 1.0)) fail(bw + "probability outside [0, 1]");
    bool finite = true;
    for (const auto& s : b.states) finite = finite && is_finite(s.p) && std::isfinite(s.theta);
    for (const auto& u : b.inputs) finite = finite && is_finite(u);
    if (!finite) {
      fail(bw + "non-finite state or input");
      continue;
    }
    // The plan starts where the robot is: s(0) is the observed pose.
    const Pose& s0 = b.states.front();
    if (norm(s0.p - obs.pose.p) > 1e-9 || std::abs(wrap_angle(s0.theta - obs.pose.theta)) > 1e-9)
      fail(bw + "first state is not the observed pose");
  }
}

// One run over the situations from reset(seed): every raw plan checked, and its bits recorded.
std::vector<std::string> run_situations(Planner& planner, const Scenario& scenario, std::uint64_t seed,
                                        const std::string& run, std::vector<std::string>& violations) {
  const std::vector<Situation> situations = {
      {"empty road, at rest", {}, 0.0},
      {"occluder ahead-left", {block(0, {6.0, 1.6})}, 1.5},
      {"occluder and a mover in view", {block(0, {6.0, 1.6}), block(1, {9.0, -2.5}, {0.0, 0.8})}, 1.8},
  };
  std::vector<std::string> bits;
  planner.reset(seed);
  Pose pose = scenario.robot.start;
  double v = 0.0, omega = 0.0;
  int step = 0;
  for (const auto& sit : situations) {
    v = sit.v;
    for (int k = 0; k < 5; ++k, ++step) {
      const Observation obs = test::observe(scenario, step, seed, pose, v, omega, sit.obstacles);
      const Plan& raw = planner.plan_raw(obs);
      const std::size_t before = violations.size();
      check_raw_plan(planner, obs, raw, run + ", " + sit.what + ", step " + std::to_string(step), violations);
      bits.push_back(plan_bits(raw));
      if (violations.size() != before && !(std::isfinite(raw.v_cmd) && std::isfinite(raw.omega_cmd))) return bits;
      // Advance a unicycle by one control period, with the command the car can follow, so the
      // next observation is consistent.
      const RobotSpec& car = scenario.robot;
      const double v_next = std::clamp(raw.v_cmd, car.min_speed, car.max_speed);
      const double w_max = car.max_yaw_rate(v_next);
      const double w_next = std::clamp(raw.omega_cmd, -w_max, w_max);
      pose.p += unit(pose.theta) * (v_next * 0.1);
      pose.theta += w_next * 0.1;
      v = v_next;
      omega = w_next;
    }
  }
  return bits;
}

// The whole contract for one planner made by `make`: each raw plan checked on every situation,
// and reset reproducibility - reset(seed) and the same observations give the same plans bit for
// bit, on the same object after other episodes and on a fresh one. Empty when it holds.
std::vector<std::string> contract_violations(const std::function<std::unique_ptr<Planner>()>& make,
                                             const Scenario& scenario) {
  std::vector<std::string> v;
  auto planner = make();
  const auto first = run_situations(*planner, scenario, 7, "seed 7", v);
  run_situations(*planner, scenario, 8, "seed 8", v);
  const auto again = run_situations(*planner, scenario, 7, "seed 7 after reset", v);
  auto fresh_planner = make();
  const auto fresh = run_situations(*fresh_planner, scenario, 7, "seed 7, fresh planner", v);
  const auto compare = [&](const std::vector<std::string>& other, const std::string& what) {
    if (other.size() != first.size()) {
      v.push_back(what + ": " + std::to_string(other.size()) + " plans, first run " + std::to_string(first.size()));
      return;
    }
    for (std::size_t i = 0; i < first.size(); ++i)
      if (other[i] != first[i]) {
        v.push_back(what + ": plan " + std::to_string(i) + " differs from the first run (reset not reproducible)");
        return;
      }
  };
  compare(again, "seed 7 after reset");
  compare(fresh, "seed 7, fresh planner");
  return v;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

class PlannerContract : public ::testing::TestWithParam<std::string> {};

TEST_P(PlannerContract, RawOutputMeetsTheContractAndResetsReproducibly) {
  const Scenario scenario = contract_scenario();
  ASSERT_EQ(make_planner(GetParam(), scenario)->name(), GetParam());
  const auto violations = contract_violations([&] { return make_planner(GetParam(), scenario); }, scenario);
  EXPECT_TRUE(violations.empty()) << joined(violations);
}

TEST_P(PlannerContract, PlanReturnsFiniteControlsWithinLimits) {
  // The base class's own guarantee, through plan(): finite, clamped, timed.
  const Scenario scenario = contract_scenario();
  auto planner = make_planner(GetParam(), scenario);
  planner->reset(7);
  const Observation obs = test::observe(scenario, 0, 7, scenario.robot.start, 0.0, 0.0, {block(0, {6.0, 1.6})});
  const Plan& plan = planner->plan(obs);
  ASSERT_TRUE(std::isfinite(plan.v_cmd) && std::isfinite(plan.omega_cmd));
  EXPECT_GE(plan.v_cmd, scenario.robot.min_speed);
  EXPECT_LE(plan.v_cmd, scenario.robot.max_speed);
  EXPECT_LE(std::abs(plan.omega_cmd), scenario.robot.max_yaw_rate(plan.v_cmd) + 1e-9);
  EXPECT_GE(plan.telemetry.plan_ms, 0.0);
}

// ---- the checker catches broken planners (these exist only here) ----

enum class Breakage { kNone, kNaN, kOversteer, kTooFast, kOffsetStart, kShortPlan, kForgetsReset };

// A straight-line planner that is correct with kNone and broken in one way otherwise.
class BrokenPlanner : public Planner {
 public:
  explicit BrokenPlanner(Breakage b)
      : Planner(ParamSet({{"horizon_steps", ParamKind::kInteger, 6.0, "steps", 2, 100, {}, "N"}})), b_(b) {}
  std::string name() const override { return "broken"; }

 protected:
  void do_plan(const Observation& obs, Plan& out) override {
    const RobotSpec& car = *obs.robot;
    ++calls_;
    out.v_cmd = std::min(1.0, car.max_speed);
    out.omega_cmd = 0.0;
    if (b_ == Breakage::kNaN) out.v_cmd = std::nan("");
    if (b_ == Breakage::kOversteer) out.omega_cmd = 2.0 * car.max_yaw_rate(out.v_cmd) + 0.1;
    if (b_ == Breakage::kTooFast) out.v_cmd = car.max_speed + 1.0;
    // A reset that forgets to forget: the plan depends on how many calls came before.
    if (b_ == Breakage::kForgetsReset) out.v_cmd = std::min(car.max_speed, 0.5 + 0.001 * calls_);
    const int n = params_.integer("horizon_steps") - (b_ == Breakage::kShortPlan ? 1 : 0);
    PlannedTrajectory t;
    Pose s = obs.pose;
    if (b_ == Breakage::kOffsetStart) s.p.x += 0.5;
    t.states.push_back(s);
    for (int k = 0; k < n; ++k) {
      t.inputs.push_back({out.v_cmd, out.omega_cmd});
      s.p += unit(s.theta) * (out.v_cmd * 0.25);
      t.states.push_back(s);
    }
    out.branches.push_back(t);
  }
  void do_reset(std::uint64_t) override {
    if (b_ != Breakage::kForgetsReset) calls_ = 0;
  }

 private:
  Breakage b_;
  int calls_ = 0;
};

TEST(PlannerContractChecker, ReportsEachKindOfBrokenPlanner) {
  const Scenario scenario = contract_scenario();
  const auto violations_of = [&](Breakage b) {
    return joined(contract_violations([b] { return std::make_unique<BrokenPlanner>(b); }, scenario));
  };
  // The unbroken one passes, so each report below comes from its breakage alone.
  EXPECT_EQ(violations_of(Breakage::kNone), "");
  const std::vector<std::pair<Breakage, std::string>> cases = {
      {Breakage::kNaN, "non-finite control"},
      {Breakage::kOversteer, "beyond the steering limit"},
      {Breakage::kTooFast, "outside [min_speed, max_speed]"},
      {Breakage::kOffsetStart, "first state is not the observed pose"},
      {Breakage::kShortPlan, "plan length 5 steps, horizon 6"},
      {Breakage::kForgetsReset, "reset not reproducible"},
  };
  for (const auto& [b, phrase] : cases) {
    const std::string report = violations_of(b);
    EXPECT_NE(report.find(phrase), std::string::npos) << "expected '" << phrase << "' in:\n" << report;
  }
}

std::vector<std::string> registered_names() {
  std::vector<std::string> names;
  for (const auto& p : planner_registry()) names.push_back(p.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(AllRegistered, PlannerContract, ::testing::ValuesIn(registered_names()),
                         [](const auto& test_info) {
                           std::string n = test_info.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

TEST(PlannerRegistry, UnknownNameIsAnInputErrorListingTheKnownOnes) {
  try {
    find_planner("no-such-planner");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tracker"), std::string::npos) << e.what();
  }
}

TEST(PlannerParams, OverridesAreRangeCheckedAndNamed) {
  const Scenario s = contract_scenario();
  EXPECT_THROW(resolve_params("tracker", s, {{"lookahead", "-3"}}), InputError);
  EXPECT_THROW(resolve_params("tracker", s, {{"no_such_key", "1"}}), InputError);
  try {
    resolve_params("tracker", s, {{"lookahead", "abc"}});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("planner.lookahead"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("abc"), std::string::npos) << e.what();
  }
  const ParamSet p = resolve_params("tracker", s, {{"lookahead", "2.5"}});
  EXPECT_EQ(p.number("lookahead"), 2.5);
}

}  // namespace
}  // namespace occnav
