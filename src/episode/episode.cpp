// The episode loop (docs/DESIGN.md §1): at the physics rate the car integrates and the world steps;
// at the control rate perception builds an Observation, the planner plans, and the recorder
// writes a trace row. Events (first sight, mover start, collision, closest approach, goal) are
// stamped with physics-rate times.
#include "occnav/episode/episode.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>

#include "occnav/core/deadline.hpp"
#include "occnav/planning/episode_observation.hpp"
#include "occnav/planners/registry.hpp"
#include "occnav/scenario/path_frame.hpp"
#include "occnav/sim/perception.hpp"
#include "occnav/sim/vehicle.hpp"
#include "occnav/sim/world.hpp"

namespace occnav {

namespace {

// Everything that changes during an episode (the "data" beside the immutable Scenario).
struct EpisodeState {
  long physics_step = 0;          // physics steps taken
  int control_step = 0;           // control steps taken (plan() calls)
  double prev_v_lat = 0.0;        // lateral velocity at the previous control step (before t = 0: the start's)
  std::vector<char> visible;      // visibility per obstacle at the last control step
  std::vector<char> seen;         // seen at least once
  std::vector<char> triggered;    // mover started
  bool goal_reached = false;
  bool collided = false;
  double closest = std::numeric_limits<double>::infinity();  // smallest clearance in the trace, m
  double closest_t = 0.0;
  int closest_obstacle = -1;
  double stall_since = 0.0;       // last time the robot moved at stall_speed or faster, s
};

}  // namespace

struct EpisodeSim::Impl {
  Impl(const Scenario& sc, std::uint64_t seed_, const EpisodeOptions& opt)
      : scenario(sc),
        options(opt),
        seed(seed_),
        world(sc),
        vehicle(sc.robot),
        perception(sc.sensor, world),
        path_frame(sc.reference_path) {}

  const Scenario& scenario;
  EpisodeOptions options;
  std::uint64_t seed;
  double dt = 0.0;
  long substeps = 1;
  double control_dt = 0.0;
  long max_physics_steps = 0;
  World world;
  AckermannVehicle vehicle;
  Perception perception;
  PathFrame path_frame;  // the reference path with rounded corners: the lateral metrics' frame
  int n_obstacles = 0;
  EpisodeState st;
  std::vector<char> hidden_at_start;
  Observation obs;       // reused every step; its pointers point into the scenario
  EpisodeResult result;  // record and status; metrics at finish()
  bool want_steps = false;
  // The wall-clock limit's end (none without a limit): the one test of step(), plan() and the loop.
  std::optional<std::chrono::steady_clock::time_point> wall_deadline;
  bool wall_clock_exceeded() const { return wall_deadline && std::chrono::steady_clock::now() >= *wall_deadline; }
  bool done = false;
  bool finished = false;
  std::string stop_reason;  // empty while running
  TraceRow pending;         // the current control step's row, completed by step()

  // A trace row of the current state; the plan fields are filled by the caller.
  TraceRow make_row(double t, bool on_control_step) {
    const VehicleState& vs = vehicle.state();
    TraceRow row;
    row.t = t;
    row.pose = vs.pose;
    row.v = vs.v;
    row.omega = vs.omega;
    row.steer = vs.steer;
    // Velocity in the frame of the reference path at the robot's projection, corners rounded
    // (path_frame.hpp; docs/DESIGN.md §4).
    const Vec2 tangent = path_frame.tangent(vs.pose.p);
    row.v_lon = dot(vs.velocity, tangent);
    row.v_lat = dot(vs.velocity, perp(tangent));
    // Lateral acceleration: v_lat differentiated at the control rate.
    row.a_lat = on_control_step ? (row.v_lat - st.prev_v_lat) / control_dt : 0.0;
    if (on_control_step) st.prev_v_lat = row.v_lat;
    int nearest = -1;
    row.clearance = world.clearance(vehicle.footprint(), &nearest);
    if (row.clearance < st.closest) {
      st.closest = row.clearance;
      st.closest_t = t;
      st.closest_obstacle = nearest;
    }
    return row;
  }

  // A snapshot of the world for replay and rendering.
  RecordedStep make_step(double t, const Plan& plan) {
    RecordedStep s;
    const VehicleState& vs = vehicle.state();
    s.t = t;
    s.pose = vs.pose;
    s.v = vs.v;
    s.steer = vs.steer;
    s.velocity = vs.velocity;
    s.obstacles.reserve(n_obstacles);
    for (int i = 0; i < n_obstacles; ++i) {
      RecordedObstacle o;
      o.box = world.obstacle_box(i);
      o.visible = st.visible[i] != 0;
      o.moving = squared_norm(world.obstacle_velocity(i)) > 0.0;
      s.obstacles.push_back(o);
    }
    s.plan = plan;
    return s;
  }

  double now() const { return static_cast<double>(st.physics_step) / scenario.sim.physics_rate; }  // exact for round rates

  // Runs physics steps until the next control step (observation ready) or a stop condition.
  void advance() {
    EpisodeRecord& rec = result.record;
    while (true) {
      const double t = now();
      const bool on_control_step = st.physics_step % substeps == 0;

      // Stop conditions, checked on the state reached by the last physics step.
      if (st.goal_reached) stop_reason = "goal";
      else if (st.collided && scenario.sim.stop_on_collision) stop_reason = "collision";
      else if (st.physics_step >= max_physics_steps) stop_reason = "time limit";
      else if (options.stall_time > 0.0 && t - st.stall_since >= options.stall_time) {
        int nearest = -1;  // the clearance when it fires: a stall with room to move is a planner failure
        const double c = world.clearance(vehicle.footprint(), &nearest);
        char buf[64];
        std::snprintf(buf, sizeof buf, "stood still, clearance %.3f m", c);
        rec.events.push_back({t, EventKind::kStalled, nearest, buf});
        stop_reason = "stalled";
      }
      else if (on_control_step && wall_clock_exceeded()) {
        result.status = "error: wall-clock limit";
        stop_reason = "wall clock";
      }
      else if (options.cancel && on_control_step && options.cancel->load()) {
        result.status = "error: interrupted";
        stop_reason = "interrupted";
      }
      if (!stop_reason.empty()) {
        TraceRow row = make_row(t, on_control_step);
        row.planned = false;
        row.visible_count = static_cast<int>(obs.obstacles.size());  // as of the last perception
        rec.trace.push_back(row);
        done = true;
        return;
      }

      if (on_control_step) {
        // Perception: visible obstacles only; note first sights of those hidden at the start.
        const VehicleState& vs = vehicle.state();
        perception.observe(vs.pose, obs.obstacles, st.visible);
        if (st.control_step == 0)
          for (int i = 0; i < n_obstacles; ++i) hidden_at_start[i] = st.visible[i] ? 0 : 1;
        for (const VisibleObstacle& o : obs.obstacles) {  // the visible ones, index order
          const int i = o.id;
          if (st.seen[i]) continue;
          st.seen[i] = 1;
          if (hidden_at_start[i]) {
            EpisodeEvent e{t, EventKind::kFirstSeen, i, scenario.obstacles[i].name + " first seen"};
            encounter(i, e);
            rec.events.push_back(e);
          }
        }
        obs.t = t;
        obs.step = st.control_step;
        obs.pose = vs.pose;
        obs.v = vs.v;
        obs.omega = vs.omega;
        obs.steer = vs.steer;
        pending = make_row(t, true);
        return;  // the caller plans
      }
      physics_step();
    }
  }

  // The encounter geometry of obstacle i now (EpisodeEvent::distance, lead).
  void encounter(int i, EpisodeEvent& e) const {
    const OrientedBox box = world.obstacle_box(i);
    e.distance = world.obstacle_distance(i, vehicle.footprint());  // the distance clearance() uses
    e.lead = project_on_path(scenario.reference_path, box.c).s -
             project_on_path(scenario.reference_path, vehicle.state().pose.p).s;
  }

  // One physics step: the car integrates first, then the world follows it and reports contacts.
  void physics_step() {
    EpisodeRecord& rec = result.record;
    vehicle.step(dt);
    world.step(dt, vehicle.state().pose, vehicle.state().velocity);
    ++st.physics_step;
    const double t1 = now();
    rec.peak_body_lat_acc = std::max(rec.peak_body_lat_acc, std::abs(vehicle.state().v * vehicle.state().omega));
    if (std::abs(vehicle.state().v) >= options.stall_speed) st.stall_since = t1;

    for (const int i : world.new_triggers()) {  // movers started in this step, index order
      if (st.triggered[i]) continue;
      st.triggered[i] = 1;
      EpisodeEvent e{t1, EventKind::kMoverStarted, i, scenario.obstacles[i].name + " started moving"};
      encounter(i, e);
      rec.events.push_back(e);
    }
    for (const ContactEvent& c : world.new_contacts()) {
      st.collided = true;
      const std::string who = c.obstacle >= 0 && c.obstacle < n_obstacles ? scenario.obstacles[c.obstacle].name : "?";
      rec.events.push_back({t1, EventKind::kCollision, c.obstacle, "contact with " + who});
    }
    if (!st.goal_reached) {
      const RobotSpec& r = scenario.robot;
      const bool reached = r.goal_region ? r.goal_region->contains(vehicle.state().pose)
                                         : distance(vehicle.state().pose.p, r.goal) <= r.goal_tolerance;
      if (reached) {
        st.goal_reached = true;
        rec.events.push_back({t1, EventKind::kGoalReached, -1, r.goal_region ? "inside the goal region" : "within the goal tolerance"});
      }
    }
  }

  // Runs `f`; a fault (other than bad input) ends the episode with an error status, as a fault in
  // the loop always has.
  template <class F>
  void guarded(F&& f) {
    try {
      f();
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& e) {
      result.status = std::string("error: ") + e.what();
      done = true;
    }
  }
};

EpisodeSim::EpisodeSim(const Scenario& scenario, std::uint64_t seed, const EpisodeOptions& options) {
  const SimSpec& sim = scenario.sim;
  if (!(sim.physics_rate > 0.0) || !(sim.control_rate > 0.0) || sim.control_rate > sim.physics_rate)
    throw InputError("simulation rates must be positive with control_rate <= physics_rate");
  impl_ = std::make_unique<Impl>(scenario, seed, options);
  Impl& m = *impl_;
  m.dt = 1.0 / sim.physics_rate;
  m.substeps = std::max(1L, std::lround(sim.physics_rate / sim.control_rate));
  m.control_dt = m.dt * static_cast<double>(m.substeps);
  m.max_physics_steps = std::lround(std::ceil(sim.time_limit / m.dt - 1e-9));
  m.vehicle.reset(scenario.robot.start, scenario.robot.start_speed);
  // A car that starts rolling (start.speed) had its start velocity before t = 0, so a_lat at t = 0
  // is measured from it, not from rest (0 for a car at rest, as before).
  m.st.prev_v_lat = dot(m.vehicle.state().velocity, perp(m.path_frame.tangent(scenario.robot.start.p)));
  // Format 2 `visible` triggers ask perception (never called for a scene without them).
  m.world.set_visibility_test([&m](const Pose& pose, int i) { return m.perception.is_visible(pose, i); });

  m.n_obstacles = m.world.obstacle_count();
  m.st.visible.assign(m.n_obstacles, 0);
  m.st.seen.assign(m.n_obstacles, 0);
  m.st.triggered.assign(m.n_obstacles, 0);
  m.hidden_at_start.assign(m.n_obstacles, 0);

  m.obs = episode_observation(scenario, seed, m.control_dt);

  m.result.scenario_name = scenario.name;
  m.result.seed = seed;
  m.result.record.trace.reserve(static_cast<std::size_t>(m.max_physics_steps / m.substeps + 2));
  m.want_steps = options.record_steps || static_cast<bool>(options.on_step);
  if (options.wall_clock_limit_s > 0.0)
    m.wall_deadline = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                            std::chrono::duration<double>(options.wall_clock_limit_s));
  m.guarded([&] { m.advance(); });
}

EpisodeSim::~EpisodeSim() = default;

bool EpisodeSim::done() const { return impl_->done; }
double EpisodeSim::time() const { return impl_->now(); }
int EpisodeSim::control_step() const { return impl_->st.control_step; }
const std::string& EpisodeSim::stop_reason() const { return impl_->stop_reason; }

const Observation& EpisodeSim::observation() const {
  OCCNAV_DEMAND(!impl_->done);
  return impl_->obs;
}

void EpisodeSim::step(const Plan& plan) {
  Impl& m = *impl_;
  OCCNAV_DEMAND(!m.done);
  m.guarded([&] {
    TraceRow& row = m.pending;
    row.v_cmd = plan.v_cmd;
    row.omega_cmd = plan.omega_cmd;
    row.plan_ms = plan.telemetry.plan_ms;
    row.solve_ms = plan.telemetry.solve_ms;
    row.iterations = plan.telemetry.iterations;
    row.converged = plan.telemetry.converged;
    row.fallback = plan.telemetry.fallback || plan.status == PlanStatus::kFallback;
    row.status = plan.status;
    row.visible_count = static_cast<int>(m.obs.obstacles.size());
    m.result.record.trace.push_back(row);
    if (m.want_steps) {
      RecordedStep s = m.make_step(m.obs.t, plan);
      if (m.options.on_step) m.options.on_step(s);
      if (m.options.record_steps) m.result.record.steps.push_back(std::move(s));
    }
    m.vehicle.set_command(plan.v_cmd, plan.omega_cmd);
    ++m.st.control_step;
    m.physics_step();
    m.advance();
  });
}

void EpisodeSim::stop_here(const std::string& status) {
  Impl& m = *impl_;
  OCCNAV_DEMAND(!m.done);
  m.result.status = status;
  TraceRow row = m.pending;
  row.planned = false;
  row.visible_count = static_cast<int>(m.obs.obstacles.size());
  m.result.record.trace.push_back(row);
  m.stop_reason = status == "ok" ? "stopped" : "planner error";
  m.done = true;
}

std::optional<std::chrono::steady_clock::time_point> EpisodeSim::wall_deadline() const { return impl_->wall_deadline; }

bool EpisodeSim::wall_clock_exceeded() const { return impl_->wall_clock_exceeded(); }

void EpisodeSim::stop_wall_clock() {
  stop_here("error: wall-clock limit");
  impl_->stop_reason = "wall clock";
}

void EpisodeSim::fail(const std::string& status) {
  Impl& m = *impl_;
  m.result.status = status;
  m.done = true;
}

EpisodeResult EpisodeSim::finish() {
  Impl& m = *impl_;
  OCCNAV_DEMAND(!m.finished);
  if (!m.done) stop_here("ok");
  m.finished = true;
  EpisodeState& st = m.st;
  EpisodeRecord& rec = m.result.record;
  // Closest approach over the trace (a collision is an approach to 0 at its time).
  if (st.closest_obstacle >= 0) {
    EpisodeEvent e{st.closest_t, EventKind::kClosestApproach, st.closest_obstacle, ""};
    for (const auto& c : rec.events)
      if (c.kind == EventKind::kCollision) {
        e.t = c.t;
        e.obstacle = c.obstacle;
        st.closest = 0.0;
        break;
      }
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3f m", st.closest);
    e.detail = "clearance " + std::string(buf) + " to " + m.scenario.obstacles[e.obstacle].name;
    // Keep the events in time order (stable: equal times keep their order of occurrence).
    auto pos = std::upper_bound(rec.events.begin(), rec.events.end(), e.t,
                                [](double tt, const EpisodeEvent& x) { return tt < x.t; });
    rec.events.insert(pos, e);
  }
  m.result.metrics = compute_metrics(rec, m.scenario);
  return std::move(m.result);
}

Vec2 limit_command(const RobotSpec& robot, double v, double omega) {
  const double vc = std::clamp(v, robot.min_speed, robot.max_speed);
  const double w_max = std::max(robot.max_yaw_rate(vc), 1e-9);
  return {vc, std::clamp(omega, -w_max, w_max)};
}

EpisodeResult run_episode(const Scenario& scenario, const EpisodeOptions& options) {
  // Set-up: bad configuration throws InputError here, before anything runs.
  std::unique_ptr<Planner> planner =
      options.params ? make_planner(options.planner, *options.params) : make_planner(options.planner, scenario, options.overrides);
  ParamSet params = planner->params();
  if (options.configure_planner) options.configure_planner(*planner);
  const std::uint64_t seed = options.seed.value_or(scenario.seed);

  EpisodeSim sim(scenario, seed, options);
  planner->reset(seed);
  while (!sim.done()) {
    const Observation& obs = sim.observation();
    // A fault in the observer ends the episode; a planner that throws ends it with an error
    // status, not the program.
    try {
      if (options.on_observation) options.on_observation(obs);
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& e) {
      sim.fail(std::string("error: ") + e.what());
      break;
    }
    const Plan* plan = nullptr;
    try {
      // The wall-clock limit reaches inside plan(): the solver stops between ADMM iterations.
      const DeadlineScope deadline(sim.wall_deadline());
      plan = &planner->plan(obs);
    } catch (const std::exception& e) {
      sim.stop_here(std::string("error: planner ") + options.planner + ": " + e.what());
      break;
    }
    if (sim.wall_clock_exceeded()) {  // a plan cut short is not executed
      sim.stop_wall_clock();
      break;
    }
    sim.step(*plan);
  }
  EpisodeResult result = sim.finish();
  result.planner = options.planner;
  result.params = std::move(params);
  result.overrides = options.overrides;
  return result;
}

}  // namespace occnav
