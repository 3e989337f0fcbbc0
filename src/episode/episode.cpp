// The episode loop (DESIGN.md §1): at the physics rate the car integrates and the world steps;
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

#include "occnav/planning/registry.hpp"
#include "occnav/sim/perception.hpp"
#include "occnav/sim/vehicle.hpp"
#include "occnav/sim/world.hpp"

namespace occnav {

namespace {

// Smallest distance from the car's footprint to any obstacle box, m (+inf without obstacles).
double clearance_of(const OrientedBox& footprint, const World& world, int* nearest) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < world.obstacle_count(); ++i) {
    const double d = box_distance(footprint, world.obstacle_box(i));
    if (d < best) {
      best = d;
      if (nearest) *nearest = i;
    }
  }
  return best;
}

// Everything that changes during an episode (the "data" beside the immutable Scenario).
struct EpisodeState {
  long physics_step = 0;          // physics steps taken
  int control_step = 0;           // control steps taken (plan() calls)
  double prev_v_lat = 0.0;        // lateral velocity at the previous control step (car starts at rest)
  std::vector<char> visible;      // visibility per obstacle at the last control step
  std::vector<char> seen;         // seen at least once
  std::vector<char> triggered;    // mover started
  bool goal_reached = false;
  bool collided = false;
  double closest = std::numeric_limits<double>::infinity();  // smallest clearance in the trace, m
  double closest_t = 0.0;
  int closest_obstacle = -1;
};

}  // namespace

EpisodeResult run_episode(const Scenario& scenario, const EpisodeOptions& options) {
  // Set-up: bad configuration throws InputError here, before anything runs.
  EpisodeResult result;
  result.scenario_name = scenario.name;
  result.planner = options.planner;
  result.seed = options.seed.value_or(scenario.seed);
  result.overrides = options.overrides;
  std::unique_ptr<Planner> planner = make_planner(options.planner, scenario, options.overrides);
  result.params = planner->params();
  if (options.configure_planner) options.configure_planner(*planner);

  const SimSpec& sim = scenario.sim;
  if (!(sim.physics_rate > 0.0) || !(sim.control_rate > 0.0) || sim.control_rate > sim.physics_rate)
    throw InputError("simulation rates must be positive with control_rate <= physics_rate");
  const double dt = 1.0 / sim.physics_rate;
  const long substeps = std::max(1L, std::lround(sim.physics_rate / sim.control_rate));
  const double control_dt = dt * static_cast<double>(substeps);
  const long max_physics_steps = std::lround(std::ceil(sim.time_limit / dt - 1e-9));

  World world(scenario);
  AckermannVehicle vehicle(scenario.robot);
  vehicle.reset(scenario.robot.start);
  const Perception perception(scenario.sensor, world);
  planner->reset(result.seed);

  const int n_obstacles = world.obstacle_count();
  EpisodeState st;
  st.visible.assign(n_obstacles, 0);
  st.seen.assign(n_obstacles, 0);
  st.triggered.assign(n_obstacles, 0);
  std::vector<char> hidden_at_start(n_obstacles, 0);

  // The observation is reused every step; its pointers point into the scenario.
  Observation obs;
  obs.seed = result.seed;
  obs.goal = scenario.robot.goal;
  obs.v_ref = scenario.robot.v_ref;
  obs.reference_path = &scenario.reference_path;
  obs.sensor = scenario.sensor;
  obs.robot = &scenario.robot;
  obs.default_obstacle_size = scenario.default_obstacle_size;
  obs.control_period = control_dt;

  EpisodeRecord& rec = result.record;
  rec.trace.reserve(static_cast<std::size_t>(max_physics_steps / substeps + 2));
  const bool want_steps = options.record_steps || static_cast<bool>(options.on_step);
  const auto wall_start = std::chrono::steady_clock::now();

  // A trace row of the current state; the plan fields are filled by the caller.
  auto make_row = [&](double t, bool on_control_step) {
    const VehicleState& vs = vehicle.state();
    TraceRow row;
    row.t = t;
    row.pose = vs.pose;
    row.v = vs.v;
    row.omega = vs.omega;
    row.steer = vs.steer;
    // Velocity in the frame of the reference path at the robot's projection (DESIGN.md §4).
    const PathProjection proj = project_on_path(scenario.reference_path, vs.pose.p);
    row.v_lon = dot(vs.velocity, proj.tangent);
    row.v_lat = dot(vs.velocity, perp(proj.tangent));
    // Lateral acceleration: v_lat differentiated at the control rate.
    row.a_lat = on_control_step ? (row.v_lat - st.prev_v_lat) / control_dt : 0.0;
    if (on_control_step) st.prev_v_lat = row.v_lat;
    int nearest = -1;
    row.clearance = clearance_of(vehicle.footprint(), world, &nearest);
    if (row.clearance < st.closest) {
      st.closest = row.clearance;
      st.closest_t = t;
      st.closest_obstacle = nearest;
    }
    return row;
  };

  // A snapshot of the world for replay and rendering.
  auto make_step = [&](double t, const Plan& plan) {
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
  };

  std::string stop_reason;  // empty while running
  try {
    double stall_since = 0.0;  // last time the robot moved at stall_speed or faster, s
    while (true) {
      const double t = static_cast<double>(st.physics_step) / sim.physics_rate;  // exact for round rates
      const bool on_control_step = st.physics_step % substeps == 0;

      // Stop conditions, checked on the state reached by the last physics step.
      if (st.goal_reached) stop_reason = "goal";
      else if (st.collided && sim.stop_on_collision) stop_reason = "collision";
      else if (st.physics_step >= max_physics_steps) stop_reason = "time limit";
      else if (options.stall_time > 0.0 && t - stall_since >= options.stall_time) {
        int nearest = -1;  // the clearance when it fires: a stall with room to move is a planner failure
        const double c = clearance_of(vehicle.footprint(), world, &nearest);
        char buf[64];
        std::snprintf(buf, sizeof buf, "stood still, clearance %.3f m", c);
        rec.events.push_back({t, EventKind::kStalled, nearest, buf});
        stop_reason = "stalled";
      }
      else if (options.wall_clock_limit_s > 0.0 && on_control_step &&
               std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count() >
                   options.wall_clock_limit_s) {
        result.status = "error: wall-clock limit";
        stop_reason = "wall clock";
      }
      if (!stop_reason.empty()) {
        TraceRow row = make_row(t, on_control_step);
        row.planned = false;
        row.visible_count = static_cast<int>(std::count(st.visible.begin(), st.visible.end(), 1));
        rec.trace.push_back(row);
        break;
      }

      if (on_control_step) {
        // Perception: visible obstacles only; note first sights of those hidden at the start.
        const VehicleState& vs = vehicle.state();
        perception.observe(vs.pose, obs.obstacles, st.visible);
        for (int i = 0; i < n_obstacles; ++i) {
          if (st.control_step == 0) hidden_at_start[i] = st.visible[i] ? 0 : 1;
          if (st.visible[i] && !st.seen[i]) {
            st.seen[i] = 1;
            if (hidden_at_start[i])
              rec.events.push_back({t, EventKind::kFirstSeen, i, scenario.obstacles[i].name + " first seen"});
          }
        }
        obs.t = t;
        obs.step = st.control_step;
        obs.pose = vs.pose;
        obs.v = vs.v;
        obs.omega = vs.omega;
        obs.steer = vs.steer;

        // Plan; a planner that throws ends the episode with an error status, not the program.
        TraceRow row = make_row(t, true);
        const Plan* plan = nullptr;
        if (options.on_observation) options.on_observation(obs);
        try {
          plan = &planner->plan(obs);
        } catch (const std::exception& e) {
          result.status = std::string("error: planner ") + options.planner + ": " + e.what();
        }
        if (!plan) {
          row.planned = false;
          row.visible_count = static_cast<int>(obs.obstacles.size());
          rec.trace.push_back(row);
          break;
        }
        row.v_cmd = plan->v_cmd;
        row.omega_cmd = plan->omega_cmd;
        row.plan_ms = plan->telemetry.plan_ms;
        row.solve_ms = plan->telemetry.solve_ms;
        row.iterations = plan->telemetry.iterations;
        row.converged = plan->telemetry.converged;
        row.fallback = plan->telemetry.fallback || plan->status == PlanStatus::kFallback;
        row.status = plan->status;
        row.visible_count = static_cast<int>(obs.obstacles.size());
        rec.trace.push_back(row);
        if (want_steps) {
          RecordedStep s = make_step(t, *plan);
          if (options.on_step) options.on_step(s);
          if (options.record_steps) rec.steps.push_back(std::move(s));
        }
        vehicle.set_command(plan->v_cmd, plan->omega_cmd);
        ++st.control_step;
      }

      // Physics: the car integrates first, then the world follows it and reports contacts.
      vehicle.step(dt);
      world.step(dt, vehicle.state().pose, vehicle.state().velocity);
      ++st.physics_step;
      const double t1 = static_cast<double>(st.physics_step) / sim.physics_rate;
      if (std::abs(vehicle.state().v) >= options.stall_speed) stall_since = t1;

      for (int i = 0; i < n_obstacles; ++i) {
        if (!st.triggered[i] && world.obstacle_triggered(i)) {
          st.triggered[i] = 1;
          rec.events.push_back({t1, EventKind::kMoverStarted, i, scenario.obstacles[i].name + " started moving"});
        }
      }
      for (const ContactEvent& c : world.new_contacts()) {
        st.collided = true;
        const std::string who = c.obstacle >= 0 && c.obstacle < n_obstacles ? scenario.obstacles[c.obstacle].name : "?";
        rec.events.push_back({t1, EventKind::kCollision, c.obstacle, "contact with " + who});
      }
      if (!st.goal_reached && distance(vehicle.state().pose.p, scenario.robot.goal) <= scenario.robot.goal_tolerance) {
        st.goal_reached = true;
        rec.events.push_back({t1, EventKind::kGoalReached, -1, "within the goal tolerance"});
      }
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    result.status = std::string("error: ") + e.what();
  }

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
    e.detail = "clearance " + std::string(buf) + " to " + scenario.obstacles[e.obstacle].name;
    // Keep the events in time order (stable: equal times keep their order of occurrence).
    auto pos = std::upper_bound(rec.events.begin(), rec.events.end(), e.t,
                                [](double tt, const EpisodeEvent& x) { return tt < x.t; });
    rec.events.insert(pos, e);
  }
  result.metrics = compute_metrics(rec, scenario);
  return result;
}

}  // namespace occnav
