// The scenario loader: the shipped scenarios load with the values written in them, files round
// trip through scenario_to_yaml, and bad input gives messages with file, line, column, key and
// value (checked as text).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "occnav/scenario/loader.hpp"

using namespace occnav;

namespace {

const std::string kPaper = std::string(OCCNAV_SOURCE_DIR) + "/scenarios/paper.yaml";
const std::string kCorridor = std::string(OCCNAV_SOURCE_DIR) + "/scenarios/corridor.yaml";

// The message of the InputError that loading `text` throws ("" and a test failure otherwise).
std::string error_of(const std::string& text, const std::string& file = "inline.yaml") {
  try {
    (void)load_scenario_text(text, file);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return "";
}

// A small valid scenario, line by line (line numbers below refer to this text).
const std::string kMinimal =
    "name: minimal\n"                       // 1
    "robot:\n"                              // 2
    "  start: {x: 0, y: 0}\n"               // 3
    "  goal: {x: 10, y: 0}\n";              // 4

void expect_same(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.seed, b.seed);
  const RobotSpec &ra = a.robot, &rb = b.robot;
  EXPECT_EQ(ra.length, rb.length);
  EXPECT_EQ(ra.width, rb.width);
  EXPECT_EQ(ra.wheelbase, rb.wheelbase);
  EXPECT_EQ(ra.max_steer, rb.max_steer);
  EXPECT_EQ(ra.max_steer_rate, rb.max_steer_rate);
  EXPECT_EQ(ra.max_speed, rb.max_speed);
  EXPECT_EQ(ra.min_speed, rb.min_speed);
  EXPECT_EQ(ra.max_accel, rb.max_accel);
  EXPECT_EQ(ra.max_decel, rb.max_decel);
  EXPECT_EQ(ra.v_ref, rb.v_ref);
  EXPECT_EQ(ra.start, rb.start);
  EXPECT_EQ(ra.goal, rb.goal);
  EXPECT_EQ(ra.goal_tolerance, rb.goal_tolerance);
  EXPECT_EQ(a.sensor.range, b.sensor.range);
  EXPECT_EQ(a.sensor.fov, b.sensor.fov);
  EXPECT_EQ(a.reference_path, b.reference_path);
  EXPECT_EQ(a.default_obstacle_size, b.default_obstacle_size);
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
    const ObstacleSpec &oa = a.obstacles[i], &ob = b.obstacles[i];
    EXPECT_EQ(oa.name, ob.name);
    EXPECT_EQ(oa.box.c, ob.box.c);
    EXPECT_EQ(oa.box.size, ob.box.size);
    EXPECT_EQ(oa.box.yaw, ob.box.yaw);
    ASSERT_EQ(oa.motion.has_value(), ob.motion.has_value());
    if (oa.motion) {
      EXPECT_EQ(oa.motion->trigger_distance, ob.motion->trigger_distance);
      EXPECT_EQ(oa.motion->velocity, ob.motion->velocity);
      EXPECT_EQ(oa.motion->travel, ob.motion->travel);
    }
  }
  EXPECT_EQ(a.sim.physics_rate, b.sim.physics_rate);
  EXPECT_EQ(a.sim.control_rate, b.sim.control_rate);
  EXPECT_EQ(a.sim.time_limit, b.sim.time_limit);
  EXPECT_EQ(a.sim.stop_on_collision, b.sim.stop_on_collision);
  ASSERT_EQ(a.planner_params.size(), b.planner_params.size());
  for (const auto& [planner, overrides] : a.planner_params) {
    ASSERT_TRUE(b.planner_params.count(planner)) << planner;
    const auto& other = b.planner_params.at(planner);
    ASSERT_EQ(overrides.size(), other.size());
    for (std::size_t i = 0; i < overrides.size(); ++i) {
      EXPECT_EQ(overrides[i].key, other[i].key);
      EXPECT_EQ(overrides[i].value, other[i].value) << planner << "." << overrides[i].key;
    }
  }
}

}  // namespace

// ---- the shipped scenarios ----

TEST(Loader, PaperScenarioHasTheValuesWrittenInIt) {
  const Scenario s = load_scenario_file(kPaper);
  EXPECT_EQ(s.name, "paper");
  EXPECT_EQ(s.source_file, kPaper);
  EXPECT_EQ(s.seed, 1u);
  EXPECT_EQ(s.robot.length, 0.8);
  EXPECT_EQ(s.robot.width, 0.4);
  EXPECT_EQ(s.robot.v_ref, 1.8);
  EXPECT_DOUBLE_EQ(s.robot.max_steer, 35.0 * kPi / 180.0);   // 0.61087 rad
  EXPECT_DOUBLE_EQ(s.robot.max_steer_rate, 115.0 * kPi / 180.0);
  EXPECT_EQ(s.robot.start, (Pose{{0.0, 0.0}, 0.0}));
  EXPECT_EQ(s.robot.goal, (Vec2{36.0, 0.0}));
  EXPECT_EQ(s.sensor.range, 12.0);
  EXPECT_DOUBLE_EQ(s.sensor.fov, 2.0 * kPi / 3.0);  // 120°
  ASSERT_EQ(s.reference_path.size(), 2u);
  EXPECT_EQ(s.reference_path[1], (Vec2{36.0, 0.0}));
  EXPECT_EQ(s.sim.physics_rate, 100.0);
  EXPECT_EQ(s.sim.control_rate, 10.0);
  EXPECT_EQ(s.sim.time_limit, 40.0);
  EXPECT_FALSE(s.sim.stop_on_collision);
  ASSERT_EQ(s.obstacles.size(), 14u);
  EXPECT_EQ(s.obstacles[2].name, "Obs3");
  EXPECT_EQ(s.obstacles[2].box.c, (Vec2{15.5, 1.65}));
  EXPECT_EQ(s.obstacles[2].box.size, (Vec2{1.5, 1.5}));  // from default_obstacle_size
  EXPECT_FALSE(s.obstacles[2].motion.has_value());
  ASSERT_TRUE(s.obstacles[3].motion.has_value());
  EXPECT_EQ(s.obstacles[3].name, "Obs4");
  EXPECT_EQ(s.obstacles[3].motion->velocity, -0.8);
  EXPECT_EQ(s.obstacles[3].motion->trigger_distance, 2.0);
  EXPECT_EQ(s.obstacles[3].motion->travel, 3.3);
  // The obstacle remembers where its entry is: "  - name: Obs4" is a block map whose first key
  // starts at column 5.
  EXPECT_EQ(s.obstacles[3].where.file, kPaper);
  EXPECT_GT(s.obstacles[3].where.line, 0);
  EXPECT_EQ(s.obstacles[3].where.column, 5);
  EXPECT_EQ(s.obstacles[3].where.key_path, "obstacles[3]");
  EXPECT_TRUE(s.planner_params.empty());
}

TEST(Loader, CorridorScenarioLoadsWithDefaults) {
  const Scenario s = load_scenario_file(kCorridor);
  EXPECT_EQ(s.name, "corridor");
  EXPECT_EQ(s.obstacles.size(), 2u);
  EXPECT_EQ(s.robot.wheelbase, RobotSpec{}.wheelbase);
  // No reference_path: start → goal.
  ASSERT_EQ(s.reference_path.size(), 2u);
  EXPECT_EQ(s.reference_path[0], (Vec2{0.0, 0.0}));
  EXPECT_EQ(s.reference_path[1], (Vec2{20.0, 0.0}));
  EXPECT_EQ(s.sim.time_limit, 20.0);
}

TEST(Loader, MinimalScenarioTakesEveryDefault) {
  const Scenario s = load_scenario_text(kMinimal, "inline.yaml");
  const RobotSpec d;
  EXPECT_EQ(s.robot.length, d.length);
  EXPECT_EQ(s.robot.max_steer, d.max_steer);
  EXPECT_EQ(s.sensor.fov, SensorSpec{}.fov);
  EXPECT_EQ(s.sim.physics_rate, SimSpec{}.physics_rate);
  EXPECT_EQ(s.default_obstacle_size, (Vec2{1.5, 1.5}));
  EXPECT_EQ(s.seed, 1u);
  EXPECT_TRUE(s.obstacles.empty());
}

TEST(Loader, AnglesAreDegreesInTheFileAndRadiansInTheModel) {
  const Scenario s = load_scenario_text(
      "name: a\nrobot:\n  start: {x: 0, y: 0, theta_deg: 90}\n  goal: {x: 10, y: 0}\n"
      "  max_steer_deg: 30\nsensor: {fov_deg: 180}\n"
      "obstacles: [{name: b, center: [5, 5], yaw_deg: -45}]\n",
      "inline.yaml");
  EXPECT_DOUBLE_EQ(s.robot.start.theta, kPi / 2.0);
  EXPECT_DOUBLE_EQ(s.robot.max_steer, kPi / 6.0);
  EXPECT_DOUBLE_EQ(s.sensor.fov, kPi);
  EXPECT_DOUBLE_EQ(s.obstacles[0].box.yaw, -kPi / 4.0);
}

TEST(Loader, PlannerOverridesKeepTypeAndLocation) {
  const std::string text = kMinimal +
                           "planners:\n"                      // 5
                           "  cmpc:\n"                        // 6
                           "    horizon: 24\n"                // 7
                           "    weights: [1.8, 5, 3.5]\n"     // 8
                           "    use_tbb: true\n"              // 9
                           "    fallback: conservative\n"     // 10
                           "    tag: \"12\"\n"                // 11
                           "  \"*\":\n"                       // 12
                           "    v_obs_max: 1.0\n";            // 13
  const Scenario s = load_scenario_text(text, "inline.yaml");
  ASSERT_EQ(s.planner_params.size(), 2u);
  const auto& cmpc = s.planner_params.at("cmpc");
  ASSERT_EQ(cmpc.size(), 5u);
  EXPECT_EQ(cmpc[0].key, "horizon");
  EXPECT_EQ(cmpc[0].value, ParamValue(24.0));
  EXPECT_EQ(cmpc[0].where.file, "inline.yaml");
  EXPECT_EQ(cmpc[0].where.line, 7);
  EXPECT_EQ(cmpc[0].where.column, 14);  // "    horizon: 24": the value starts at column 14
  EXPECT_EQ(cmpc[0].where.key_path, "planners.cmpc.horizon");
  EXPECT_EQ(cmpc[1].value, ParamValue(std::vector<double>{1.8, 5.0, 3.5}));
  EXPECT_EQ(cmpc[2].value, ParamValue(1.0));  // bool → 1.0
  EXPECT_EQ(cmpc[3].value, ParamValue(std::string("conservative")));
  EXPECT_EQ(cmpc[4].value, ParamValue(std::string("12")));  // quoted: a string
  const auto& all = s.planner_params.at("*");
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0].where.line, 13);
  EXPECT_EQ(all[0].where.key_path, "planners.*.v_obs_max");
}

// ---- round trip ----

TEST(Loader, PaperScenarioRoundTripsThroughYaml) {
  const Scenario s = load_scenario_file(kPaper);
  const std::string yaml = scenario_to_yaml(s);
  const Scenario back = load_scenario_text(yaml, "roundtrip.yaml");
  expect_same(s, back);
  // And writing again gives the same text (a fixed point).
  EXPECT_EQ(scenario_to_yaml(back), yaml);
}

TEST(Loader, EveryFieldRoundTrips) {
  const std::string text =
      "name: \"odd \\\"quoted\\\" name\"\n"
      "seed: 18446744073709551615\n"
      "robot:\n"
      "  length: 1.1\n  width: 0.55\n  wheelbase: 0.7\n  max_steer_deg: 33.3\n"
      "  max_steer_rate_deg: 97.5\n  max_speed: 3.1\n  min_speed: -0.5\n  max_accel: 1.3\n"
      "  max_decel: 2.7\n  v_ref: 1.25\n  goal_tolerance: 0.35\n"
      "  start: {x: -1.5, y: 0.25, theta_deg: 17.123}\n  goal: {x: 30, y: 4}\n"
      "sensor: {range: 9.5, fov_deg: 87.7}\n"
      "reference_path: [[-1.5, 0.25], [10, 0.1], [30, 4]]\n"
      "default_obstacle_size: [1.2, 0.9]\n"
      "obstacles:\n"
      "  - {name: A, center: [5, 3], yaw_deg: 12.5}\n"
      "  - {name: B, center: [12, -3], size: [2, 0.5], yaw_deg: -170.25,\n"
      "     motion: {trigger_distance: 0, velocity: 0.65, travel: 2.25}}\n"
      "sim: {physics_rate: 240, control_rate: 20, time_limit: 12.5, stop_on_collision: true}\n"
      "planners:\n"
      "  cmpc: {horizon: 24, weights: [0.1, 0.2], mode: fast, on: false, empty_list: []}\n"
      "  '*': {x: 1e-7}\n"
      "  tracker: {}\n";
  const Scenario s = load_scenario_text(text, "all.yaml");
  EXPECT_EQ(s.name, "odd \"quoted\" name");
  EXPECT_EQ(s.seed, std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(s.obstacles[0].box.size, (Vec2{1.2, 0.9}));
  const Scenario back = load_scenario_text(scenario_to_yaml(s), "all-again.yaml");
  expect_same(s, back);
}

TEST(Loader, GeneratedScenarioWithArbitraryRadiansRoundTrips) {
  Scenario s;
  s.name = "generated";
  s.robot.start = {{0.0, 0.0}, 0.123456789};
  s.robot.goal = {20.0, 1.0};
  s.robot.max_steer = 0.6;  // the default, not a whole number of degrees
  s.reference_path = {{0.0, 0.0}, {20.0, 1.0}};
  ObstacleSpec o;
  o.name = "g1";
  o.box = {{8.0, 3.0}, {1.5, 1.5}, 1.0};
  s.obstacles.push_back(o);
  validate_scenario(s);
  const Scenario back = load_scenario_text(scenario_to_yaml(s), "generated.yaml");
  // Degrees are written with enough digits that radians come back within one rounding.
  EXPECT_NEAR(back.robot.start.theta, s.robot.start.theta, 1e-15);
  EXPECT_NEAR(back.robot.max_steer, 0.6, 1e-15);
  EXPECT_NEAR(back.obstacles[0].box.yaw, 1.0, 1e-15);
  EXPECT_EQ(back.obstacles[0].box.c, (Vec2{8.0, 3.0}));
}

// ---- messages: file, line, column, key path, value ----

TEST(LoaderErrors, WrongTypeNamesFileLineColumnKeyAndValue) {
  // "  length: abc": the value starts at column 11 of line 3.
  EXPECT_EQ(error_of("name: a\nrobot:\n  length: abc\n  start: {x: 0, y: 0}\n  goal: {x: 10, y: 0}\n"),
            "inline.yaml:3:11: key 'robot.length': expected a number, got abc");
}

TEST(LoaderErrors, MisspelledKeySuggestsTheKnownOne) {
  const std::string m = error_of("name: a\nrobot:\n  wheelbse: 0.5\n  start: {x: 0, y: 0}\n  goal: {x: 10, y: 0}\n");
  EXPECT_EQ(m.rfind("inline.yaml:3:3: key 'robot.wheelbse': unknown key 'wheelbse' (did you mean 'wheelbase'?)", 0), 0u)
      << m;
}

TEST(LoaderErrors, RangeErrorQuotesTheValueAsWritten) {
  const std::string m = error_of(kMinimal + "sim: {time_limit: 7200.0}\n");
  EXPECT_EQ(m, "inline.yaml:5:19: key 'sim.time_limit': must be in (0, 3600] s, got 7200.0");
}

TEST(LoaderErrors, DegreesAreReportedInDegrees) {
  const std::string m = error_of(kMinimal + "sensor: {fov_deg: -10}\n");
  EXPECT_EQ(m, "inline.yaml:5:19: key 'sensor.fov_deg': must be in (0, 360] deg, got -10");
}

TEST(LoaderErrors, MissingRequiredKeyNamesTheMap) {
  const std::string m = error_of("name: a\nrobot:\n  length: 0.8\n  start: {x: 0, y: 0}\n");
  EXPECT_EQ(m, "inline.yaml:3:3: key 'robot.goal': missing required key 'goal' in 'robot'");
}

TEST(LoaderErrors, SyntaxErrorHasLineAndColumn) {
  const std::string m = error_of("name: a\nrobot: {start: [1, 2}\n");
  EXPECT_NE(m.find("inline.yaml:2:"), std::string::npos) << m;
  EXPECT_NE(m.find("YAML syntax error"), std::string::npos) << m;
}

TEST(LoaderErrors, TabIndentationIsRejectedAtTheTab) {
  EXPECT_EQ(error_of("name: a\nrobot:\n\tlength: 0.8\n").rfind("inline.yaml:3:1: tab character", 0), 0u);
}

TEST(LoaderErrors, EmptyTextIsRejected) {
  EXPECT_NE(error_of("").find("inline.yaml: file is empty"), std::string::npos);
  EXPECT_NE(error_of("   \n# just a comment\n").find("file is empty"), std::string::npos);
}

TEST(LoaderErrors, ControlRateMustDivideThePhysicsRate) {
  // 100 / 25 = 4 and 100 / 100 = 1 are fine; 100 / 40 = 2.5 is not.
  EXPECT_NO_THROW(load_scenario_text(kMinimal + "sim: {physics_rate: 100, control_rate: 25}\n", "a.yaml"));
  EXPECT_NO_THROW(load_scenario_text(kMinimal + "sim: {physics_rate: 100, control_rate: 100}\n", "a.yaml"));
  const std::string m = error_of(kMinimal + "sim: {physics_rate: 100, control_rate: 40}\n");
  EXPECT_NE(m.find("inline.yaml:5:40: key 'sim.control_rate'"), std::string::npos) << m;
  EXPECT_NE(m.find("ratio 2.5"), std::string::npos) << m;
}

TEST(LoaderErrors, StartFootprintFollowsTheHeading) {
  // A 0.5 m block centred 0.6 m left of the start spans y 0.35 .. 0.85. Facing +x the car spans
  // y ±0.2 (free); facing +y it spans y ±0.4 and touches the block.
  const std::string block = "obstacles: [{name: B, center: [0, 0.6], size: [0.5, 0.5]}]\n";
  EXPECT_NO_THROW(load_scenario_text(
      "name: a\nrobot:\n  start: {x: 0, y: 0, theta_deg: 0}\n  goal: {x: 10, y: 0}\n" + block, "a.yaml"));
  const std::string m =
      error_of("name: a\nrobot:\n  start: {x: 0, y: 0, theta_deg: 90}\n  goal: {x: 10, y: 0}\n" + block);
  EXPECT_NE(m.find("inline.yaml:3:10: key 'robot.start'"), std::string::npos) << m;
  EXPECT_NE(m.find("overlaps obstacle 'B' (obstacles[0], line 5)"), std::string::npos) << m;
}

TEST(LoaderErrors, DuplicateObstacleNamesPointAtTheSecond) {
  const std::string m = error_of(kMinimal +
                                 "obstacles:\n"                            // 5
                                 "  - {name: Obs1, center: [5, 3]}\n"      // 6
                                 "  - {name: Obs1, center: [7, 3]}\n");    // 7
  EXPECT_EQ(m, "inline.yaml:7:12: key 'obstacles[1].name': duplicate obstacle name 'Obs1' "
               "(first used by obstacles[0], line 6)");
}

TEST(LoaderErrors, ValidateScenarioChecksGeneratedScenarios) {
  Scenario s;
  s.name = "gen";
  s.source_file = "";
  s.robot.start = {{0.0, 0.0}, 0.0};
  s.robot.goal = {10.0, 0.0};
  s.reference_path = {{0.0, 0.0}, {10.0, 0.0}};
  EXPECT_NO_THROW(validate_scenario(s));
  s.sim.control_rate = 0.0;
  try {
    validate_scenario(s);
    FAIL() << "accepted a control rate of 0";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "<input>: key 'sim.control_rate': must be in (0, 100] Hz (at most physics_rate), got 0");
  }
  s.sim.control_rate = 10.0;
  s.robot.length = std::nan("");
  EXPECT_THROW(validate_scenario(s), InputError);
}
