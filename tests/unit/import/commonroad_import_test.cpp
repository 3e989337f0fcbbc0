// `import_commonroad_*` against values read by hand from the CommonRoad files in
// tests/data/commonroad/ (each expectation names the element of the XML it comes from), plus
// error reporting and a run of every planner on an imported scene.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

#include "occnav/episode/episode.hpp"
#include "occnav/import/commonroad.hpp"
#include "occnav/planners/registry.hpp"
#include "occnav/scenario/loader.hpp"
#include "occnav/scenario/shape.hpp"

namespace occnav {
namespace {

std::string data(const std::string& name) { return std::string(OCCNAV_TEST_DATA) + "/commonroad/" + name; }

const ObstacleSpec& find(const Scenario& s, const std::string& name) {
  for (const ObstacleSpec& o : s.obstacles)
    if (o.name == name) return o;
  ADD_FAILURE() << "no obstacle " << name;
  static ObstacleSpec none;
  return none;
}

bool any_contains(const std::vector<std::string>& lines, const std::string& text) {
  return std::any_of(lines.begin(), lines.end(), [&](const std::string& l) { return l.find(text) != std::string::npos; });
}

TEST(CommonRoadImport, Tutorial12CountsShapesPositionsTimes) {
  const CommonRoadImport imp = import_commonroad_file(data("ZAM_Tutorial-1_2_T-1.xml"), {});
  const Scenario& s = imp.scenario;
  EXPECT_EQ(s.format, 2);
  // Three <lanelet> elements (ids 1, 2, 3) side by side; only lanelet 1's rightBound (y = -1.75)
  // and lanelet 3's leftBound (y = 8.75) have no neighbour, so they are the two walls, 1 m thick
  // and just outside the road (axes at y = -2.25 and 9.25).
  EXPECT_EQ(imp.lanelets, 3);
  EXPECT_EQ(imp.walls, 2);
  const ObstacleSpec& right = find(s, "lanelet-1-right");
  ASSERT_EQ(right.shape.kind, ShapeSpec::Kind::kWall);
  ASSERT_EQ(right.shape.points.size(), 2u);  // 200 collinear points simplified to the two ends
  EXPECT_DOUBLE_EQ(right.shape.points[0].x, 0.0);
  EXPECT_DOUBLE_EQ(right.shape.points[0].y, -2.25);
  EXPECT_DOUBLE_EQ(right.shape.thickness, 1.0);
  EXPECT_DOUBLE_EQ(right.shape.points[1].x, 199.0);
  EXPECT_DOUBLE_EQ(find(s, "lanelet-3-left").shape.points[0].y, 9.25);
  // <staticObstacle id="43">: rectangle 4.5 x 2.0 at initialState position (30, 3.5), orientation 0.02.
  EXPECT_EQ(imp.static_obstacles, 1);
  const ObstacleSpec& parked = find(s, "static-43");
  EXPECT_EQ(parked.shape.kind, ShapeSpec::Kind::kBox);
  EXPECT_DOUBLE_EQ(parked.box.c.x, 30.0);
  EXPECT_DOUBLE_EQ(parked.box.c.y, 3.5);
  EXPECT_DOUBLE_EQ(parked.box.size.x, 4.5);
  EXPECT_DOUBLE_EQ(parked.box.size.y, 2.0);
  EXPECT_DOUBLE_EQ(parked.box.yaw, 0.02);
  // <dynamicObstacle id="44">: rectangle 4.3 x 1.8, initial (50, 0), 40 trajectory states at time
  // steps 1..40 of timeStepSize 0.1, each 2.2 m further along x (state 1: 52.2, state 40: 138).
  EXPECT_EQ(imp.movers, 2);
  const ObstacleSpec& car = find(s, "dynamic-44");
  ASSERT_TRUE(car.path.has_value());
  const PathMotion& m = *car.path;
  ASSERT_EQ(m.times.size(), 41u);
  EXPECT_DOUBLE_EQ(m.times[0], 0.0);
  EXPECT_DOUBLE_EQ(m.times[1], 0.1);
  EXPECT_DOUBLE_EQ(m.times[3], 0.3);
  EXPECT_DOUBLE_EQ(m.times[40], 4.0);
  EXPECT_DOUBLE_EQ(m.points[0].x, 50.0);
  EXPECT_DOUBLE_EQ(m.points[1].x, 52.2);
  EXPECT_DOUBLE_EQ(m.points[40].x, 138.0);
  EXPECT_DOUBLE_EQ(m.headings[0], 0.02);
  EXPECT_DOUBLE_EQ(car.box.size.x, 4.3);
  EXPECT_DOUBLE_EQ(car.box.size.y, 1.8);
  ASSERT_TRUE(car.trigger.has_value());
  EXPECT_EQ(car.trigger->kind, TriggerSpec::Kind::kTime);
  EXPECT_DOUBLE_EQ(car.trigger->time, 0.0);
  // <dynamicObstacle id="42">: initial (2.25, 3.5); state 1 at (4.5499419, 3.4939953), orientation -0.010443472.
  const PathMotion& m42 = *find(s, "dynamic-42").path;
  EXPECT_DOUBLE_EQ(m42.points[0].x, 2.25);
  EXPECT_DOUBLE_EQ(m42.points[1].x, 4.5499419);
  EXPECT_DOUBLE_EQ(m42.points[1].y, 3.4939953);
  EXPECT_DOUBLE_EQ(m42.headings[1], -0.010443472);
  // <planningProblem id="100">: initial (15, 0), orientation 0, velocity 22 (the start speed and v_ref).
  EXPECT_DOUBLE_EQ(s.robot.start.p.x, 15.0);
  EXPECT_DOUBLE_EQ(s.robot.start.p.y, 0.0);
  EXPECT_DOUBLE_EQ(s.robot.v_ref, 22.0);
  EXPECT_DOUBLE_EQ(s.robot.start_speed, 22.0);
  EXPECT_FALSE(any_contains(imp.unmapped, "initialState velocity"));
  // Goal: lanelet 1 (x 0..199, y -1.75..1.75) contains the start, so its centre (99.5, 0).
  EXPECT_FALSE(s.robot.goal_region.has_value());
  EXPECT_DOUBLE_EQ(s.robot.goal.x, 99.5);
  EXPECT_DOUBLE_EQ(s.robot.goal.y, 0.0);
  EXPECT_TRUE(any_contains(imp.unmapped, "time interval [3.5, 4] s"));  // <time> 35..40 steps
  EXPECT_TRUE(any_contains(imp.unmapped, "<location>"));
  // Hidden at start: dynamic-42 at (2.25, 3.5) is behind the car (bearing ~165 deg, outside the
  // ±60 deg field of view); dynamic-44 at (50, 0) is dead ahead at 35 m < 50 m with a clear ray.
  ASSERT_EQ(imp.hidden_at_start.size(), 1u);
  EXPECT_EQ(imp.hidden_at_start[0], "dynamic-42");
}

TEST(CommonRoadImport, Tutorial11HasOneMoverAndTwoWalls) {
  const CommonRoadImport imp = import_commonroad_file(data("ZAM_Tutorial-1_1_T-1.xml"), {});
  EXPECT_EQ(imp.lanelets, 3);
  EXPECT_EQ(imp.walls, 2);
  EXPECT_EQ(imp.static_obstacles, 0);
  EXPECT_EQ(imp.movers, 1);  // <dynamicObstacle id="42">
}

TEST(CommonRoadImport, LoadingBayPolygonsAndPlanningProblems) {
  const CommonRoadImport imp = import_commonroad_file(data("ZAM_Loading_Bay-1_1_T.xml"), {});
  EXPECT_EQ(imp.static_obstacles, 67);  // 67 <staticObstacle>, each a <polygon>
  EXPECT_EQ(imp.movers, 0);
  // <staticObstacle id="3">: polygon (45.109613, 1152.5618), (44.667613, 1161.3168),
  // (82.92843, 1163.6211), (83.369325, 1154.8509) and the first point again (closed).
  const ObstacleSpec& o = find(imp.scenario, "static-3");
  ASSERT_EQ(o.shape.kind, ShapeSpec::Kind::kPolygon);
  std::vector<ShapePiece> pieces;
  shape_pieces(o, obstacle_origin(o), pieces);
  ASSERT_EQ(pieces.size(), 1u);
  ASSERT_EQ(pieces[0].polygon.size(), 4u);
  const Vec2 expected[4] = {{45.109613, 1152.5618}, {44.667613, 1161.3168}, {82.92843, 1163.6211}, {83.369325, 1154.8509}};
  for (const Vec2& e : expected) {
    const bool found = std::any_of(pieces[0].polygon.begin(), pieces[0].polygon.end(),
                                   [&](Vec2 v) { return distance(v, e) < 1e-9; });
    EXPECT_TRUE(found) << e.x << ", " << e.y;
  }
  // 12 <planningProblem>: the first (id 100) is imported, the other 11 are reported.
  EXPECT_TRUE(any_contains(imp.unmapped, "planningProblem 101, 102"));
  // Goal of 100: rectangle 13 x 0.15 centred (56.47255489905365, 1151.0955018596724); of 101:
  // centred (57.13317384268157, 1139.6784945391119) (both start at (29.40547, 1117.2415)).
  ASSERT_TRUE(imp.scenario.robot.goal_region.has_value());
  EXPECT_DOUBLE_EQ(imp.scenario.robot.goal_region->box.c.y, 1151.0955018596724);
  EXPECT_DOUBLE_EQ(imp.scenario.robot.goal_region->box.size.x, 13.0);
  EXPECT_DOUBLE_EQ(imp.scenario.robot.start.p.x, 29.40547);
  CommonRoadOptions pp101;
  pp101.planning_problem = "101";
  const CommonRoadImport second = import_commonroad_file(data("ZAM_Loading_Bay-1_1_T.xml"), pp101);
  EXPECT_DOUBLE_EQ(second.scenario.robot.goal.x, 57.13317384268157);
  EXPECT_DOUBLE_EQ(second.scenario.robot.goal.y, 1139.6784945391119);
}

TEST(CommonRoadImport, Version2018bObstaclesWithRoles) {
  // DEU_A9-3_1_T-1: commonRoadVersion 2018b, 32 <lanelet>, 9 <obstacle> with <role>dynamic</role>
  // whose positions are uncertain (rectangles), reduced to their centres.
  const CommonRoadImport imp = import_commonroad_file(data("DEU_A9-3_1_T-1.xml"), {});
  EXPECT_EQ(imp.lanelets, 32);
  EXPECT_EQ(imp.movers, 9);
  EXPECT_EQ(imp.static_obstacles, 0);
  EXPECT_GT(imp.walls, 0);
  // <obstacle id="3536">: initialState position rectangle centre (351.6643758281, -5866.331045464546).
  const ObstacleSpec& o = find(imp.scenario, "dynamic-3536");
  EXPECT_DOUBLE_EQ(o.path->points[0].x, 351.6643758281);
  EXPECT_DOUBLE_EQ(o.path->points[0].y, -5866.331045464546);
  EXPECT_DOUBLE_EQ(o.path->times[1], 0.2);  // timeStepSize 0.2
  EXPECT_TRUE(any_contains(imp.notes, "dynamic-3536: 31 uncertain position(s)"));
  EXPECT_TRUE(any_contains(imp.unmapped, "goal: no position"));
}

TEST(CommonRoadImport, UrbanIntersectionReportsSignsLightsAndIntersection) {
  const CommonRoadImport imp = import_commonroad_file(data("USA_Peach-4_8_T-1.xml"), {});
  EXPECT_EQ(imp.lanelets, 79);
  EXPECT_EQ(imp.movers, 9);
  EXPECT_TRUE(any_contains(imp.unmapped, "<trafficSign> x79"));
  EXPECT_TRUE(any_contains(imp.unmapped, "<trafficLight> x4"));
  EXPECT_TRUE(any_contains(imp.unmapped, "<intersection> x1"));
}

TEST(CommonRoadImport, ReaderTestFilesCircleOccupancySetAndNoPlanningProblem) {
  // test_reading_obstacles.xml has no planningProblem: it needs --start and --goal.
  EXPECT_THROW(import_commonroad_file(data("test_reading_obstacles.xml"), {}), InputError);
  CommonRoadOptions o;
  o.start = Pose{{20.0, 20.0}, 0.0};
  o.goal = Vec2{40.0, 20.0};
  const CommonRoadImport imp = import_commonroad_file(data("test_reading_obstacles.xml"), o);
  // <staticObstacle id="3">: circle radius 2.0 at (0, 0).
  const ObstacleSpec& c = find(imp.scenario, "static-3");
  EXPECT_EQ(c.shape.kind, ShapeSpec::Kind::kCircle);
  EXPECT_DOUBLE_EQ(c.shape.radius, 2.0);
  // <dynamicObstacle id="1"> has an occupancySet, not a trajectory: static, and reported.
  EXPECT_FALSE(find(imp.scenario, "dynamic-1").is_mover());
  EXPECT_TRUE(any_contains(imp.unmapped, "dynamic-1: an occupancySet"));
  // <dynamicObstacle id="2">: one state at time step 1, position (0, 1).
  const PathMotion& m = *find(imp.scenario, "dynamic-2").path;
  ASSERT_EQ(m.points.size(), 2u);
  EXPECT_DOUBLE_EQ(m.points[1].y, 1.0);
  EXPECT_DOUBLE_EQ(m.times[1], 0.1);
  // test_reading_planning_problem.xml: two goalStates, the second reported.
  const CommonRoadImport pp = import_commonroad_file(data("test_reading_planning_problem.xml"), {});
  EXPECT_TRUE(any_contains(pp.unmapped, "1 further goalState"));
}

TEST(CommonRoadImport, ScaleMultipliesLengthsNotTimes) {
  CommonRoadOptions o;
  o.scale = 0.1;
  const CommonRoadImport imp = import_commonroad_file(data("ZAM_Tutorial-1_2_T-1.xml"), o);
  const ObstacleSpec& car = find(imp.scenario, "dynamic-44");
  EXPECT_NEAR(car.path->points[40].x, 13.8, 1e-12);
  EXPECT_DOUBLE_EQ(car.path->times[40], 4.0);
  EXPECT_NEAR(car.box.size.x, 0.43, 1e-12);
  EXPECT_NEAR(imp.scenario.robot.v_ref, 2.2, 1e-12);
}

// The planning problem's <initialState><velocity><exact> of each shipped file, as read from the XML.
TEST(CommonRoadImport, InitialVelocityIsTheStartSpeed) {
  struct Case {
    const char* file;
    const char* planning_problem;
    double velocity;
  };
  const Case cases[] = {{"ZAM_Tutorial-1_1_T-1.xml", "100", 22.0},  {"ZAM_Tutorial-1_2_T-1.xml", "100", 22.0},
                        {"ZAM_Loading_Bay-1_1_T.xml", "100", 1.5},  {"ZAM_Loading_Bay-1_1_T.xml", "111", 1.5},
                        {"DEU_A9-3_1_T-1.xml", "1", 28.2656},       {"USA_Peach-4_8_T-1.xml", "603", 0.012192},
                        {"test_reading_planning_problem.xml", "1000", 0.1}};
  for (const Case& c : cases) {
    CommonRoadOptions o;
    o.planning_problem = c.planning_problem;
    const CommonRoadImport imp = import_commonroad_file(data(c.file), o);
    const RobotSpec& r = imp.scenario.robot;
    EXPECT_DOUBLE_EQ(r.start_speed, c.velocity) << c.file;
    // At least 1 m/s it is the reference speed too; below, v_ref is occnav's 1.8 m/s. max_speed is
    // max(1.25 v_ref, v_ref + 1), so none of these is clamped.
    EXPECT_DOUBLE_EQ(r.v_ref, c.velocity >= 1.0 ? c.velocity : 1.8) << c.file;
    EXPECT_LE(r.start_speed, r.max_speed) << c.file;
    EXPECT_FALSE(any_contains(imp.unmapped, "initialState velocity")) << c.file;
  }
  // --scale multiplies speeds like lengths (times are unchanged): 22 m/s at scale 0.1 is 2.2 m/s.
  CommonRoadOptions tenth;
  tenth.scale = 0.1;
  EXPECT_NEAR(import_commonroad_file(data("ZAM_Tutorial-1_2_T-1.xml"), tenth).scenario.robot.start_speed, 2.2, 1e-12);
}

// A planning problem at the origin heading along x with the given <velocity> content, the goal a
// circle of radius 1 at (30, 0).
std::string planning_problem_with_velocity(const std::string& velocity) {
  return "<commonRoad timeStepSize=\"0.1\" commonRoadVersion=\"2020a\">\n"
         "  <planningProblem id=\"1\">\n    <initialState>\n"
         "      <position><point><x>0</x><y>0</y></point></position>\n"
         "      <orientation><exact>0</exact></orientation>\n"
         "      <velocity>" + velocity + "</velocity>\n"
         "    </initialState>\n"
         "    <goalState><position><circle><radius>1</radius><center><x>30</x><y>0</y></center></circle></position></goalState>\n"
         "  </planningProblem>\n</commonRoad>\n";
}

TEST(CommonRoadImport, InitialVelocityOutsideTheSpeedRangeIsClampedAndReported) {
  // -3 m/s (reversing): below 1 m/s, so v_ref = 1.8 and max_speed = max(1.25 * 1.8, 1.8 + 1) = 2.8;
  // min_speed is 0, so the car starts at 0.
  const CommonRoadImport back = import_commonroad_text(planning_problem_with_velocity("<exact>-3</exact>"), "v.xml", {});
  EXPECT_DOUBLE_EQ(back.scenario.robot.max_speed, 2.8);
  EXPECT_DOUBLE_EQ(back.scenario.robot.start_speed, 0.0);
  EXPECT_TRUE(any_contains(back.unmapped, "initialState velocity -3 m/s: outside the robot's speeds [0, 2.8] m/s, the car starts at 0 m/s"));
  // 0.9 m/s at scale 5 is 4.5 m/s, below the 5 m/s (1 m/s x scale) rest threshold: v_ref stays 1.8,
  // max_speed 2.8, and 4.5 is clamped to 2.8.
  CommonRoadOptions five;
  five.scale = 5.0;
  const CommonRoadImport fast = import_commonroad_text(planning_problem_with_velocity("<exact>0.9</exact>"), "v.xml", five);
  EXPECT_DOUBLE_EQ(fast.scenario.robot.v_ref, 1.8);
  EXPECT_DOUBLE_EQ(fast.scenario.robot.start_speed, 2.8);
  EXPECT_TRUE(any_contains(fast.unmapped, "initialState velocity 4.5 m/s: outside the robot's speeds [0, 2.8] m/s"));
  // 120 m/s is above the 100 m/s any scenario speed limit may be: v_ref and max_speed are 100, and
  // the car starts at 100 m/s; both reported.
  const CommonRoadImport racer = import_commonroad_text(planning_problem_with_velocity("<exact>120</exact>"), "v.xml", {});
  EXPECT_DOUBLE_EQ(racer.scenario.robot.max_speed, 100.0);
  EXPECT_DOUBLE_EQ(racer.scenario.robot.v_ref, 100.0);
  EXPECT_DOUBLE_EQ(racer.scenario.robot.start_speed, 100.0);
  EXPECT_TRUE(any_contains(racer.unmapped, "velocity 120 m/s: above the 100 m/s a scenario allows, v_ref and max_speed are 100 m/s"));
  EXPECT_TRUE(any_contains(racer.unmapped, "velocity 120 m/s: outside the robot's speeds [0, 100] m/s, the car starts at 100 m/s"));
  // An interval [1, 3] is its middle, 2 m/s (noted), within [0, max(2.5, 3)].
  const CommonRoadImport mid = import_commonroad_text(
      planning_problem_with_velocity("<intervalStart>1</intervalStart><intervalEnd>3</intervalEnd>"), "v.xml", {});
  EXPECT_DOUBLE_EQ(mid.scenario.robot.start_speed, 2.0);
  EXPECT_DOUBLE_EQ(mid.scenario.robot.max_speed, 3.0);
  EXPECT_TRUE(any_contains(mid.notes, "velocity interval is reduced to its middle, 2 m/s"));
  EXPECT_FALSE(any_contains(mid.unmapped, "initialState velocity"));
}

TEST(CommonRoadImport, YamlLoadsBackToTheSameScene) {
  const CommonRoadImport imp = import_commonroad_file(data("ZAM_Tutorial-1_2_T-1.xml"), {});
  const std::string yaml = commonroad_import_yaml(imp, "ZAM_Tutorial-1_2_T-1.xml");
  EXPECT_NE(yaml.find("# hidden at start: dynamic-42"), std::string::npos);
  EXPECT_NE(yaml.find("# unmapped:"), std::string::npos);
  // The start speed is written as format 2 `start.speed` and read back.
  EXPECT_NE(yaml.find(", speed: 22}"), std::string::npos);
  const Scenario back = load_scenario_text(yaml, "t.yaml");
  EXPECT_DOUBLE_EQ(back.robot.start_speed, 22.0);
  ASSERT_EQ(back.obstacles.size(), imp.scenario.obstacles.size());
  EXPECT_EQ(scenario_to_yaml(back), scenario_to_yaml(imp.scenario));
}

TEST(CommonRoadImport, BadXmlNamesFileLineAndColumn) {
  const std::string xml = "<?xml version=\"1.0\"?>\n<commonRoad timeStepSize=\"0.1\">\n  <lanelet id=\"1\">\n"
                          "    <leftBound>\n  </lanelet>\n</commonRoad>\n";
  try {
    import_commonroad_text(xml, "bad.xml", {});
    FAIL() << "accepted broken XML";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad.xml:5:"), std::string::npos) << m;  // the mismatched </lanelet>
    EXPECT_NE(m.find("XML error"), std::string::npos) << m;
  }
}

TEST(CommonRoadImport, MissingElementNamesItsPlace) {
  const std::string xml =
      "<commonRoad timeStepSize=\"0.1\">\n"
      "  <staticObstacle id=\"7\">\n    <shape>\n      <rectangle>\n        <length>4</length>\n      </rectangle>\n"
      "    </shape>\n  </staticObstacle>\n"
      "  <planningProblem id=\"1\"><initialState><position><point><x>0</x><y>0</y></point></position></initialState>"
      "<goalState><position><circle><radius>1</radius><center><x>30</x><y>0</y></center></circle></position></goalState>"
      "</planningProblem>\n</commonRoad>\n";
  try {
    import_commonroad_text(xml, "bad.xml", {});
    FAIL() << "accepted a rectangle without a width";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad.xml:4:"), std::string::npos) << m;  // the <rectangle> line
    EXPECT_NE(m.find("<width>"), std::string::npos) << m;
    EXPECT_NE(m.find("staticObstacle[id=7]"), std::string::npos) << m;
  }
}

TEST(CommonRoadImport, EveryPlannerRunsOnAnImportedScene) {
  // The outcome may be anything; every planner must finish its episode without an error.
  const CommonRoadImport imp = import_commonroad_file(data("ZAM_Tutorial-1_1_T-1.xml"), {});
  for (const PlannerInfo& info : planner_registry()) {
    EpisodeOptions eo;
    eo.planner = info.name;
    const EpisodeResult r = run_episode(imp.scenario, eo);
    EXPECT_EQ(r.status, "ok") << info.name;
    EXPECT_GT(r.record.trace.size(), 10u) << info.name;
    // The car rolls in at the planning problem's initial velocity, 22 m/s.
    ASSERT_FALSE(r.record.trace.empty());
    EXPECT_DOUBLE_EQ(r.record.trace.front().v, 22.0) << info.name;
  }
}

}  // namespace
}  // namespace occnav
