// Format 2 loading: every shape, motion, trigger and goal form is read into the model; writing
// and reading back gives the same scene; the shipped examples load; errors name line and key.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "occnav/core/error.hpp"
#include "occnav/scenario/loader.hpp"
#include "occnav/scenario/shape.hpp"

namespace occnav {
namespace {

std::string examples(const std::string& name) { return std::string(OCCNAV_SOURCE_DIR) + "/scenarios/format2-examples/" + name; }

TEST(Format2Loader, ShippedExamplesLoadWithEveryKind) {
  const Scenario s = load_scenario_file(examples("shapes-and-motions.yaml"));
  EXPECT_EQ(s.format, 2);
  EXPECT_EQ(s.sensor.visibility, VisibilityRule::kBoundary);
  int shapes[4] = {0, 0, 0, 0};
  int lateral = 0, velocity = 0, trajectory = 0;
  int triggers[5] = {0, 0, 0, 0, 0};
  int shared = 0;
  for (const ObstacleSpec& o : s.obstacles) {
    ++shapes[static_cast<int>(o.shape.kind)];
    if (o.motion) ++lateral;
    if (o.path) ++(o.path->kind == PathMotion::Kind::kVelocity ? velocity : trajectory);
    if (o.trigger) ++triggers[static_cast<int>(o.trigger->kind)];
    if (o.shared_trigger >= 0) ++shared;
  }
  for (int k = 0; k < 4; ++k) EXPECT_GT(shapes[k], 0) << "shape kind " << k;
  EXPECT_GT(lateral, 0);
  EXPECT_GT(velocity, 0);
  EXPECT_GT(trajectory, 0);
  EXPECT_EQ(shared, 2);
  ASSERT_EQ(s.triggers.size(), 1u);
  EXPECT_EQ(s.triggers[0].trigger.kind, TriggerSpec::Kind::kRegion);
  for (int k = 0; k < 4; ++k) EXPECT_GT(triggers[k], 0) << "trigger kind " << k;  // distance, point, time, visible
  ASSERT_TRUE(s.robot.goal_region.has_value());
  EXPECT_FALSE(s.robot.goal_region->is_polygon);
  EXPECT_DOUBLE_EQ(s.robot.goal.x, 34.0);  // the box's centre
  EXPECT_NEAR(s.robot.goal_region->heading_tolerance, 30.0 * kPi / 180.0, 1e-15);
  ASSERT_TRUE(s.expect.collision.has_value());
  EXPECT_FALSE(*s.expect.collision);
  EXPECT_FALSE(s.expect.success.has_value());

  const Scenario p = load_scenario_file(examples("parking.yaml"));
  ASSERT_TRUE(p.robot.goal_region.has_value());
  EXPECT_TRUE(p.robot.goal_region->is_polygon);
  EXPECT_DOUBLE_EQ(p.robot.goal.x, 18.0);  // vertex mean of the bay
  EXPECT_DOUBLE_EQ(p.robot.goal.y, 4.0);
}

TEST(Format2Loader, WriteAndReadBackGivesTheSameScene) {
  for (const char* name : {"shapes-and-motions.yaml", "parking.yaml"}) {
    const Scenario s = load_scenario_file(examples(name));
    const std::string y = scenario_to_yaml(s);
    const Scenario back = load_scenario_text(y, "back.yaml");
    EXPECT_EQ(scenario_to_yaml(back), y) << name;
    ASSERT_EQ(back.obstacles.size(), s.obstacles.size());
    for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
      EXPECT_EQ(back.obstacles[i].box.c, s.obstacles[i].box.c) << s.obstacles[i].name;
      EXPECT_EQ(back.obstacles[i].box.yaw, s.obstacles[i].box.yaw) << s.obstacles[i].name;
      EXPECT_EQ(back.obstacles[i].shape.points, s.obstacles[i].shape.points) << s.obstacles[i].name;
    }
  }
}

TEST(Format2Loader, PolygonGivenClockwiseIsStoredCounterClockwise) {
  const Scenario s = load_scenario_text(
      "format: 2\nname: t\nrobot: {start: {x: 0, y: 0}, goal: {x: 10, y: 0}}\nobstacles:\n"
      "  - name: p\n    center: [5, 3]\n    shape: {kind: polygon, vertices: [[0, 0], [0, 1], [2, 1], [2, 0]]}\n",
      "t.yaml");
  const auto& v = s.obstacles[0].shape.points;
  EXPECT_GT(polygon_signed_area(v), 0.0);
  EXPECT_DOUBLE_EQ(polygon_signed_area(v), 2.0);
  // Bounding box: 2 x 1 centred 1, 0.5 from the origin (5, 3).
  EXPECT_EQ(s.obstacles[0].box.size, (Vec2{2.0, 1.0}));
}

TEST(Format2Loader, FormatOneStaysFormatOne) {
  const Scenario s = load_scenario_file(std::string(OCCNAV_SOURCE_DIR) + "/scenarios/paper.yaml");
  EXPECT_EQ(s.format, 1);
  const std::string y = scenario_to_yaml(s);
  EXPECT_EQ(y.find("format:"), std::string::npos);  // written as format 1, as before
  for (const ObstacleSpec& o : s.obstacles) {
    EXPECT_EQ(o.shape.kind, ShapeSpec::Kind::kBox);
    EXPECT_FALSE(o.path.has_value());
    EXPECT_FALSE(o.trigger.has_value());
  }
  // `format: 1` written explicitly loads the same scene.
  const Scenario again = load_scenario_text("format: 1\n" + y, "f1.yaml");
  EXPECT_EQ(scenario_to_yaml(again), y);
}

TEST(Format2Loader, ErrorNamesLineColumnKeyAndValue) {
  try {
    load_scenario_text(
        "format: 2\nname: t\nrobot: {start: {x: 0, y: 0}, goal: {x: 10, y: 0}}\nobstacles:\n"
        "  - name: m\n    center: [5, 3]\n    motion: {kind: trajectory, times: [0, 1, 1], points: [[5, 3], [6, 3], [7, 3]]}\n",
        "t.yaml");
    FAIL() << "accepted times that do not increase";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("t.yaml:7:"), std::string::npos) << m;
    EXPECT_NE(m.find("obstacles[0].motion.times"), std::string::npos) << m;
    EXPECT_NE(m.find("increase"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace occnav
