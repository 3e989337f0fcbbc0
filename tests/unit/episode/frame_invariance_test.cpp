// Frame invariance: scenarios/paper.yaml rotated about the origin by a multiple of 15° and then
// translated is the same problem, so every planner must give the same outcome and, to a stated
// tolerance, the same metrics. The rotation acts on every pose, goal, path point and obstacle
// (the movers' lateral axis follows the rotated reference path). Multiples of 90° are built
// exactly ((x, y) → (−y, x) has no rounding); other angles round at 1e-16 relative, and the
// closed loop may amplify that.
//
// In CTest: 90°, 180° and 270° (and a translation) for every registered planner. The full 24
// rotations run when OCCNAV_ALL_ROTATIONS=1 is set; the test then prints each planner's metric
// spread over the 24 (README, frame invariance).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "occnav/episode/episode.hpp"
#include "occnav/planners/registry.hpp"
#include "occnav/scenario/loader.hpp"

namespace occnav {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Rotation by `quarter`·90° + `extra_deg` about the origin, then translation by `shift`.
struct FrameChange {
  int quarter = 0;
  double extra_deg = 0.0;
  Vec2 shift{0.0, 0.0};

  Vec2 point(Vec2 p) const {
    for (int i = 0; i < ((quarter % 4) + 4) % 4; ++i) p = Vec2{-p.y, p.x};
    if (extra_deg != 0.0) {
      const double a = extra_deg * kPi / 180.0, c = std::cos(a), s = std::sin(a);
      p = Vec2{c * p.x - s * p.y, s * p.x + c * p.y};
    }
    return p + shift;
  }
  double angle(double th) const {
    th += quarter * (kPi / 2.0) + extra_deg * kPi / 180.0;
    return std::remainder(th, 2.0 * kPi);  // the car's own convention: (−π, π]
  }
};

Scenario transformed(const Scenario& s, const FrameChange& f) {
  Scenario out = s;
  out.robot.start.p = f.point(s.robot.start.p);
  out.robot.start.theta = f.angle(s.robot.start.theta);
  out.robot.goal = f.point(s.robot.goal);
  for (Vec2& p : out.reference_path) p = f.point(p);
  for (ObstacleSpec& o : out.obstacles) {
    o.box.c = f.point(o.box.c);
    o.box.yaw = f.angle(o.box.yaw);
  }
  return out;
}

const Scenario& paper() {
  static const Scenario s = load_scenario_file(std::string(OCCNAV_SOURCE_DIR) + "/scenarios/paper.yaml");
  return s;
}

EpisodeMetrics run(const Scenario& s, const std::string& planner) {
  EpisodeOptions o;
  o.planner = planner;
  const EpisodeResult r = run_episode(s, o);
  EXPECT_EQ(r.status, "ok") << planner;
  return r.metrics;
}

// The stated tolerance: same outcome (collision, success, number of contacts), time to goal
// within 0.1 s, lateral-velocity range within 5%, peak lateral acceleration within 5% or 0.2 m/s²
// (a single-sample maximum), path length
// within 1%, fallbacks within 2.
void expect_same(const EpisodeMetrics& a, const EpisodeMetrics& b, const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(a.collision, b.collision);
  EXPECT_EQ(a.collision_count, b.collision_count);
  EXPECT_EQ(a.success, b.success);
  if (a.success && b.success) {
    EXPECT_NEAR(a.time_to_goal, b.time_to_goal, 0.1);
  }
  EXPECT_NEAR(a.lat_vel_range, b.lat_vel_range, 0.05 * std::max(a.lat_vel_range, 0.2));
  EXPECT_NEAR(a.peak_lat_acc, b.peak_lat_acc, std::max(0.05 * a.peak_lat_acc, 0.2));
  EXPECT_NEAR(a.path_length, b.path_length, 0.01 * a.path_length);
  EXPECT_NEAR(a.fallback_count, b.fallback_count, 2);
}

std::vector<std::string> planners() {
  std::vector<std::string> names;
  for (const PlannerInfo& p : planner_registry()) names.push_back(p.name);
  return names;
}

TEST(FrameInvariance, PaperSceneRotatedByQuartersAndTranslated) {
  for (const std::string& planner : planners()) {
    const EpisodeMetrics ref = run(paper(), planner);
    for (int q = 1; q < 4; ++q) {
      const FrameChange f{q, 0.0, Vec2{q == 2 ? 7.5 : 0.0, q == 3 ? -12.25 : 0.0}};
      expect_same(ref, run(transformed(paper(), f), planner), planner + " rotated " + std::to_string(90 * q) + "°");
    }
  }
}

TEST(FrameInvariance, AllTwentyFourRotations) {
  const char* all = std::getenv("OCCNAV_ALL_ROTATIONS");
  if (all == nullptr || std::string(all) != "1") GTEST_SKIP() << "set OCCNAV_ALL_ROTATIONS=1 for the 24 rotations";
  for (const std::string& planner : planners()) {
    const EpisodeMetrics ref = run(paper(), planner);
    double d_lat = 0, d_acc = 0, d_len = 0, d_ttg = 0;
    int d_fb = 0, outcome_changes = 0;
    for (int i = 1; i < 24; ++i) {
      const FrameChange f{0, 15.0 * i, Vec2{3.0, -2.0}};
      const EpisodeMetrics m = run(transformed(paper(), f), planner);
      expect_same(ref, m, planner + " rotated " + std::to_string(15 * i) + "°");
      d_lat = std::max(d_lat, std::abs(m.lat_vel_range - ref.lat_vel_range));
      d_acc = std::max(d_acc, std::abs(m.peak_lat_acc - ref.peak_lat_acc));
      d_len = std::max(d_len, std::abs(m.path_length - ref.path_length));
      if (m.success && ref.success) d_ttg = std::max(d_ttg, std::abs(m.time_to_goal - ref.time_to_goal));
      d_fb = std::max(d_fb, std::abs(m.fallback_count - ref.fallback_count));
      outcome_changes += (m.success != ref.success || m.collision != ref.collision) ? 1 : 0;
    }
    std::printf("%-13s max |Δ| over 24 rotations: lat_vel_range %.4f m/s, peak_lat_acc %.4f m/s², path %.4f m, "
                "time_to_goal %.3f s, fallbacks %d, outcome changes %d\n",
                planner.c_str(), d_lat, d_acc, d_len, d_ttg, d_fb, outcome_changes);
  }
}

}  // namespace
}  // namespace occnav
