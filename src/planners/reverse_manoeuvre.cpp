#include "occnav/planners/reverse_manoeuvre.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "occnav/planning/occlusion.hpp"

namespace occnav::branch {

namespace {
constexpr double kSample = 0.1;       // m between arc samples
constexpr double kStanding = 0.1;     // m/s: below this the robot counts as standing
constexpr double kStopped = 0.05;     // m/s: a braking manoeuvre ends below this
constexpr double kReverseSpeed = 0.5; // m/s: the fastest backing speed (also ≤ |min_speed|, v_ref / 2)
}  // namespace

Pose arc_pose(const Pose& start, double kappa, double s) {
  const double th0 = start.theta;
  if (std::abs(kappa) < 1e-9) return Pose{start.p + Vec2{std::cos(th0), std::sin(th0)} * s, th0};
  const double th = th0 + kappa * s;
  return Pose{start.p + Vec2{std::sin(th) - std::sin(th0), std::cos(th0) - std::cos(th)} * (1.0 / kappa), th};
}

bool arc_free(const Observation& obs, double kappa, double s, double margin) {
  const double inflate = obs.robot->bounding_radius() + margin;
  thread_local std::vector<Circle> cover;
  const int n = std::max(1, static_cast<int>(std::ceil(std::abs(s) / kSample)));
  for (const VisibleObstacle& o : obs.obstacles) {
    // Skip obstacles that no sample can reach.
    if (distance(o.bound.c, obs.pose.p) - o.bound.r > std::abs(s) + inflate) continue;
    obstacle_cover(o, cover);
    for (int i = 1; i <= n; ++i) {
      const Vec2 p = arc_pose(obs.pose, kappa, s * i / n).p;
      for (const Circle& c : cover)
        if (squared_norm(p - c.c) <= (c.r + inflate) * (c.r + inflate)) return false;
    }
  }
  return true;
}

void ReverseManoeuvre::reset() {
  active_ = false;
  braking_ = false;
  kappa_ = 0.0;
  travelled_ = 0.0;
  count_ = 0;
}

bool ReverseManoeuvre::try_start(const Observation& obs, Vec2 target) {
  const RobotSpec& r = *obs.robot;
  if (active_ || params_.distance <= 0.0 || r.min_speed >= 0.0 || count_ >= params_.max_manoeuvres) return false;
  if (std::abs(obs.v) >= kStanding) return false;
  const double kmax = std::tan(r.max_steer) / r.wheelbase;
  const Vec2 to = rotate(target - obs.pose.p, -obs.pose.theta);
  const double side = to.y >= 0.0 ? 1.0 : -1.0;
  // Facing a block: no forward arc free. Turned away: the target behind the car and the
  // tightest forward turn toward it blocked (a U-turn does not fit); then the backward arc that
  // swings the nose toward the target comes first (a K-turn).
  const bool blocked = !arc_free(obs, -kmax, params_.probe, params_.margin) &&
                       !arc_free(obs, 0.0, params_.probe, params_.margin) &&
                       !arc_free(obs, kmax, params_.probe, params_.margin);
  const bool turned_away = to.x < 0.0 && !arc_free(obs, side * kmax, kPi / kmax, params_.margin);
  if (!blocked && !turned_away) return false;
  const double first = blocked ? 0.0 : -side * kmax, second = blocked ? -side * kmax : 0.0;
  for (double k : {first, second, side * kmax}) {
    if (!arc_free(obs, k, -params_.distance, params_.margin)) continue;
    active_ = true;
    braking_ = false;
    kappa_ = k;
    travelled_ = 0.0;
    ++count_;
    return true;
  }
  return false;
}

void ReverseManoeuvre::command(const Observation& obs, Plan& out) {
  const RobotSpec& r = *obs.robot;
  travelled_ += std::abs(obs.v) * obs.control_period;
  const double speed = std::min({kReverseSpeed, -r.min_speed, 0.5 * obs.v_ref});
  // Brake once the rest of the distance is what braking from the current speed takes, or when
  // the rest of the arc is no longer free (a mover came into it).
  const double rest = params_.distance - travelled_;
  if (!braking_ && (rest <= obs.v * obs.v / (2.0 * r.max_decel) + speed * obs.control_period ||
                    !arc_free(obs, kappa_, -std::max(rest, kSample), params_.margin)))
    braking_ = true;
  const double v = braking_ ? 0.0 : -speed;
  out.v_cmd = v;
  out.omega_cmd = v * kappa_;
  out.status = PlanStatus::kOpenLoop;
  if (braking_ && std::abs(obs.v) < kStopped) active_ = false;
}

}  // namespace occnav::branch
