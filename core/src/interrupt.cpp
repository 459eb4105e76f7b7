#include "valvesph/core/interrupt.hpp"

#include <signal.h>

#include <atomic>

namespace vsph {

namespace {

std::atomic<int> g_signal{0};
struct sigaction g_old_term, g_old_int;

extern "C" void note_signal(int sig) { g_signal.store(sig); }

}  // namespace

StopRequest::StopRequest() {
  g_signal.store(0);
  struct sigaction sa {};
  sa.sa_handler = note_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  ::sigaction(SIGTERM, &sa, &g_old_term);
  ::sigaction(SIGINT, &sa, &g_old_int);
}

StopRequest::~StopRequest() {
  ::sigaction(SIGTERM, &g_old_term, nullptr);
  ::sigaction(SIGINT, &g_old_int, nullptr);
  g_signal.store(0);
}

int StopRequest::signal() const { return g_signal.load(); }

int stop_signal() { return g_signal.load(); }

std::string signal_name(int sig) {
  if (sig == SIGTERM) return "SIGTERM";
  if (sig == SIGINT) return "SIGINT";
  return "signal " + std::to_string(sig);
}

}  // namespace vsph
