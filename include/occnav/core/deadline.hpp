// A wall-clock deadline for the work done on the current thread: how an episode's
// `--wall-clock-limit` reaches inside one plan() call. The episode opens a DeadlineScope around
// each plan() when it has a limit; long loops inside (the solver's ADMM iterations) ask
// deadline_passed() once per iteration and stop early, reporting their iterate as unconverged.
// Without a scope (no limit: every deterministic run) deadline_passed() is false and reads no
// clock, so nothing that does not hit the limit changes.
//
// The deadline belongs to the thread: scopes nest (the inner one is in force until it closes,
// then the outer again), and a TBB worker that runs a nested task of another episode sees that
// episode's scope, not this one's.
#pragma once

#include <chrono>
#include <optional>

namespace occnav {

using DeadlineClock = std::chrono::steady_clock;

class DeadlineScope {
 public:
  // std::nullopt: no deadline inside the scope.
  explicit DeadlineScope(std::optional<DeadlineClock::time_point> deadline);
  ~DeadlineScope();
  DeadlineScope(const DeadlineScope&) = delete;
  DeadlineScope& operator=(const DeadlineScope&) = delete;

 private:
  std::optional<DeadlineClock::time_point> saved_;
};

// True when the calling thread is inside a DeadlineScope whose deadline has passed.
bool deadline_passed();

}  // namespace occnav
