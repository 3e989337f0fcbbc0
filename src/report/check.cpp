#include "occnav/report/check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "occnav/core/error.hpp"
#include "occnav/core/format.hpp"
#include "occnav/episode/metrics.hpp"
#include "occnav/scenario/yaml_reader.hpp"
#include "occnav/report/table.hpp"

namespace occnav {

namespace {

constexpr const char* kBaselineFormat = "occnav-baseline/1";

std::string num(double v) { return format_general(v, 4, NonFinite::na); }

struct GroupStats {
  std::size_t episodes = 0, failed = 0;
  std::map<std::string, std::pair<double, std::size_t>> sums;  // metric → (sum, n)
};

std::map<std::string, GroupStats> group_stats(const std::vector<EpisodeRow>& rows) {
  std::map<std::string, GroupStats> g;
  for (const auto& r : rows) {
    GroupStats& s = g[group_key(r)];
    if (r.status != "ok") {
      ++s.failed;
      continue;
    }
    ++s.episodes;
    for (const auto& [k, v] : r.metrics)
      if (std::isfinite(v)) {
        s.sums[k].first += v;
        ++s.sums[k].second;
      }
  }
  return g;
}

double json_number(const nlohmann::json& j, const std::string& key) {
  if (!j.is_object() || !j.contains(key) || !j.at(key).is_number()) return std::nan("");
  return j.at(key).get<double>();
}

// Verdict of one comparison under a rule.
std::string judge(const MetricRule& rule, double base, double now) {
  if (!std::isfinite(base) || !std::isfinite(now)) return std::isfinite(base) ? "missing" : "new";
  const double allowed = std::max(rule.abs_tol, rule.rel_tol * std::abs(base));
  const double worse = rule.lower_is_better ? now - base : base - now;
  if (worse > allowed + 1e-12) return rule.gate ? "regression" : "reported";
  if (worse < -allowed - 1e-12) return "improved";
  return rule.gate ? "ok" : "reported";
}

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '&': o += "&amp;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

}  // namespace

std::vector<MetricRule> default_rules() {
  return {
      {"collision", true, 0.0, 0.0, true},
      {"lat_vel_range", true, 0.10, 0.01, true},
      {"peak_lat_acc", true, 0.10, 0.05, true},
      {"success", false, 0.0, 0.0, true},
      {"lat_vel_std", true, 0.10, 0.01, false},
      {"min_clearance", false, 0.10, 0.02, false},
      {"time_to_goal", true, 0.10, 0.1, false},
      {"fallback_count", true, 0.0, 0.0, false},
      {"solve_ms_mean", true, 0.5, 1.0, false},
      {"solve_ms_p99", true, 0.5, 1.0, false},
  };
}

nlohmann::json make_baseline(const ResultsDb& db, const std::vector<MetricRule>& rules) {
  // A baseline of nothing would let every later check pass: refuse empty or unfinished results.
  const std::size_t stored = db.finished_case_ids(true).size();
  if (stored == 0)
    throw InputError(db.path() + ": holds no episodes; run the sweep before writing a baseline from it");
  if (db.case_count() > 0 && stored < db.case_count())
    throw InputError(db.path() + ": holds " + std::to_string(stored) + " of the suite's " +
                     std::to_string(db.case_count()) +
                     " cases; finish the sweep (run it again to resume) before writing a baseline");
  if (rules.empty()) throw InputError("a baseline needs at least one rule");
  nlohmann::ordered_json j;
  j["format"] = kBaselineFormat;
  j["suite_name"] = db.suite_name();
  j["suite_hash"] = db.suite_hash();
  j["created"] = utc_now();
  nlohmann::ordered_json jr = nlohmann::ordered_json::object();
  for (const auto& r : rules)
    jr[r.key] = {{"direction", r.lower_is_better ? "lower" : "higher"}, {"rel_tol", r.rel_tol},
                 {"abs_tol", r.abs_tol}, {"gate", r.gate}};
  j["rules"] = jr;
  const auto rows = db.episodes();
  nlohmann::ordered_json groups = nlohmann::ordered_json::object();
  for (const auto& [key, s] : group_stats(rows)) {
    nlohmann::ordered_json g;
    g["episodes"] = s.episodes;
    g["failed"] = s.failed;
    for (const auto& r : rules)
      if (auto it = s.sums.find(r.key); it != s.sums.end() && it->second.second)
        g[r.key] = it->second.first / static_cast<double>(it->second.second);
    groups[key] = g;
  }
  j["groups"] = groups;
  nlohmann::ordered_json cases = nlohmann::ordered_json::object();
  for (const auto& row : rows) {
    nlohmann::ordered_json c;
    c["group"] = group_key(row);
    c["scenario"] = row.scenario;
    c["seed"] = row.seed;
    c["status"] = row.status;
    for (const auto& r : rules)
      if (double v = row.metric(r.key); std::isfinite(v)) c[r.key] = v;
    cases[row.case_id] = c;
  }
  j["cases"] = cases;
  return nlohmann::json::parse(j.dump());
}

std::vector<MetricRule> baseline_rules(const nlohmann::json& b, const std::string& file) {
  if (!b.is_object() || b.value("format", "") != kBaselineFormat)
    throw InputError(file + ": not an occnav baseline (key 'format' must be \"" + kBaselineFormat + "\")");
  if (!b.contains("rules") || !b.at("rules").is_object()) throw InputError(file + ": key 'rules': expected an object");
  std::vector<MetricRule> rules;
  // Keep the default order for known keys; unknown keys follow in file order.
  std::vector<std::string> order;
  for (const auto& r : default_rules()) order.push_back(r.key);
  for (const auto& [k, v] : b.at("rules").items())
    if (std::find(order.begin(), order.end(), k) == order.end()) order.push_back(k);
  if (b.at("rules").empty()) throw InputError(file + ": key 'rules': no rules (a gate needs at least one)");
  const auto known = EpisodeMetrics{}.numeric();
  bool gating = false;
  for (const auto& key : order) {
    if (!b.at("rules").contains(key)) continue;
    const auto& v = b.at("rules").at(key);
    const std::string where = file + ": key 'rules." + key + "'";
    if (!v.is_object()) throw InputError(where + ": expected an object, got " + v.dump());
    if (std::none_of(known.begin(), known.end(), [&](const auto& m) { return m.first == key; }))
      throw InputError(where + ": '" + key + "' is not a metric (see the README's metric list)");
    for (const char* f : {"direction", "rel_tol", "abs_tol", "gate"})
      if (!v.contains(f)) throw InputError(where + ": missing field '" + f + "' (a rule has direction, rel_tol, abs_tol, gate)");
    MetricRule r;
    r.key = key;
    for (const auto& [f, x] : v.items()) {
      if (f == "direction") {
        if (!x.is_string() || (x != "lower" && x != "higher"))
          throw InputError(where + ".direction: expected \"lower\" or \"higher\", got " + x.dump());
        r.lower_is_better = x == "lower";
      } else if (f == "rel_tol" || f == "abs_tol") {
        if (!x.is_number() || !std::isfinite(x.get<double>()) || x.get<double>() < 0.0)
          throw InputError(where + "." + f + ": expected a non-negative number, got " + x.dump());
        (f == "rel_tol" ? r.rel_tol : r.abs_tol) = x.get<double>();
      } else if (f == "gate") {
        if (!x.is_boolean()) throw InputError(where + ".gate: expected true or false, got " + x.dump());
        r.gate = x.get<bool>();
      } else {
        throw InputError(where + ": unknown field '" + f + "' (known: direction, rel_tol, abs_tol, gate)");
      }
    }
    gating = gating || r.gate;
    rules.push_back(r);
  }
  if (!gating) throw InputError(file + ": key 'rules': no rule gates (\"gate\": true), so nothing could fail");
  return rules;
}

namespace {

// The per-group and per-case entries: objects of numbers (counts as non-negative integers),
// plus a case's group, scenario, seed and status.
void check_entries(const nlohmann::json& b, const std::string& file, const char* section) {
  if (!b.contains(section) || !b.at(section).is_object())
    throw InputError(file + ": key '" + section + "': expected an object, got " +
                     (b.contains(section) ? b.at(section).dump() : std::string("nothing")));
  if (b.at(section).empty())
    throw InputError(file + ": key '" + section + "': empty (a baseline of no " + section +
                     " would pass anything); write it with `occnav check --update` from a finished sweep");
  const bool cases = std::string(section) == "cases";
  for (const auto& [id, e] : b.at(section).items()) {
    const std::string where = file + ": key '" + section + "." + id + "'";
    if (!e.is_object()) throw InputError(where + ": expected an object, got " + e.dump());
    for (const auto& [k, v] : e.items()) {
      const std::string at = where.substr(0, where.size() - 1) + "." + k + "'";
      if (cases && (k == "group" || k == "scenario")) {
        if (!v.is_string()) throw InputError(at + ": expected a string, got " + v.dump());
      } else if (cases && k == "status") {
        if (v != "ok" && v != "failed") throw InputError(at + ": expected \"ok\" or \"failed\", got " + v.dump());
      } else if (k == "seed" || k == "episodes" || k == "failed") {
        if (!v.is_number_unsigned()) throw InputError(at + ": expected a non-negative integer, got " + v.dump());
      } else if (!v.is_number() || !std::isfinite(v.get<double>())) {
        throw InputError(at + ": expected a number, got " + v.dump());
      }
    }
    if (cases)
      for (const char* k : {"group", "status"})
        if (!e.contains(k)) throw InputError(where + ": missing field '" + k + "'");
  }
}

}  // namespace

void validate_baseline(const nlohmann::json& b, const std::string& file) {
  baseline_rules(b, file);
  for (const char* k : {"suite_name", "suite_hash"})
    if (!b.contains(k) || !b.at(k).is_string() || b.at(k).get<std::string>().empty())
      throw InputError(file + ": key '" + k + "': expected a non-empty string");
  check_entries(b, file, "groups");
  check_entries(b, file, "cases");
}

nlohmann::json load_baseline(const std::string& path) {
  const std::string text = read_input_file(path);
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded()) throw InputError(path + ": not valid JSON");
  validate_baseline(j, path);
  return j;
}

CheckReport check_results(const ResultsDb& db, const nlohmann::json& baseline, const std::string& file) {
  CheckReport rep;
  validate_baseline(baseline, file);
  const auto rules = baseline_rules(baseline, file);
  // The gate compares the same cases: results of another suite (or another version of it) fail.
  if (baseline.value("suite_hash", "") != db.suite_hash()) {
    rep.lines.push_back({"suite", db.suite_name(), "suite_hash", std::nan(""), std::nan(""), "regression",
                         "the results are of suite '" + db.suite_name() + "' (hash " + db.suite_hash() +
                             "), the baseline of '" + baseline.value("suite_name", "") + "' (hash " +
                             baseline.value("suite_hash", "") + "); re-run the suite or update the baseline"});
    ++rep.regressions;
  }
  const auto rows = db.episodes();
  const auto stats = group_stats(rows);
  const nlohmann::json groups = baseline.value("groups", nlohmann::json::object());

  // Per planner group.
  for (const auto& [key, bg] : groups.items()) {
    auto it = stats.find(key);
    if (it == stats.end()) {
      rep.lines.push_back({"group", key, "episodes", json_number(bg, "episodes"), std::nan(""), "regression",
                           "group missing from the results"});
      ++rep.regressions;
      continue;
    }
    const GroupStats& s = it->second;
    const double base_failed = json_number(bg, "failed");
    if (std::isfinite(base_failed) && static_cast<double>(s.failed) > base_failed) {
      rep.lines.push_back({"group", key, "failed", base_failed, static_cast<double>(s.failed), "regression",
                           "more failed episodes"});
      ++rep.regressions;
    }
    for (const auto& rule : rules) {
      const double base = json_number(bg, rule.key);
      auto m = s.sums.find(rule.key);
      const double now = m != s.sums.end() && m->second.second ? m->second.first / double(m->second.second) : std::nan("");
      if (!std::isfinite(base) && !std::isfinite(now)) continue;
      CheckLine line{"group", key, rule.key, base, now, judge(rule, base, now), ""};
      if (line.verdict == "missing" && rule.gate) line.verdict = "regression", line.note = "metric missing";
      if (line.verdict == "regression") ++rep.regressions;
      rep.lines.push_back(line);
    }
  }
  for (const auto& [key, s] : stats)
    if (!groups.contains(key))
      rep.lines.push_back({"group", key, "episodes", std::nan(""), double(s.episodes), "new", "not in the baseline"});

  // Per case (matched by id).
  const nlohmann::json cases = baseline.value("cases", nlohmann::json::object());
  std::map<std::string, const EpisodeRow*> by_id;
  for (const auto& r : rows) by_id[r.case_id] = &r;
  std::size_t missing = 0;
  for (const auto& [id, bc] : cases.items()) {
    auto it = by_id.find(id);
    const std::string subject = id + " (" + bc.value("group", "?") + " on " + bc.value("scenario", "?") + ", seed " +
                                std::to_string(bc.value("seed", 0ull)) + ")";
    if (it == by_id.end()) {
      ++missing;
      rep.lines.push_back({"case", subject, "present", 1.0, 0.0, "regression", "missing from the results"});
      ++rep.regressions;
      continue;
    }
    const EpisodeRow& r = *it->second;
    if (bc.value("status", "ok") == "ok" && r.status != "ok") {
      rep.lines.push_back({"case", subject, "status", 0.0, 1.0, "regression", "failed: " + r.error});
      ++rep.regressions;
      continue;
    }
    for (const auto& rule : rules) {
      const double base = json_number(bc, rule.key), now = r.metric(rule.key);
      if (!std::isfinite(base) && !std::isfinite(now)) continue;
      CheckLine line{"case", subject, rule.key, base, now, judge(rule, base, now), ""};
      if (line.verdict == "regression") ++rep.regressions;
      rep.lines.push_back(line);
    }
  }
  if (missing) rep.notes.push_back(std::to_string(missing) + " baseline case(s) are not in the results (each a regression)");
  std::size_t extra = 0;
  for (const auto& r : rows)
    if (!cases.contains(r.case_id)) ++extra;
  if (extra) rep.notes.push_back(std::to_string(extra) + " case(s) of the results are not in the baseline");
  return rep;
}

std::string format_check(const CheckReport& rep, bool verbose) {
  std::ostringstream o;
  std::vector<const CheckLine*> shown;
  for (const auto& l : rep.lines)
    if (verbose || l.scope == "group" || l.verdict == "regression" || l.verdict == "improved") shown.push_back(&l);
  std::stable_sort(shown.begin(), shown.end(), [](const CheckLine* a, const CheckLine* b) {
    return (a->verdict == "regression") > (b->verdict == "regression");
  });
  std::size_t w_subject = 7, w_metric = 6;
  for (const auto* l : shown) {
    w_subject = std::max(w_subject, l->scope.size() + 1 + l->subject.size());
    w_metric = std::max(w_metric, l->metric.size());
  }
  auto pad = [](std::string s, std::size_t w) { return s.size() < w ? s + std::string(w - s.size(), ' ') : s; };
  o << pad("subject", w_subject) << "  " << pad("metric", w_metric) << "  " << pad("baseline", 10) << "  "
    << pad("current", 10) << "  " << pad("change", 8) << "  verdict\n";
  for (const auto* l : shown) {
    std::string change = "";
    if (std::isfinite(l->baseline) && std::isfinite(l->current)) {
      char buf[32];
      if (l->baseline != 0.0) std::snprintf(buf, sizeof buf, "%+.1f%%", 100.0 * (l->current - l->baseline) / std::abs(l->baseline));
      else std::snprintf(buf, sizeof buf, "%+.3g", l->current - l->baseline);
      change = buf;
    }
    o << pad(l->scope + " " + l->subject, w_subject) << "  " << pad(l->metric, w_metric) << "  " << pad(num(l->baseline), 10)
      << "  " << pad(num(l->current), 10) << "  " << pad(change, 8) << "  " << l->verdict
      << (l->note.empty() ? "" : " (" + l->note + ")") << "\n";
  }
  for (const auto& n : rep.notes) o << "note: " << n << "\n";
  o << (rep.regressions ? std::to_string(rep.regressions) + " regression(s)\n" : "no regressions\n");
  return o.str();
}

std::string check_junit(const CheckReport& rep, const std::string& suite_name) {
  std::vector<const CheckLine*> tests;
  for (const auto& l : rep.lines)
    if (l.verdict != "reported" && l.verdict != "new") tests.push_back(&l);
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  o << "<testsuites name=\"occnav check\" tests=\"" << tests.size() << "\" failures=\"" << rep.regressions << "\">\n";
  o << "  <testsuite name=\"" << xml_escape(suite_name) << "\" tests=\"" << tests.size() << "\" failures=\""
    << rep.regressions << "\" errors=\"0\">\n";
  for (const auto* l : tests) {
    o << "    <testcase classname=\"" << xml_escape(l->scope + "." + l->subject) << "\" name=\"" << xml_escape(l->metric)
      << "\"";
    if (l->verdict == "regression") {
      o << ">\n      <failure message=\"" << xml_escape(l->metric + " regressed: baseline " + num(l->baseline) + ", now " +
                                                       num(l->current) + (l->note.empty() ? "" : " (" + l->note + ")"))
        << "\"/>\n    </testcase>\n";
    } else {
      o << "/>\n";
    }
  }
  for (const auto& n : rep.notes) o << "    <!-- " << xml_escape(n) << " -->\n";
  o << "  </testsuite>\n</testsuites>\n";
  return o.str();
}

}  // namespace occnav
