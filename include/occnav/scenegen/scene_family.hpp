// Generated scene families by name, as suites (`generate: {family: ...}`) and `occnav generate
// --family` name them:
//   corridor  an occluded, obstacle-dense corridor with blocks placed anywhere (generator.hpp)
//   crossing  the paper's kind of scene: occluder/mover pairs by a route with room to swing out
//             (crossing_generator.hpp)
//   robust    varied scenes of many kinds (bends, turns, gaps, parking, clutter, hairpins ...),
//             robots, sensors, rates and frames (robust_generator.hpp)
//   dense     the paper's obstacle-dense kind (Fig. 3): rows of blocks on both sides of a lane,
//             occluders jutting into it hiding movers that cross it (dense_generator.hpp)
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "occnav/scenario/scenario.hpp"
#include "occnav/scenegen/crossing_generator.hpp"
#include "occnav/scenegen/dense_generator.hpp"
#include "occnav/scenegen/generator.hpp"
#include "occnav/scenegen/robust_generator.hpp"

namespace occnav {

class SceneFamily {
 public:
  // The known family names, in a fixed order.
  static const std::vector<std::string>& names();
  // The family `name` with its default parameters; InputError naming `where` when unknown.
  static SceneFamily named(const std::string& name, const std::string& where = "--family");

  const std::string& name() const { return name_; }
  // One generator parameter of this family from text; InputError naming `where` on an unknown
  // key or a bad value.
  void set(const std::string& key, const std::string& text, const std::string& where = "--param");
  void validate(const std::string& where = "--param") const;
  // The scene for `seed`: a pure function of (family, parameters, seed).
  Scenario generate(std::uint64_t seed) const;

 private:
  std::string name_ = "corridor";
  CorridorParams corridor_;
  CrossingParams crossing_;
  RobustParams robust_;
  DenseParams dense_;
};

}  // namespace occnav
