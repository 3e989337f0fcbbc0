// The generator's guarantees over many seeds: a passage exists at the start, every mover is
// hidden from the start pose, the scene validates, and the result is a pure function of the seed.
#include <gtest/gtest.h>

#include <cmath>
#include <gmock/gmock.h>

#include "occnav/scenario/loader.hpp"
#include "occnav/scenegen/generator.hpp"

namespace occnav {
namespace {

TEST(Generator, GuaranteesHoldOverManySeeds) {
  CorridorParams p;  // the defaults: 30 m × 8 m, density 0.12, two movers
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Scenario s = generate_corridor(p, seed);
    EXPECT_TRUE(passage_exists(s, 0.0, p.length, -0.5 * p.width, 0.5 * p.width));
    int movers = 0;
    for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
      const auto& o = s.obstacles[i];
      EXPECT_NEAR(o.box.size.x, 1.5, 1e-12);
      if (!o.motion) continue;
      ++movers;
      EXPECT_TRUE(occluded_from(s, s.robot.start, static_cast<int>(i))) << o.name;
      EXPECT_GE(std::abs(o.motion->velocity), 0.6);
      EXPECT_LE(std::abs(o.motion->velocity), 1.0);
      EXPECT_DOUBLE_EQ(o.motion->trigger_distance, 2.0);
      // It moves across the route (towards and past y = 0).
      EXPECT_LT(o.motion->velocity * o.box.c.y, 0.0);
      EXPECT_GT(o.motion->travel, std::abs(o.box.c.y));
    }
    EXPECT_EQ(movers, 2);
    EXPECT_NO_THROW(validate_scenario(s));
    // The written form reads back to a valid scenario.
    EXPECT_NO_THROW(load_scenario_text(scenario_to_yaml(s), "generated.yaml"));
  }
}

TEST(Generator, DenseAndManyMovers) {
  CorridorParams p;
  p.length = 40;
  p.width = 10;
  p.density = 0.2;
  p.movers = 4;
  for (std::uint64_t seed = 1; seed <= 15; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Scenario s = generate_corridor(p, seed);
    EXPECT_TRUE(passage_exists(s, 0.0, p.length, -5.0, 5.0));
    std::size_t movers = 0, statics = 0;
    for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
      if (s.obstacles[i].motion) {
        ++movers;
        EXPECT_TRUE(occluded_from(s, s.robot.start, static_cast<int>(i)));
      } else {
        ++statics;
      }
    }
    // Exactly the movers asked for, each with its own occluder among the static blocks.
    EXPECT_EQ(movers, 4u);
    EXPECT_GE(statics, movers);
    // Static blocks up to the density asked for (an upper bound: a block without room is left
    // out): the obstacle zone runs from start + start_clear to goal - goal_clear across the
    // width, 10 m x (distance - 5 m - 3 m); each block covers 1.5 m x 1.5 m.
    const double zone = p.width * (s.robot.goal.x - s.robot.start.p.x - p.start_clear - p.goal_clear);
    const double asked = p.density * zone / (p.block * p.block);
    EXPECT_LE(static_cast<double>(statics), std::round(asked));
    EXPECT_GE(static_cast<double>(statics), 0.75 * asked) << statics << " of " << asked;
  }
}

TEST(Generator, DeterministicPerSeed) {
  CorridorParams p;
  EXPECT_EQ(scenario_to_yaml(generate_corridor(p, 42)), scenario_to_yaml(generate_corridor(p, 42)));
  EXPECT_NE(scenario_to_yaml(generate_corridor(p, 42)), scenario_to_yaml(generate_corridor(p, 43)));
}

TEST(Generator, PassageCheckDetectsABlockedCorridor) {
  Scenario s;
  s.robot.start = Pose{{1.0, 0.0}, 0.0};
  s.robot.goal = {29.0, 0.0};
  EXPECT_TRUE(passage_exists(s, 0.0, 30.0, -4.0, 4.0));
  ObstacleSpec wall;
  wall.name = "wall";
  wall.box = OrientedBox{{15.0, 0.0}, {0.5, 8.0}, 0.0};
  s.obstacles.push_back(wall);
  EXPECT_FALSE(passage_exists(s, 0.0, 30.0, -4.0, 4.0));
  // A gap narrower than the robot (0.4 m wide) is no passage either; a wider one is.
  s.obstacles.back().box = OrientedBox{{15.0, 0.75}, {0.5, 6.5}, 0.0};  // leaves y ∈ [-4, -2.5]
  ObstacleSpec low = wall;
  low.name = "low";
  low.box = OrientedBox{{15.0, -3.4}, {0.5, 1.2}, 0.0};  // leaves y ∈ [-2.8, -2.5]: 0.3 m
  s.obstacles.push_back(low);
  EXPECT_FALSE(passage_exists(s, 0.0, 30.0, -4.0, 4.0));
  s.obstacles.back().box = OrientedBox{{15.0, -3.7}, {0.5, 0.6}, 0.0};   // leaves 0.9 m
  EXPECT_TRUE(passage_exists(s, 0.0, 30.0, -4.0, 4.0));
}

TEST(Generator, OcclusionGeometry) {
  Scenario s;
  ObstacleSpec a, b;
  a.name = "front";
  a.box = OrientedBox{{5.0, 0.0}, {1.5, 1.5}, 0.0};
  b.name = "behind";
  b.box = OrientedBox{{9.0, 0.0}, {1.5, 1.5}, 0.0};
  s.obstacles = {a, b};
  const Pose start{{0.0, 0.0}, 0.0};
  EXPECT_TRUE(occluded_from(s, start, 1));
  EXPECT_FALSE(occluded_from(s, start, 0));
  EXPECT_NEAR(segment_box_entry({0, 0}, {10, 0}, a.box), 0.425, 1e-12);
  EXPECT_LT(segment_box_entry({0, 3}, {10, 3}, a.box), 0.0);
}

TEST(Generator, ParameterErrorsNameKeyAndValue) {
  CorridorParams p;
  try {
    p.set("densty", "0.2", "suite.yaml:3:5");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("unknown generator parameter 'densty'"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("suite.yaml:3:5"));
  }
  EXPECT_THROW(p.set("length", "1e9"), InputError);
  EXPECT_THROW(p.set("movers", "1.5"), InputError);
  EXPECT_THROW(p.set("width", "nan"), InputError);
  p.set("speed_min", "2");
  p.set("speed_max", "1");
  EXPECT_THROW(p.validate(), InputError);
  // Too dense to place every mover: a clear error, not a hang.
  CorridorParams q;
  q.length = 16;
  q.width = 3;
  q.movers = 20;
  EXPECT_THROW(generate_corridor(q, 1), InputError);
}

}  // namespace
}  // namespace occnav
