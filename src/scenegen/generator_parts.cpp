#include "generator_parts.hpp"

#include <algorithm>

#include "occnav/scenario/loader.hpp"
#include "occnav/scenegen/generator.hpp"

namespace occnav::generator_parts {

double parse_number(const std::string& key, const std::string& text, const std::string& where) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end == nullptr || *end != '\0' || !std::isfinite(v))
    throw InputError(where + ": generator parameter '" + key + "': '" + text + "' is not a finite number");
  return v;
}

bool set_number_field(const std::string& key, const std::string& text, std::initializer_list<NumberField> fields,
                      const std::string& where) {
  for (const NumberField& f : fields)
    if (key == f.name) {
      const double v = parse_number(key, text, where);
      check_range(key, v, f.lo, f.hi, where);
      *f.value = v;
      return true;
    }
  return false;
}

void check_range(const std::string& key, double v, double lo, double hi, const std::string& where) {
  if (!(v >= lo && v <= hi))
    throw InputError(where + ": generator parameter '" + key + "': value " + fmt(v) + " out of range [" +
                     fmt(lo) + ", " + fmt(hi) + "]");
}

int parse_count(const std::string& key, const std::string& text, int lo, int hi, const std::string& where) {
  const double v = parse_number(key, text, where);
  check_range(key, v, lo, hi, where);
  if (v != std::floor(v)) throw InputError(where + ": generator parameter '" + key + "': '" + text + "' is not an integer");
  return static_cast<int>(v);
}

bool parse_bool(const std::string& key, const std::string& text, const std::string& where) {
  if (text == "true" || text == "1") return true;
  if (text == "false" || text == "0") return false;
  throw InputError(where + ": generator parameter '" + key + "': '" + text + "' is not true or false");
}

void PlacementBudget::spend(std::size_t n) {
  left_ -= static_cast<long long>(n);
  if (left_ < 0)
    throw InputError("generator: the parameters ask for more than " + std::to_string(kDefaultTests) +
                     " placement tests for one scene (a field this large and dense); lower the density or the size");
}

bool clear_of(const OrientedBox& box, const std::vector<ObstacleSpec>& others, double gap, PlacementBudget& budget) {
  budget.spend(others.size());
  return clear_of(box, others, gap);
}

bool clear_of(const OrientedBox& box, const std::vector<ObstacleSpec>& others, double gap) {
  // Bounding circles first: boxes whose circles are `gap` apart are clear without the exact test.
  const double r = 0.5 * norm(box.size);
  return std::all_of(others.begin(), others.end(), [&](const ObstacleSpec& o) {
    const double reach = r + 0.5 * norm(o.box.size) + gap;
    const Vec2 d = o.box.c - box.c;
    if (d.x * d.x + d.y * d.y > reach * reach) return true;
    return box_distance(box, o.box) >= gap;
  });
}

ObstacleSpec make_block(const std::string& name, Vec2 c, double edge) {
  ObstacleSpec o;
  o.name = name;
  o.box = OrientedBox{c, {edge, edge}, 0.0};
  o.where.file = "<generated>";
  return o;
}

OrientedBox swept_box(const ObstacleSpec& m) {
  const double dir = m.motion->velocity > 0.0 ? 1.0 : -1.0;
  const double y_stop = m.box.c.y + dir * m.motion->travel;
  return OrientedBox{{m.box.c.x, 0.5 * (m.box.c.y + y_stop)}, {m.box.size.x, m.box.size.y + m.motion->travel}, 0.0};
}

void assign_obstacles(Scenario& s, std::vector<ObstacleSpec> statics, std::vector<ObstacleSpec> movers) {
  auto by_x = [](const ObstacleSpec& a, const ObstacleSpec& b) {
    return a.box.c.x != b.box.c.x ? a.box.c.x < b.box.c.x : a.box.c.y < b.box.c.y;
  };
  std::stable_sort(statics.begin(), statics.end(), by_x);
  std::stable_sort(movers.begin(), movers.end(), by_x);
  s.obstacles.clear();
  int blocks = 0;
  for (auto& o : statics) {
    if (o.name.empty()) o.name = "block-" + std::to_string(++blocks);
    s.obstacles.push_back(std::move(o));
  }
  for (std::size_t i = 0; i < movers.size(); ++i) {
    if (movers[i].name.empty()) movers[i].name = "mover-" + std::to_string(i + 1);
    s.obstacles.push_back(std::move(movers[i]));
  }
  for (std::size_t i = 0; i < s.obstacles.size(); ++i)
    s.obstacles[i].where.key_path = "obstacles[" + std::to_string(i) + "]";
}

bool scene_is_acceptable(const Scenario& s, double x0, double x1, double y0, double y1) {
  if (!passage_exists(s, x0, x1, y0, y1)) return false;
  for (std::size_t i = 0; i < s.obstacles.size(); ++i)
    if (s.obstacles[i].motion && !occluded_from(s, s.robot.start, static_cast<int>(i))) return false;
  try {
    validate_scenario(s);
  } catch (const InputError&) {
    return false;
  }
  return true;
}

Scenario route_scene(const std::string& family, std::uint64_t seed, Vec2 start, Vec2 goal, double block,
                     double time_limit, double length) {
  Scenario s;
  s.name = family + "-" + std::to_string(seed);
  s.robot.start = Pose{start, 0.0};
  s.robot.goal = goal;
  s.reference_path = {s.robot.start.p, s.robot.goal};
  s.default_obstacle_size = {block, block};
  s.sim.time_limit = time_limit > 0.0 ? time_limit : std::ceil(2.5 * length / s.robot.v_ref + 10.0);
  s.seed = seed;
  return s;
}

Scenario place_with_retries(Scenario s, int attempts, const std::function<bool(Rng&, Scenario&)>& place,
                            const std::string& hint) {
  for (int attempt = 0; attempt < attempts; ++attempt) {
    Rng rng(derive_seed(s.seed, static_cast<std::uint64_t>(attempt)));
    if (place(rng, s)) return s;
  }
  const std::string family = s.name.substr(0, s.name.rfind('-'));
  throw InputError("generator: no valid " + family + " scene for seed " + std::to_string(s.seed) + " after " +
                   std::to_string(attempts) + " attempts (" + hint + ")");
}

}  // namespace occnav::generator_parts
