// A stop asked for by SIGTERM or SIGINT (a batch system's time limit, Ctrl-C) during a long run
// that can checkpoint: while a StopRequest lives, the signal only sets a flag; the run polls it
// between steps, saves its checkpoint and throws Interrupted, which the tool turns into exit
// status 128 + signal. Outside a StopRequest the signals act as the system's default.
#pragma once
#include <string>

#include "valvesph/core/check.hpp"

namespace vsph {

class StopRequest {
 public:
  StopRequest();
  ~StopRequest();
  StopRequest(const StopRequest&) = delete;
  StopRequest& operator=(const StopRequest&) = delete;
  /// The signal received since construction (SIGTERM, SIGINT), or 0.
  int signal() const;
};

/// The signal a live StopRequest received (0 if none, or when no StopRequest lives).
int stop_signal();

/// Thrown by a run that stopped on a signal after saving its state.
class Interrupted : public Error {
 public:
  Interrupted(int sig, const std::string& what) : Error(what), signal_(sig) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

/// "SIGTERM", "SIGINT" or "signal N".
std::string signal_name(int sig);

}  // namespace vsph
