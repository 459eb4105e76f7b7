// Running a program as a child process: the driver's stages, the report's renderer under
// xvfb-run. Its stdout and stderr go to a log file (and optionally echoed line by line); what
// the stage contract prints (stage.cpp) is read back: skipped, or its one error line.
#pragma once
#include <sys/types.h>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace vsph {

namespace fs = std::filesystem;

struct ProcessOptions {
  std::function<void(const std::string&)> echo;  // called with every output line
  int keep_fd = -1;                              // stays open in the child (the driver's case lock)
  bool append_log = false;                       // append to the log instead of overwriting it
  int timeout_s = 0;  // > 0: the child runs in its own process group, killed past this
};

struct ProcessResult {
  int exit_code = -1;      // the child's exit status; -1 when it died from a signal
  int signal = 0;          // the signal that ended it, if any
  bool timed_out = false;  // it ran past timeout_s and was killed
  bool skipped = false;    // it printed "... is up to date, skipped"
  std::string error;       // its one-line error (or the last line it printed) on failure
  double wall_s = 0.0;
  bool ok() const { return exit_code == 0; }
};

/// Runs argv[0] (a path, not searched in PATH) with argv. Children get OMP_WAIT_POLICY=passive
/// unless the user chose. Throws only when the log cannot be written or the child cannot be
/// started at all.
ProcessResult run_process(const std::vector<std::string>& argv, const fs::path& log,
                          const ProcessOptions& opt = {});

/// A process that exists and is not a zombie (a killed stage whose parent was killed too may
/// stay a zombie where nothing reaps orphans, as in some containers).
bool process_alive(pid_t pid);

/// The full path of `name` in PATH, or empty.
fs::path find_in_path(const std::string& name);

/// The folder of the running executable (/proc/self/exe), or empty.
fs::path executable_dir();

}  // namespace vsph
