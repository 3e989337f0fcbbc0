// The steppable episode (EpisodeSim): driving it by hand with a registered planner gives
// run_episode's trace exactly; it stops where it should; finishing early keeps the current state.
// And external planner registration: names checked, built-ins protected, entries replaceable.
#include <gtest/gtest.h>

#include "occnav/episode/episode.hpp"
#include "occnav/planners/registry.hpp"
#include "support/scene_builder.hpp"

namespace occnav {
namespace {

Scenario occluded() {
  Scenario s = test::straight_road("occluded", 20.0);
  s.sim.time_limit = 30.0;
  s.obstacles = {test::block_spec("occluder", {6.0, 1.6}),
                 test::block_spec("mover", {9.0, 2.4}, LateralMotion{2.0, -0.8, 4.0})};
  return s;
}

void expect_same_trace(const EpisodeRecord& a, const EpisodeRecord& b) {
  ASSERT_EQ(a.trace.size(), b.trace.size());
  for (std::size_t i = 0; i < a.trace.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(a.trace[i].t, b.trace[i].t);
    EXPECT_EQ(a.trace[i].pose, b.trace[i].pose);
    EXPECT_EQ(a.trace[i].v_lat, b.trace[i].v_lat);
    EXPECT_EQ(a.trace[i].a_lat, b.trace[i].a_lat);
    EXPECT_EQ(a.trace[i].v_cmd, b.trace[i].v_cmd);
    EXPECT_EQ(a.trace[i].omega_cmd, b.trace[i].omega_cmd);
    EXPECT_EQ(a.trace[i].clearance, b.trace[i].clearance);
    EXPECT_EQ(a.trace[i].visible_count, b.trace[i].visible_count);
    EXPECT_EQ(a.trace[i].planned, b.trace[i].planned);
  }
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t i = 0; i < a.events.size(); ++i) {
    EXPECT_EQ(a.events[i].t, b.events[i].t);
    EXPECT_EQ(a.events[i].kind, b.events[i].kind);
    EXPECT_EQ(a.events[i].detail, b.events[i].detail);
  }
}

TEST(EpisodeSim, DrivenByHandEqualsRunEpisode) {
  const Scenario s = occluded();
  for (const char* name : {"tracker", "mpc-worst"}) {
    SCOPED_TRACE(name);
    EpisodeOptions o;
    o.planner = name;
    const EpisodeResult ref = run_episode(s, o);
    auto planner = make_planner(name, s);
    EpisodeSim sim(s, s.seed, o);
    planner->reset(s.seed);
    int steps = 0;
    while (!sim.done()) {
      EXPECT_EQ(sim.control_step(), steps);
      EXPECT_DOUBLE_EQ(sim.observation().t, 0.1 * steps);
      sim.step(planner->plan(sim.observation()));
      ++steps;
    }
    const EpisodeResult mine = sim.finish();
    expect_same_trace(mine.record, ref.record);
    EXPECT_EQ(mine.metrics.collision, ref.metrics.collision);
    EXPECT_EQ(mine.metrics.lat_vel_range, ref.metrics.lat_vel_range);
    EXPECT_EQ(mine.metrics.steps, steps);
    EXPECT_EQ(mine.status, "ok");
  }
}

TEST(EpisodeSim, StopsAtTheTimeLimitAndOnCollision) {
  Scenario s = occluded();
  s.sim.time_limit = 1.05;  // 105 physics steps: control steps at 0, 0.1, ..., 1.0, final row at 1.05
  EpisodeSim sim(s, 1, {});
  Plan stand;  // v = 0: stands still (stall detection needs 10 s)
  int steps = 0;
  while (!sim.done()) {
    sim.step(stand);
    ++steps;
  }
  EXPECT_EQ(steps, 11);
  EXPECT_EQ(sim.stop_reason(), "time limit");
  const EpisodeResult r = sim.finish();
  EXPECT_DOUBLE_EQ(r.record.trace.back().t, 1.05);
  EXPECT_FALSE(r.record.trace.back().planned);
  EXPECT_THROW(sim.finish(), InternalError);

  // Straight into a block on the route with stop_on_collision: the episode ends at the contact,
  // when the car's front (0.4 m ahead of its centre) reaches the block's face at x = 9.25 m.
  s = occluded();
  s.sim.stop_on_collision = true;
  ObstacleSpec wall;
  wall.name = "wall";
  wall.box = {{10.0, 0.0}, {1.5, 1.5}, 0.0};
  s.obstacles = {wall};  // nothing else to run into
  EpisodeSim crash(s, 1, {});
  Plan go;
  go.v_cmd = 1.8;
  while (!crash.done()) crash.step(go);
  EXPECT_EQ(crash.stop_reason(), "collision");
  const EpisodeResult c = crash.finish();
  EXPECT_TRUE(c.metrics.collision);
  EXPECT_EQ(c.metrics.first_collision_obstacle, "wall");
  EXPECT_NEAR(c.record.trace.back().pose.p.x, 9.25 - 0.4, 0.05);
}

TEST(EpisodeSim, FinishingEarlyKeepsTheCurrentState) {
  const Scenario s = occluded();
  EpisodeSim sim(s, 1, {});
  Plan go;
  go.v_cmd = 1.0;
  for (int i = 0; i < 5; ++i) sim.step(go);
  const double t = sim.time();
  EXPECT_DOUBLE_EQ(t, 0.5);
  const EpisodeResult r = sim.finish();
  ASSERT_EQ(r.record.trace.size(), 6u);  // five planned rows, then the state at 0.5 s unplanned
  EXPECT_FALSE(r.record.trace.back().planned);
  EXPECT_DOUBLE_EQ(r.record.trace.back().t, t);
  EXPECT_EQ(r.metrics.steps, 5);
  EXPECT_EQ(r.status, "ok");
  EXPECT_EQ(sim.stop_reason(), "stopped");
}

TEST(EpisodeSim, StopHereRecordsAPlannerError) {
  const Scenario s = occluded();
  EpisodeSim sim(s, 1, {});
  sim.stop_here("error: planner x: broke");
  EXPECT_TRUE(sim.done());
  const EpisodeResult r = sim.finish();
  EXPECT_EQ(r.status, "error: planner x: broke");
  ASSERT_EQ(r.record.trace.size(), 1u);
  EXPECT_FALSE(r.record.trace[0].planned);
}

TEST(EpisodeSim, LimitCommandClampsLikePlannerPlan) {
  RobotSpec r;
  const Vec2 fast = limit_command(r, 100.0, 100.0);
  EXPECT_EQ(fast.x, r.max_speed);
  EXPECT_DOUBLE_EQ(fast.y, r.max_speed * std::tan(r.max_steer) / r.wheelbase);
  const Vec2 back = limit_command(r, -1.0, -0.1);
  EXPECT_EQ(back.x, r.min_speed);
  EXPECT_EQ(back.y, -1e-9);  // no yaw rate at standstill (the 1e-9 floor keeps the range valid)
}

class Still final : public Planner {
 public:
  explicit Still(ParamSet p) : Planner(std::move(p)) {}
  std::string name() const override { return "still"; }

 protected:
  void do_plan(const Observation&, Plan& out) override { out.v_cmd = params_.number("speed"); }
};

PlannerInfo still_info(double default_speed) {
  PlannerInfo info;
  info.name = "ext-still";
  info.paper_name = "Still";
  info.description = "stands (or creeps) straight ahead";
  info.declare = [default_speed] {
    return std::vector<ParamDecl>{{"speed", ParamKind::kNumber, default_speed, "m/s", 0.0, 3.0, {}, "speed"}};
  };
  info.make = [](ParamSet p) -> std::unique_ptr<Planner> { return std::make_unique<Still>(std::move(p)); };
  return info;
}

TEST(EpisodeSim, RollingStartHasNoLateralAccelerationAtTimeZero) {
  // Start at 2 m/s heading 30 deg off the path (along x): v_lat(0) = 2 sin 30 deg = 1 m/s. The car
  // had that velocity before t = 0, so a_lat(0) is 0; from rest it would read 1 m/s x 10 Hz = 10 m/s^2.
  Scenario s = test::straight_road("rolling", 20.0);
  s.format = 2;
  s.robot.start.theta = kPi / 6.0;
  s.robot.start_speed = 2.0;
  EpisodeOptions o;
  o.planner = "tracker";
  const EpisodeResult r = run_episode(s, o);
  ASSERT_GE(r.record.trace.size(), 2u);
  EXPECT_DOUBLE_EQ(r.record.trace[0].v, 2.0);
  EXPECT_NEAR(r.record.trace[0].v_lat, 1.0, 1e-12);
  EXPECT_EQ(r.record.trace[0].a_lat, 0.0);
  // Later rows are the backward difference as always.
  EXPECT_DOUBLE_EQ(r.record.trace[1].a_lat, (r.record.trace[1].v_lat - r.record.trace[0].v_lat) * s.sim.control_rate);
}

TEST(ExternalPlanners, RegisterReplaceAndRefuse) {
  const std::size_t before = planner_registry().size();
  register_external_planner(still_info(0.0));
  EXPECT_EQ(planner_registry().size(), before + 1);
  EXPECT_TRUE(is_external_planner("ext-still"));
  EXPECT_FALSE(is_external_planner("cmpc"));
  const PlannerInfo& entry = find_planner("ext-still");
  // It runs like any registered planner.
  EpisodeOptions o;
  o.planner = "ext-still";
  o.overrides = {{"speed", "0.5"}};
  const EpisodeResult r = run_episode(occluded(), o);
  EXPECT_EQ(r.record.trace.front().v_cmd, 0.5);
  // Registering the name again replaces the entry in place (references stay valid).
  register_external_planner(still_info(1.0));
  EXPECT_EQ(planner_registry().size(), before + 1);
  EXPECT_EQ(&entry, &find_planner("ext-still"));
  EXPECT_EQ(std::get<double>(resolve_params("ext-still", occluded()).values()[0].second), 1.0);
  // Built-in names and odd names are refused.
  PlannerInfo bad = still_info(0.0);
  bad.name = "cmpc";
  EXPECT_THROW(register_external_planner(bad), InputError);
  for (const char* n : {"", "a b", "x/y", "semi;colon"}) {
    bad.name = n;
    EXPECT_THROW(register_external_planner(bad), InputError) << n;
  }
  bad = still_info(0.0);
  bad.make = nullptr;
  EXPECT_THROW(register_external_planner(bad), InputError);
}

}  // namespace
}  // namespace occnav
