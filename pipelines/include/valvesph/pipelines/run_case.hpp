// One case through the stage chain: each stage as its own executable, in order, into
// OUT/<case_id>/<stage>/. Each stage applies the skip rule itself (core/stage.hpp); a stage
// that reruns changes its outputs, so every stage downstream sees changed inputs and reruns.
#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace vsph::pipe {

namespace fs = std::filesystem;

struct RunOptions {
  fs::path bin_dir;                  // where the stage executables are
  std::size_t from = 0, to = 4;      // stage indices, inclusive
  bool force = false;                // pass --force to every selected stage
  int threads = 0;                   // --threads for each stage (0: the stage's default, all cores)
  bool stop_at_unavailable = false;  // a stage not built ends the chain (demo); else an error
  std::function<void(const std::string&)> echo;  // stage output lines (empty: log file only)
};

struct StageOutcome {
  std::string stage;
  std::string outcome;  // ran, skipped, failed, not_available, not_run (after a failure),
                        // not_requested (after the case's pipeline.last_stage)
  std::string error;
  double wall_s = 0.0;
  fs::path log;
};

struct CaseOutcome {
  fs::path case_file;
  std::string case_id;  // empty when the case file could not be read
  fs::path case_dir;
  std::string error;         // set when the case failed (the first failing stage's error)
  std::string record_error;  // pipeline.json could not be written (shown after `error`)
  std::vector<StageOutcome> stages;
  bool failed() const { return !error.empty() || !record_error.empty(); }
  /// error, then record_error: the lines to show for a failed case.
  std::vector<std::string> errors() const;
  bool any_ran() const;
  bool all_available() const;
};

using Reporter = std::function<void(const std::string&)>;

/// Runs the selected stages of one case, holding its folder's lock (case_lock.hpp); first runs
/// `--check` of every built stage up to the case's last, so a bad section stops the case before
/// any stage runs. Never throws for a stage failure (it is recorded in the outcome and in
/// OUT/<case_id>/pipeline.json). Lines for the user go to `report`.
CaseOutcome run_case(const fs::path& case_file, const fs::path& out_root, const RunOptions& opt,
                     const Reporter& report);

/// Throws a one-line error unless every stage in [from, to] is built in bin_dir.
void require_stages(const fs::path& bin_dir, std::size_t from, std::size_t to);

/// Throws a one-line error unless `out_root` is (or can be made) a writable folder.
void prepare_out_root(const fs::path& out_root);

/// The --threads share of each of `jobs` cases running at once on `total` cores (0: all).
int threads_per_job(int total, int jobs);

}  // namespace vsph::pipe
