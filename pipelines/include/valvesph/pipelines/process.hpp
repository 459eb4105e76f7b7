// Runs a stage executable as a child process, its stdout and stderr copied to a log file (and
// optionally echoed), and reads back what the stage contract prints: skipped, or one error line.
#pragma once
#include <sys/types.h>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace vsph::pipe {

namespace fs = std::filesystem;

struct ChildResult {
  int exit_code = -1;    // the child's exit status; -1 when it died from a signal
  int signal = 0;        // the signal that ended it, if any
  bool skipped = false;  // it printed "... is up to date, skipped"
  std::string error;     // its one-line error (or the last line it printed) on failure
  double wall_s = 0.0;
  bool ok() const { return exit_code == 0; }
};

/// A process that exists and is not a zombie (a killed stage whose parent was killed too may
/// stay a zombie where nothing reaps orphans, as in some containers).
bool process_alive(pid_t pid);

/// Runs argv[0] with argv; every output line goes to `log_file` (overwritten) and, when set,
/// to `echo`. `keep_fd`, when set, stays open in the child (the case lock). Throws only when the
/// child cannot be started at all.
ChildResult run_child(const std::vector<std::string>& argv, const fs::path& log_file,
                      const std::function<void(const std::string&)>& echo = {}, int keep_fd = -1);

}  // namespace vsph::pipe
