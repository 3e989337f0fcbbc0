#include "signals.hpp"

namespace occnav::cli {

namespace {

std::atomic<bool> g_cancel{false};
volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_cancel_signal(int sig) {
  g_signal = sig;
  g_cancel.store(true);
}

}  // namespace

CancelScope::CancelScope() {
  g_cancel.store(false);
  g_signal = 0;
  struct sigaction sa {};
  sa.sa_handler = on_cancel_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;  // the second signal takes the default action: the process ends
  sigaction(SIGINT, &sa, &old_int_);
  sigaction(SIGTERM, &sa, &old_term_);
}

CancelScope::~CancelScope() {
  sigaction(SIGINT, &old_int_, nullptr);
  sigaction(SIGTERM, &old_term_, nullptr);
}

const std::atomic<bool>& CancelScope::flag() const { return g_cancel; }
int CancelScope::signal_number() const { return static_cast<int>(g_signal); }

SignalsHeld::SignalsHeld() {
  sigset_t s;
  sigemptyset(&s);
  sigaddset(&s, SIGINT);
  sigaddset(&s, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &s, &old_);
}

SignalsHeld::~SignalsHeld() { pthread_sigmask(SIG_SETMASK, &old_, nullptr); }

}  // namespace occnav::cli
