#include "occnav/report/notable.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "occnav/episode/episode.hpp"
#include "occnav/episode/result_io.hpp"
#include "occnav/scenario/loader.hpp"
#include "occnav/sweep/sweep.hpp"
#include "occnav/report/table.hpp"

namespace occnav {

namespace fs = std::filesystem;

namespace {

// A row's scenario (null: the row is of no case of this suite).
using ScenarioOf = std::function<std::shared_ptr<const Scenario>(const EpisodeRow&)>;
// A row's case (nullopt: none).
using CaseOf = std::function<std::optional<SweepCase>(const EpisodeRow&)>;

std::vector<NotableEpisode> pick(const std::vector<EpisodeRow>& rows, const ScenarioOf& scenario_of,
                                 std::size_t per_kind) {
  std::vector<NotableEpisode> out;
  std::map<std::string, std::size_t> index;  // case id → position in out
  const auto add = [&](const EpisodeRow& r, const std::string& reason) {
    auto it = index.find(r.case_id);
    if (it == index.end()) {
      NotableEpisode n;
      n.case_id = r.case_id;
      n.planner = r.planner;
      n.group = group_key(r);
      n.family = r.family;
      n.seed = r.seed;
      it = index.emplace(r.case_id, out.size()).first;
      out.push_back(n);
    }
    out[it->second].reasons.push_back(reason);
  };
  std::map<std::pair<std::string, std::string>, std::size_t> counts;  // (group, kind) → picked
  std::map<std::string, const EpisodeRow*> worst;                      // group → largest peak_lat_acc
  for (const auto& r : rows) {
    const std::shared_ptr<const Scenario> scenario = scenario_of(r);
    if (!scenario) continue;
    const std::string g = group_key(r);
    const auto kind = [&](const std::string& k) {
      if (counts[{g, k}]++ < per_kind) add(r, k);
    };
    if (r.status != "ok") {
      kind("failed");
      continue;
    }
    if (r.metric("collision") > 0.5) kind("collision");
    const double duration = r.metric("duration");
    if (r.metric("success") < 0.5 && std::isfinite(duration) && duration < scenario->sim.time_limit - 1e-6)
      kind("stalled");
    if (r.metric("fallback_count") > 0.5) kind("fallbacks");
    const double acc = r.metric("peak_lat_acc");
    if (std::isfinite(acc) && (!worst[g] || acc > worst[g]->metric("peak_lat_acc"))) worst[g] = &r;
  }
  for (const auto& [g, r] : worst)
    if (r) add(*r, "worst peak_lat_acc");
  return out;
}

std::vector<NotableEpisode> record(const std::vector<NotableEpisode>& picked, const CaseOf& case_of,
                                   const std::vector<EpisodeRow>& rows, const std::string& out_dir,
                                   const EpisodeFunction& episode) {
  std::map<std::string, const EpisodeRow*> row_of;
  for (const auto& r : rows) row_of[r.case_id] = &r;
  std::vector<NotableEpisode> out;
  for (NotableEpisode n : picked) {
    const auto row = row_of.find(n.case_id);
    if (row == row_of.end()) continue;
    const std::optional<SweepCase> found = case_of(*row->second);
    if (!found) continue;
    const SweepCase& sc = *found;
    // The sweep's own episode options (sweep.cpp), with the steps recorded.
    EpisodeOptions eo;
    eo.planner = sc.planner;
    eo.overrides = sc.overrides;
    eo.params = sc.params;
    eo.seed = sc.seed;
    eo.wall_clock_limit_s = sc.wall_clock_limit_s;
    eo.record_steps = true;
    const EpisodeResult r = episode ? episode(*sc.scenario, eo) : run_episode(*sc.scenario, eo);
    const fs::path dir = fs::path(out_dir) / n.case_id;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw InputError("cannot create folder '" + dir.string() + "': " + ec.message());
    nlohmann::json result = result_to_json(r, *sc.scenario);
    result["scenario"]["file"] = "scenario.yaml";  // beside result.json (generated scenes have no file)
    write_file_atomic((dir / "scenario.yaml").string(), scenario_to_yaml(*sc.scenario));
    write_file_atomic((dir / "result.json").string(), result.dump(2) + "\n");
    write_file_atomic((dir / "trace.csv").string(), trace_to_csv(r.record));
    write_file_atomic((dir / "steps.json").string(), steps_to_json(r.record).dump() + "\n");
    // Same episode? Every stored metric but the measured times.
    n.metrics_match = false;
    if (const auto it = row_of.find(n.case_id); it != row_of.end()) {
      const EpisodeRow fresh = make_row(sc, r, 0.0, "");
      n.metrics_match = fresh.status == it->second->status;
      for (const auto& [key, value] : it->second->metrics) {
        if (is_timing_metric(key)) continue;
        const double v = fresh.metric(key);
        if (!(v == value || (!std::isfinite(v) && !std::isfinite(value)))) n.metrics_match = false;
      }
    }
    nlohmann::json note = {{"case_id", n.case_id}, {"planner", n.planner}, {"group", n.group}, {"family", n.family},
                           {"seed", n.seed},       {"reasons", n.reasons}, {"metrics_match", n.metrics_match}};
    write_file_atomic((dir / "notable.json").string(), note.dump(2) + "\n");
    n.dir = dir.string();
    out.push_back(std::move(n));
  }
  return out;
}

}  // namespace

std::vector<NotableEpisode> pick_notable(const std::vector<EpisodeRow>& rows, const std::vector<SweepCase>& cases,
                                         std::size_t per_kind) {
  std::map<std::string, const SweepCase*> by_id;
  for (const auto& c : cases) by_id[c.id] = &c;
  return pick(rows, [&](const EpisodeRow& r) -> std::shared_ptr<const Scenario> {
    const auto c = by_id.find(r.case_id);
    return c == by_id.end() ? nullptr : c->second->scenario;
  }, per_kind);
}

std::vector<NotableEpisode> record_notable(const std::vector<NotableEpisode>& picked, const std::vector<SweepCase>& cases,
                                           const std::vector<EpisodeRow>& rows, const std::string& out_dir,
                                           const EpisodeFunction& episode) {
  std::map<std::string, const SweepCase*> by_id;
  for (const auto& c : cases) by_id[c.id] = &c;
  return record(picked, [&](const EpisodeRow& r) -> std::optional<SweepCase> {
    const auto c = by_id.find(r.case_id);
    if (c == by_id.end()) return std::nullopt;
    return *c->second;
  }, rows, out_dir, episode);
}

std::vector<NotableEpisode> pick_notable(const std::vector<EpisodeRow>& rows, const SuiteCases& cases,
                                         std::size_t per_kind) {
  // Rows come in case order, so consecutive rows mostly share a scene (SuiteCases keeps the last).
  std::shared_ptr<const Scenario> last;
  std::string last_hash;
  return pick(rows, [&](const EpisodeRow& r) -> std::shared_ptr<const Scenario> {
    if (r.case_index < 0 || static_cast<std::uint64_t>(r.case_index) >= cases.size()) return nullptr;
    const auto s = cases.scenario_at(static_cast<std::uint64_t>(r.case_index));
    if (s != last) last = s, last_hash = scenario_content_hash(*s);
    return last_hash == r.scenario_hash ? s : nullptr;
  }, per_kind);
}

std::vector<NotableEpisode> record_notable(const std::vector<NotableEpisode>& picked, const SuiteCases& cases,
                                           const std::vector<EpisodeRow>& rows, const std::string& out_dir,
                                           const EpisodeFunction& episode) {
  return record(picked, [&](const EpisodeRow& r) -> std::optional<SweepCase> {
    if (r.case_index < 0 || static_cast<std::uint64_t>(r.case_index) >= cases.size()) return std::nullopt;
    SweepCase c = cases.at(static_cast<std::uint64_t>(r.case_index));
    if (c.id != r.case_id) return std::nullopt;
    return c;
  }, rows, out_dir, episode);
}

}  // namespace occnav
