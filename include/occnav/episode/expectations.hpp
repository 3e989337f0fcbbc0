// A format 2 scene's `expect:` block (ExpectSpec: collision, success) checked against an episode:
// the gate `occnav run` applies (exit 1 when a declared outcome did not happen) and the
// `expect` section of result.json. A scene without `expect:` has nothing to check.
#pragma once

#include <string>
#include <vector>

#include "occnav/episode/episode.hpp"
#include "occnav/scenario/scenario.hpp"

namespace occnav {

// True when the scenario declares at least one expected outcome.
bool declares_expectations(const Scenario& scenario);

// The declared outcomes the episode did not meet, one sentence each ("collision: expected false,
// got true (t=9.87 s, Obs4)"); empty when all hold or none is declared. An episode that did not
// finish (status other than "ok") meets no declared outcome.
std::vector<std::string> expectation_failures(const Scenario& scenario, const EpisodeResult& result);

}  // namespace occnav
