#include "occnav/sweep/suite.hpp"

#include <algorithm>
#include <filesystem>
#include <set>

#include "occnav/planners/registry.hpp"
#include "occnav/scenario/loader.hpp"
#include "occnav/scenario/yaml_reader.hpp"
#include "occnav/sweep/hash.hpp"

namespace occnav {

namespace {

namespace fs = std::filesystem;

// A parameter value as KEY=VALUE text: scalars as written, lists in flow form "[a, b]".
std::string value_text(const YamlValue& v) {
  if (v.is_sequence()) {
    std::string s = "[";
    for (const auto& e : v.elements(0, 100000)) s += (s.size() > 1 ? ", " : "") + value_text(e);
    return s + "]";
  }
  if (v.is_map()) v.fail("expected a number, a string or a list, got a map");
  if (v.is_null()) v.fail("expected a value, got null");
  return v.as_string(4096, false);
}

std::vector<std::uint64_t> read_seeds(const YamlValue& v) {
  std::vector<std::uint64_t> seeds;
  if (v.is_sequence()) {
    const auto elems = v.elements(1, kMaxSuiteSeeds);
    for (const auto& e : elems) seeds.push_back(e.as_uint64());
  } else if (v.is_map()) {
    v.check_keys({"from", "to"});
    const YamlValue from_v = v.require("from"), to_v = v.require("to");
    const std::uint64_t from = from_v.as_uint64(), to = to_v.as_uint64();
    if (to < from) to_v.fail("seed range ends (" + to_v.text() + ") before it starts (" + from_v.text() + ")");
    if (to - from >= kMaxSuiteSeeds)
      to_v.fail("seed range of " + std::to_string(to - from + 1) + " seeds exceeds the limit of " +
                std::to_string(kMaxSuiteSeeds));
    for (std::uint64_t s = from;; ++s) {
      seeds.push_back(s);
      if (s == to) break;
    }
  } else {
    seeds.push_back(v.as_uint64());
  }
  std::set<std::uint64_t> unique(seeds.begin(), seeds.end());
  if (unique.size() != seeds.size()) v.fail("seeds repeat a value");
  return seeds;
}

ScenarioSource read_source(const YamlValue& v, const fs::path& base) {
  ScenarioSource src;
  src.where = v.where();
  if (v.is_scalar()) {  // a bare path
    src.kind = ScenarioSource::Kind::kFile;
    const fs::path p = v.as_string();
    src.file = (p.is_absolute() ? p : base / p).lexically_normal().string();
    return src;
  }
  v.expect_map();
  v.check_keys({"file", "generate"});
  if (auto f = v.find("file")) {
    if (v.find("generate")) v.fail("a scenario entry has either 'file' or 'generate', not both");
    src.kind = ScenarioSource::Kind::kFile;
    const fs::path p = f->as_string();
    src.file = (p.is_absolute() ? p : base / p).lexically_normal().string();
    src.where = f->where();
    return src;
  }
  const YamlValue g = v.require("generate");
  g.expect_map();
  g.check_keys({"family", "count", "first_seed", "seeds", "params"});
  src.kind = ScenarioSource::Kind::kGenerated;
  src.where = g.where();
  if (auto fam = g.find("family")) src.generator = SceneFamily::named(fam->as_string(64), fam->where().describe());
  if (auto s = g.find("seeds")) {
    if (g.find("count") || g.find("first_seed")) s->fail("give either 'seeds' or 'count'/'first_seed', not both");
    s->expect_map();
    s->check_keys({"from", "to"});
    const std::uint64_t from = s->require("from").as_uint64(), to = s->require("to").as_uint64();
    if (to < from) s->require("to").fail("seed range ends before it starts");
    if (to - from >= kMaxGeneratedScenes)
      s->fail("generates " + std::to_string(to - from + 1) + " scenes; the limit is " +
              std::to_string(kMaxGeneratedScenes));
    src.first_seed = from;
    src.count = to - from + 1;
  } else {
    src.count = static_cast<std::uint64_t>(g.require("count").as_int(1, static_cast<std::int64_t>(kMaxGeneratedScenes)));
    if (auto fs_v = g.find("first_seed")) src.first_seed = fs_v->as_uint64();
    if (src.first_seed > UINT64_MAX - src.count) g.fail("seed range overflows");
  }
  if (auto params = g.find("params")) {
    params->expect_map();
    for (const auto& [key, val] : params->entries()) src.generator.set(key, value_text(val), val.where().describe());
    src.generator.validate(params->where().describe());
  }
  return src;
}

}  // namespace

Suite load_suite_text(const std::string& yaml_text, const std::string& file_name) {
  const YamlDocument doc = parse_yaml_text(yaml_text, file_name);
  const YamlValue root = doc.root();
  root.expect_map();
  root.check_keys({"name", "description", "planners", "scenarios", "seeds", "grid", "planner_params",
                   "wall_clock_limit"});
  Suite suite;
  suite.file = file_name;
  {
    // The name becomes a folder and a file name (sweeps/<name>/<name>.db): letters, digits, '.',
    // '_' and '-', not starting with '.', so it can never climb out of --out or hide.
    const YamlValue name_v = root.require("name");
    suite.name = name_v.as_string(128);
    const bool safe = !suite.name.empty() && suite.name.front() != '.' && suite.name.front() != '-' &&
                      suite.name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789._-") ==
                          std::string::npos;
    if (!safe)
      name_v.fail("suite name '" + suite.name +
                  "' must be letters, digits, '.', '_' and '-' only, not starting with '.' or '-' (it names the "
                  "results folder and database)");
  }
  const fs::path base = fs::path(file_name).parent_path();

  // Planners: names checked against the registry when expanded (so a suite can be read before
  // every planner exists, and `reproduce` can say which are missing).
  const YamlValue planners = root.require("planners");
  for (const auto& p : planners.elements(1, kMaxSuitePlanners)) {
    const std::string name = p.as_string(64);
    if (std::find(suite.planners.begin(), suite.planners.end(), name) != suite.planners.end())
      p.fail("planner '" + name + "' is listed twice");
    suite.planners.push_back(name);
  }

  const YamlValue scenarios = root.require("scenarios");
  for (const auto& e : scenarios.elements(1, kMaxSuiteScenarioFiles)) suite.scenarios.push_back(read_source(e, base));

  if (auto s = root.find("seeds")) suite.seeds = read_seeds(*s);

  if (auto g = root.find("grid")) {
    g->expect_map();
    const auto entries = g->entries();
    if (entries.size() > kMaxGridKeys)
      g->fail("grid has " + std::to_string(entries.size()) + " keys; the limit is " + std::to_string(kMaxGridKeys));
    for (const auto& [key, val] : entries) {
      GridAxis axis;
      axis.where = val.where();
      if (key.rfind("planner.", 0) != 0 || key.size() <= 8)
        val.fail("grid key '" + key + "' must name a planner parameter as planner.KEY");
      axis.key = key.substr(8);
      if (!val.is_sequence()) val.fail("grid values must be a list, got " + val.kind_name() + " " + val.text());
      for (const auto& x : val.elements(1, kMaxGridValues)) {
        axis.values.push_back(value_text(x));
        axis.value_where.push_back(x.where());
      }
      std::set<std::string> unique(axis.values.begin(), axis.values.end());
      if (unique.size() != axis.values.size()) val.fail("grid values repeat");
      suite.grid.push_back(axis);
    }
  }

  if (auto pp = root.find("planner_params")) {
    pp->expect_map();
    for (const auto& [planner, params] : pp->entries()) {
      params.expect_map();
      // Each entry names one of the suite's planners (or "*"), and each key a parameter that
      // planner declares ("*": one of the suite's registered planners declares it). A misspelt
      // name or key would otherwise be skipped without a word.
      std::vector<ParamSet> declared;
      if (planner == "*") {
        for (const auto& name : suite.planners)
          if (const PlannerInfo* info = lookup_planner(name)) declared.emplace_back(info->declare());
      } else {
        if (std::find(suite.planners.begin(), suite.planners.end(), planner) == suite.planners.end()) {
          std::string listed;
          for (const auto& n : suite.planners) listed += (listed.empty() ? "" : ", ") + n;
          params.fail("planner_params names planner '" + planner + "', which is not one of the suite's planners (" +
                      listed + ") nor \"*\"");
        }
        if (const PlannerInfo* info = lookup_planner(planner)) declared.emplace_back(info->declare());
      }
      std::vector<SuiteParam> kv;
      for (const auto& [key, val] : params.entries()) {
        const std::string& name = key;  // a structured binding cannot be captured before C++20 in clang 14
        const bool known = declared.empty() || std::any_of(declared.begin(), declared.end(),
                                                           [&](const ParamSet& d) { return d.has(name); });
        if (!known)
          val.fail("planner_params." + planner + ": '" + key + "' is not a parameter of " +
                   (planner == "*" ? std::string("any of the suite's planners") : "planner '" + planner + "'") +
                   " (see `occnav planners`)");
        for (const auto& axis : suite.grid)
          if (axis.key == key) val.fail("parameter '" + key + "' is both fixed here and a grid key");
        kv.push_back({key, value_text(val), val.where()});
      }
      suite.planner_params.emplace_back(planner, kv);
    }
  }

  if (auto w = root.find("wall_clock_limit")) suite.wall_clock_limit_s = w->as_double(NumberRange::non_negative(86400.0, "s"));
  return suite;
}

Suite load_suite_file(const std::string& path) { return load_suite_text(read_input_file(path), path); }

std::string scenario_content_hash(const Scenario& s) { return hash_hex(content_hash(scenario_to_yaml(s))); }

std::string case_canonical_text(const SweepCase& c) {
  std::string t = "occnav-case/1\nscenario=" + c.scenario_hash + "\nplanner=" + c.planner +
                  "\nseed=" + std::to_string(c.seed) + "\n";
  for (const auto& [k, v] : c.params.values()) t += "param." + k + "=" + to_text(v) + "\n";
  return t;
}

std::string suite_hash(const std::vector<SweepCase>& cases) {
  std::string t = "occnav-suite/1\n";
  for (const auto& c : cases) t += c.id + "\n";
  return hash_hex(content_hash(t));
}

std::vector<SweepCase> expand_suite(const Suite& suite) { return expand_suite(suite, {}); }

SuiteCases::SuiteCases(const Suite& suite) : suite_(suite) {
  // Count first (in floating point too, so an absurd product fails before anything is loaded).
  double n_scen = 0.0, n_grid = 1.0;
  for (const auto& s : suite.scenarios) n_scen += s.kind == ScenarioSource::Kind::kFile ? 1.0 : double(s.count);
  for (const auto& a : suite.grid) n_grid *= double(a.values.size());
  const double total = n_scen * double(suite.planners.size()) * n_grid * double(suite.seeds.size());
  if (total > double(kMaxLazySuiteCases))
    throw InputError(suite.file + ": suite '" + suite.name + "' expands to " + format_number(total) +
                     " cases; the limit is " + format_number(double(kMaxLazySuiteCases)));
  for (const auto& name : suite.planners) {
    try {
      find_planner(name);
    } catch (const InputError& e) {
      throw InputError(suite.file + ": key 'planners': " + e.what());
    }
  }
  for (const auto& src : suite.scenarios) {
    source_first_.push_back(scenes_);
    if (src.kind == ScenarioSource::Kind::kFile) {
      // A bad scenario file is reported at the suite line that names it, then in its own words.
      std::shared_ptr<Scenario> s;
      try {
        s = std::make_shared<Scenario>(load_scenario_file(src.file));
      } catch (const InputError& e) {
        throw InputError(src.where, std::string("scenario file: ") + e.what());
      }
      files_.push_back({s, scenario_content_hash(*s), s->name});
      scenes_ += 1;
    } else {
      files_.push_back({});
      scenes_ += src.count;
    }
  }
  std::uint64_t grid = 1;
  for (const auto& a : suite.grid) grid *= a.values.size();
  per_scene_ = suite.planners.size() * grid * suite.seeds.size();
  total_ = scenes_ * per_scene_;
}

SuiteCases::Scene SuiteCases::scene(std::uint64_t k) const {
  const std::size_t src =
      static_cast<std::size_t>(std::upper_bound(source_first_.begin(), source_first_.end(), k) - source_first_.begin()) - 1;
  const ScenarioSource& s = suite_.scenarios[src];
  if (s.kind == ScenarioSource::Kind::kFile) return files_[src];
  if (k == cached_k_) return cached_;
  Scenario g;
  try {
    g = s.generator.generate(s.first_seed + (k - source_first_[src]));
  } catch (const InputError& e) {
    throw InputError(s.where, e.what());
  }
  auto p = std::make_shared<Scenario>(std::move(g));
  cached_ = {p, scenario_content_hash(*p), s.generator.name()};
  cached_k_ = k;
  return cached_;
}

SweepCase SuiteCases::at(std::uint64_t index) const {
  if (index >= total_) throw InternalError("SuiteCases::at: case " + std::to_string(index) + " of " + std::to_string(total_));
  // index = ((scene · planners + planner) · grid points + point) · seeds + seed, the first grid
  // key the slowest digit of the point.
  std::uint64_t rest = index;
  const std::uint64_t seed_i = rest % suite_.seeds.size();
  rest /= suite_.seeds.size();
  std::vector<std::size_t> digit(suite_.grid.size());
  for (std::size_t a = suite_.grid.size(); a-- > 0;) {
    digit[a] = static_cast<std::size_t>(rest % suite_.grid[a].values.size());
    rest /= suite_.grid[a].values.size();
  }
  const std::size_t planner_i = static_cast<std::size_t>(rest % suite_.planners.size());
  const std::uint64_t scene_k = rest / suite_.planners.size();
  const Scene sc = scene(scene_k);
  const std::string& planner = suite_.planners[planner_i];

  SweepCase c;
  c.index = static_cast<std::size_t>(index);
  c.planner = planner;
  c.scenario = sc.scenario;
  c.scenario_hash = sc.hash;
  c.family = sc.family;
  c.seed = suite_.seeds[seed_i];
  c.wall_clock_limit_s = suite_.wall_clock_limit_s;
  // Layers: the scenario's overrides, the suite's fixed ones ("*" for the keys this planner has,
  // then its own), then the grid point.
  std::vector<ParamLayer> layers = scenario_param_layers(*sc.scenario, planner);
  const ParamSet defaults(find_planner(planner).declare());
  for (const std::string& who : {std::string("*"), planner})
    for (const auto& [name, kv] : suite_.planner_params) {
      if (name != who) continue;
      ParamLayer layer;
      layer.skip_unknown = who == "*";
      for (const SuiteParam& p : kv) {
        layer.entries.push_back({p.key, std::nullopt, p.text, p.where});
        if (!layer.skip_unknown || defaults.has(p.key)) c.overrides.emplace_back(p.key, p.text);  // recorded as text
      }
      layers.push_back(std::move(layer));
    }
  ParamLayer grid_layer;
  for (std::size_t a = 0; a < suite_.grid.size(); ++a) {
    const GridAxis& axis = suite_.grid[a];
    const std::string& text = axis.values[digit[a]];
    c.overrides.emplace_back(axis.key, text);
    c.grid_point.emplace_back(axis.key, text);
    grid_layer.entries.push_back({axis.key, std::nullopt, text,
                                  digit[a] < axis.value_where.size() ? axis.value_where[digit[a]] : axis.where});
  }
  layers.push_back(std::move(grid_layer));
  try {
    c.params = resolve_params(planner, layers);
  } catch (const InputError& e) {
    throw InputError(suite_.file + ": planner '" + planner + "' on scenario '" + sc.scenario->name + "': " + e.what());
  }
  c.id = hash_hex(content_hash(case_canonical_text(c)));
  return c;
}

std::vector<SweepCase> expand_suite(const Suite& suite, const std::function<bool(std::size_t, std::size_t)>& progress) {
  // Every case held in memory: limited to kMaxSuiteCases (SuiteCases computes any one of more).
  const SuiteCases lazy(suite);
  if (lazy.size() > kMaxSuiteCases)
    throw InputError(suite.file + ": suite '" + suite.name + "' expands to " + format_number(double(lazy.size())) +
                     " cases; the limit is " + std::to_string(kMaxSuiteCases));
  const std::size_t total = static_cast<std::size_t>(lazy.size());
  std::vector<SweepCase> cases;
  cases.reserve(total);
  std::set<std::string> ids;
  for (std::size_t k = 0; k < total; ++k) {
    SweepCase c = lazy.at(k);
    if (progress && cases.size() % 1000 == 999 && !progress(cases.size() + 1, total)) throw ExpansionStopped();
    if (!ids.insert(c.id).second)
      throw InputError(suite.file + ": two cases resolve to the same configuration (planner '" + c.planner +
                       "', scenario '" + c.scenario->name + "', seed " + std::to_string(c.seed) +
                       "); remove the duplicate scenario or grid value");
    cases.push_back(std::move(c));
  }
  return cases;
}

std::vector<std::string> drop_unregistered_planners(Suite& suite) {
  std::vector<std::string> removed, kept;
  for (const auto& p : suite.planners) {
    (lookup_planner(p) != nullptr ? kept : removed).push_back(p);
  }
  suite.planners = kept;
  return removed;
}

void limit_generated(Suite& suite, std::uint64_t count) {
  for (auto& s : suite.scenarios)
    if (s.kind == ScenarioSource::Kind::kGenerated) s.count = std::min(s.count, count);
}

std::shared_ptr<const Scenario> SuiteCases::scenario_at(std::uint64_t index) const {
  if (index >= total_) throw InternalError("SuiteCases::scenario_at: case " + std::to_string(index));
  return scene(index / per_scene_).scenario;
}

std::string SuiteCases::description_text() const {
  std::string t = "occnav-suite/2\n";
  for (std::size_t i = 0; i < suite_.scenarios.size(); ++i) {
    const ScenarioSource& s = suite_.scenarios[i];
    if (s.kind == ScenarioSource::Kind::kFile) t += "file=" + files_[i].hash + "\n";
    else  // the first scene's content stands for the family's parameters
      t += "generate=" + s.generator.name() + " first=" + scene(source_first_[i]).hash +
           " seeds=" + std::to_string(s.first_seed) + "+" + std::to_string(s.count) + "\n";
  }
  for (const auto& p : suite_.planners) {
    t += "planner=" + p + "\n";
    for (const auto& [k, v] : ParamSet(find_planner(p).declare()).values()) t += "default." + k + "=" + to_text(v) + "\n";
  }
  for (const auto s : suite_.seeds) t += "seed=" + std::to_string(s) + "\n";
  for (const auto& a : suite_.grid) {
    t += "grid=" + a.key + "\n";
    for (const auto& v : a.values) t += "value=" + v + "\n";
  }
  for (const auto& [planner, kv] : suite_.planner_params)
    for (const auto& p : kv) t += "fixed." + planner + "." + p.key + "=" + p.text + "\n";
  return t;
}

SuiteIdentity identify_suite(const SuiteCases& cases, const std::function<bool(std::uint64_t, std::uint64_t)>& progress) {
  const Suite& suite = cases.suite();
  const std::uint64_t total = cases.size();
  SuiteIdentity id;
  if (total <= kMaxResolvedSuiteCases) {
    // suite_hash() of every id in order, streamed; the ids seen (at most 100000 of 16 bytes)
    // catch two cases of one configuration.
    ContentHasher h;
    h.add("occnav-suite/1\n");
    std::set<std::string> ids;
    for (std::uint64_t k = 0; k < total; ++k) {
      const SweepCase c = cases.at(k);
      if (!ids.insert(c.id).second)
        throw InputError(suite.file + ": two cases resolve to the same configuration (planner '" + c.planner +
                         "', scenario '" + c.scenario->name + "', seed " + std::to_string(c.seed) +
                         "); remove the duplicate scenario or grid value");
      h.add(c.id);
      h.add("\n");
      ++id.resolved;
      if (progress && k % 1000 == 999 && !progress(k + 1, total)) throw ExpansionStopped();
    }
    id.hash = hash_hex(h.value());
    id.every_case_resolved = true;
    return id;
  }
  // Structural checks. Repeated scenes: the same file content twice, or generated sources of one
  // family and parameters with overlapping seeds.
  std::set<std::string> file_hashes;
  for (std::size_t i = 0; i < suite.scenarios.size(); ++i) {
    const ScenarioSource& s = suite.scenarios[i];
    const std::uint64_t per_scene = cases.cases_per_scene();
    const auto sc = cases.scenario_at(cases.first_scene_of(i) * per_scene);
    const std::string hash = scenario_content_hash(*sc);
    if (s.kind == ScenarioSource::Kind::kFile && !file_hashes.insert(hash).second)
      throw InputError(s.where, "scenario '" + sc->name + "' is listed twice (the same content); remove the duplicate");
    for (std::size_t j = 0; j < i; ++j) {
      const ScenarioSource& o = suite.scenarios[j];
      if (s.kind != ScenarioSource::Kind::kGenerated || o.kind != ScenarioSource::Kind::kGenerated) continue;
      const bool overlap = s.first_seed < o.first_seed + o.count && o.first_seed < s.first_seed + s.count;
      if (!overlap || s.generator.name() != o.generator.name()) continue;
      // Same family with overlapping seeds: the same scenes unless the parameters differ.
      const std::uint64_t seed = std::max(s.first_seed, o.first_seed);
      const auto a = cases.scenario_at((cases.first_scene_of(i) + (seed - s.first_seed)) * per_scene);
      const auto b = cases.scenario_at((cases.first_scene_of(j) + (seed - o.first_seed)) * per_scene);
      if (scenario_content_hash(*a) == scenario_content_hash(*b))
        throw InputError(s.where, "generates the scenes of an earlier entry again (family '" + s.generator.name() +
                                      "', seed " + std::to_string(seed) + "); remove the duplicate");
    }
  }
  // Grid values of one axis that a planner reads as the same value.
  for (const auto& planner : suite.planners) {
    const ParamSet declared(find_planner(planner).declare());
    for (const auto& axis : suite.grid) {
      if (!declared.has(axis.key)) continue;  // the resolution below reports it
      std::set<std::string> seen;
      for (std::size_t v = 0; v < axis.values.size(); ++v) {
        ParamSet p = declared;
        const SourceLocation& where = v < axis.value_where.size() ? axis.value_where[v] : axis.where;
        p.set_from_text(axis.key, axis.values[v], where);
        std::string text;
        for (const auto& [k, val] : p.values())
          if (k == axis.key) text = to_text(val);
        if (!seen.insert(text).second)
          throw InputError(where, "grid value '" + axis.values[v] + "' of planner." + axis.key +
                                      " is the same value as an earlier one for planner '" + planner + "'");
      }
    }
  }
  // One case per scene source and planner, and one per grid value (the other keys at their first
  // value): bad keys and values are found before anything runs.
  std::uint64_t grid_points = 1;
  for (const auto& a : suite.grid) grid_points *= a.values.size();
  const std::uint64_t n_seeds = suite.seeds.size(), n_planners = suite.planners.size();
  for (std::size_t i = 0; i < suite.scenarios.size(); ++i) {
    const std::uint64_t scene_no = cases.first_scene_of(i);
    for (std::uint64_t pl = 0; pl < n_planners; ++pl) {
      const std::uint64_t base = ((scene_no * n_planners + pl) * grid_points) * n_seeds;
      (void)cases.at(base);
      ++id.resolved;
      std::uint64_t stride = grid_points;
      for (const auto& a : suite.grid) {
        stride /= a.values.size();
        for (std::uint64_t v = 1; v < a.values.size(); ++v, ++id.resolved) (void)cases.at(base + v * stride * n_seeds);
      }
    }
  }
  id.hash = hash_hex(content_hash(cases.description_text()));
  return id;
}

}  // namespace occnav
