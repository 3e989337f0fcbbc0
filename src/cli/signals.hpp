// SIGINT and SIGTERM for long commands: the first signal sets a flag that episodes check at every
// control step (they stop there, and sweeps do not store them, so a resumed sweep is exact); the
// handler resets itself, so a second signal ends the process at once. SignalsHeld defers both
// signals across a step that must not be cut in half (swapping an output into place).
#pragma once

#include <atomic>
#include <pthread.h>

#include <csignal>

namespace occnav::cli {

class CancelScope {
 public:
  CancelScope();   // installs the handlers (one scope at a time)
  ~CancelScope();  // restores the previous ones
  CancelScope(const CancelScope&) = delete;
  CancelScope& operator=(const CancelScope&) = delete;
  const std::atomic<bool>& flag() const;
  bool requested() const { return flag().load(); }
  int signal_number() const;  // the signal received, 0 if none

 private:
  struct sigaction old_int_ {}, old_term_ {};
};

class SignalsHeld {
 public:
  SignalsHeld();   // blocks SIGINT and SIGTERM
  ~SignalsHeld();  // unblocks them: one that arrived meanwhile is delivered now
  SignalsHeld(const SignalsHeld&) = delete;
  SignalsHeld& operator=(const SignalsHeld&) = delete;

 private:
  sigset_t old_ {};
};

}  // namespace occnav::cli
