#include "occnav/core/deadline.hpp"

namespace occnav {

namespace {
thread_local std::optional<DeadlineClock::time_point> t_deadline;
}  // namespace

DeadlineScope::DeadlineScope(std::optional<DeadlineClock::time_point> deadline) : saved_(t_deadline) {
  t_deadline = deadline;
}

DeadlineScope::~DeadlineScope() { t_deadline = saved_; }

bool deadline_passed() { return t_deadline && DeadlineClock::now() >= *t_deadline; }

}  // namespace occnav
