#include "occnav/episode/expectations.hpp"

#include <cstdio>

namespace occnav {

namespace {
const char* word(bool b) { return b ? "true" : "false"; }
}  // namespace

bool declares_expectations(const Scenario& scenario) {
  return scenario.expect.collision.has_value() || scenario.expect.success.has_value();
}

std::vector<std::string> expectation_failures(const Scenario& scenario, const EpisodeResult& result) {
  std::vector<std::string> failures;
  if (!declares_expectations(scenario)) return failures;
  if (result.status != "ok") {
    failures.push_back("the episode did not finish (" + result.status + "), so no declared outcome can hold");
    return failures;
  }
  const EpisodeMetrics& m = result.metrics;
  if (const auto& c = scenario.expect.collision; c && *c != m.collision) {
    std::string got = std::string("collision: expected ") + word(*c) + ", got " + word(m.collision);
    if (m.collision) {
      char buf[64];
      std::snprintf(buf, sizeof buf, " (t=%.2f s", m.first_collision_t);
      got += buf;
      if (!m.first_collision_obstacle.empty()) got += ", " + m.first_collision_obstacle;
      got += ")";
    }
    failures.push_back(got);
  }
  if (const auto& s = scenario.expect.success; s && *s != m.success) {
    std::string got = std::string("success: expected ") + word(*s) + ", got " + word(m.success);
    if (!m.success) got += m.goal_reached ? " (goal reached after a collision)" : " (goal not reached)";
    failures.push_back(got);
  }
  return failures;
}

}  // namespace occnav
