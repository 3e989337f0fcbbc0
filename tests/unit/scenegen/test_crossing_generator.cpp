// The "crossing" family (the paper's kind of scene): its guarantees and its construction rules
// checked on many seeds against the geometry they promise, independently of how it places blocks.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "occnav/scenario/loader.hpp"
#include "occnav/scenegen/crossing_generator.hpp"
#include "occnav/scenegen/generator.hpp"
#include "occnav/scenegen/scene_family.hpp"

namespace occnav {
namespace {

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

TEST(CrossingGenerator, GuaranteesAndLayoutHoldOverManySeeds) {
  const CrossingParams p;  // 36 m route, two pairs, open 7.5 m opposite each occluder
  const double hb = 0.75;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Scenario s = generate_crossing(p, seed);
    EXPECT_DOUBLE_EQ(s.robot.goal.x - s.robot.start.p.x, 36.0);
    EXPECT_TRUE(passage_exists(s, -1.0, 37.0, -10.0, 10.0));
    EXPECT_NO_THROW(validate_scenario(s));
    EXPECT_NO_THROW(load_scenario_text(scenario_to_yaml(s), "generated.yaml"));
    std::vector<const ObstacleSpec*> occluders, movers, blocks;
    for (const auto& o : s.obstacles) {
      EXPECT_NEAR(o.box.size.x, 1.5, 1e-12);
      EXPECT_NEAR(o.box.size.y, 1.5, 1e-12);
      if (o.motion) movers.push_back(&o);
      else if (starts_with(o.name, "occluder-")) occluders.push_back(&o);
      else blocks.push_back(&o);
    }
    ASSERT_EQ(occluders.size(), 2u);
    ASSERT_EQ(movers.size(), 2u);
    for (std::size_t k = 0; k < 2; ++k) {
      const ObstacleSpec& occ = *occluders[k];
      const ObstacleSpec& mov = *movers[k];
      // Occluder's near edge 0.7–1.1 m from the route; the mover right behind it on the same side.
      EXPECT_GE(std::abs(occ.box.c.y) - hb, 0.7 - 1e-12);
      EXPECT_LE(std::abs(occ.box.c.y) - hb, 1.1 + 1e-12);
      EXPECT_DOUBLE_EQ(mov.box.c.y, occ.box.c.y);
      const double gap = mov.box.c.x - occ.box.c.x - 1.5;
      EXPECT_GE(gap, 0.6 - 1e-12);
      EXPECT_LE(gap, 1.2 + 1e-12);
      // Hidden from the start; crosses the route to the mirror position at 0.6–1.0 m/s, 2 m trigger.
      const int index = static_cast<int>(&mov - s.obstacles.data());
      EXPECT_TRUE(occluded_from(s, s.robot.start, index)) << mov.name;
      EXPECT_LT(mov.motion->velocity * mov.box.c.y, 0.0);
      EXPECT_GE(std::abs(mov.motion->velocity), 0.6);
      EXPECT_LE(std::abs(mov.motion->velocity), 1.0);
      EXPECT_DOUBLE_EQ(mov.motion->trigger_distance, 2.0);
      EXPECT_NEAR(mov.motion->travel, 2.0 * std::abs(mov.box.c.y), 1e-12);
      // The open window opposite the occluder: no block's box comes within 7.5 m of the route on
      // that side between 4 m before the occluder and 4 m past the mover.
      const double side = occ.box.c.y > 0 ? 1.0 : -1.0;
      for (const ObstacleSpec* b : blocks) {
        const bool overlaps_x = b->box.c.x + hb > occ.box.c.x - hb - 4.0 && b->box.c.x - hb < mov.box.c.x + hb + 4.0;
        if (overlaps_x && b->box.c.y * side < 0.0) {
          EXPECT_GE(std::abs(b->box.c.y) - hb, 7.5 - 1e-9) << b->name;
        }
      }
    }
    // Alternate sides, at least 9 m apart along the route.
    EXPECT_LT(occluders[0]->box.c.y * occluders[1]->box.c.y, 0.0);
    EXPECT_GE(occluders[1]->box.c.x - occluders[0]->box.c.x, 9.0 - 1e-9);
    // Every other block keeps 3.75 m from the route.
    for (const ObstacleSpec* b : blocks) EXPECT_GE(std::abs(b->box.c.y) - hb, 3.75 - 1e-9) << b->name;
    EXPECT_FALSE(blocks.empty());
  }
}

TEST(CrossingGenerator, DeterministicPerSeedAndFamilyDispatch) {
  const CrossingParams p;
  EXPECT_EQ(scenario_to_yaml(generate_crossing(p, 5)), scenario_to_yaml(generate_crossing(p, 5)));
  EXPECT_NE(scenario_to_yaml(generate_crossing(p, 5)), scenario_to_yaml(generate_crossing(p, 6)));
  const SceneFamily crossing = SceneFamily::named("crossing");
  const SceneFamily corridor = SceneFamily::named("corridor");
  EXPECT_EQ(scenario_to_yaml(crossing.generate(5)), scenario_to_yaml(generate_crossing(p, 5)));
  EXPECT_EQ(scenario_to_yaml(corridor.generate(5)), scenario_to_yaml(generate_corridor(CorridorParams{}, 5)));
  try {
    SceneFamily::named("corrdor", "suite.yaml:7:15");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("suite.yaml:7:15"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("'corrdor'"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("corridor, crossing"));
  }
}

TEST(CrossingGenerator, ManyPairsOnRandomSides) {
  CrossingParams p;
  p.length = 80;
  p.pairs = 5;
  p.alternate = false;
  p.spacing_min = 10;
  int same_side = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Scenario s = generate_crossing(p, seed);
    std::vector<double> ys, xs;
    for (std::size_t i = 0; i < s.obstacles.size(); ++i)
      if (s.obstacles[i].motion) {
        EXPECT_TRUE(occluded_from(s, s.robot.start, static_cast<int>(i)));
        ys.push_back(s.obstacles[i].box.c.y);
        xs.push_back(s.obstacles[i].box.c.x);
      }
    ASSERT_EQ(ys.size(), 5u);
    for (std::size_t k = 1; k < ys.size(); ++k) {
      EXPECT_GE(xs[k] - xs[k - 1], 10.0 - 1.2 - 1e-9);  // occluders ≥ 10 m apart, movers 0.6–1.2 m behind
      same_side += ys[k] * ys[k - 1] > 0 ? 1 : 0;
    }
  }
  EXPECT_GT(same_side, 0);  // with random sides, some neighbours share a side
}

TEST(CrossingGenerator, ParameterErrorsNameKeyAndValue) {
  CrossingParams p;
  try {
    p.set("pair", "3", "suite.yaml:4:9");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("suite.yaml:4:9"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("unknown generator parameter 'pair'"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("pairs"));
  }
  try {
    p.set("offset_max", "9", "suite.yaml:5:9");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("'offset_max': value 9 out of range"));
  }
  EXPECT_THROW(p.set("pairs", "2.5"), InputError);
  EXPECT_THROW(p.set("alternate", "maybe"), InputError);
  EXPECT_THROW(p.set("density", "inf"), InputError);
  CrossingParams q;
  q.pairs = 6;  // 6 pairs 9 m apart do not fit on 36 m
  EXPECT_THROW(q.validate(), InputError);
  EXPECT_THROW(generate_crossing(q, 1), InputError);
  CrossingParams r;
  r.offset_min = 1.0;
  r.offset_max = 0.8;
  EXPECT_THROW(r.validate(), InputError);
}

}  // namespace
}  // namespace occnav
