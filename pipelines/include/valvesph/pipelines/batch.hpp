// `valvesph batch COHORT.csv --out DIR --jobs N`: every case of a cohort through the chain,
// N at once, each with its share of the cores; one failing case never stops the others.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "valvesph/pipelines/cohort.hpp"
#include "valvesph/pipelines/run_case.hpp"

namespace vsph::pipe {

struct BatchOptions {
  RunOptions run;         // stage range, force, bin folder (threads is set per case)
  int jobs = 1;           // cases at once
  int total_threads = 0;  // cores to share (0: all)
  int row = 0;            // run only this 1-based data row (Slurm array task), 0: all
  bool cohort_tables = true;
};

struct CohortTables {
  std::string what;  // what happened to the cohort tables (one line)
  bool ok = true;    // false when they failed or left a case out because of an error
};

struct BatchResult {
  std::vector<CaseOutcome> cases;
  int done = 0, skipped = 0, failed = 0;
  CohortTables cohort;  // empty `what` when not attempted
};

/// Runs the cohort; stage failures and the cohort tables' fate are in the result, bad input (the
/// CSV, a missing case file, duplicate or reserved ids, the output folder, a stage not built)
/// throws before anything runs.
BatchResult run_batch(const fs::path& csv, const fs::path& out_root, const BatchOptions& opt,
                      const Reporter& report);

/// The summary printed at the end: a count line, then one line per case.
std::string format_summary(const BatchResult& r);

/// Runs the report stage's cohort mode over the case folders that have a finished report,
/// writing OUT/cohort/. A case whose report manifest is unreadable is reported and left out.
CohortTables cohort_tables(const fs::path& bin_dir, const fs::path& out_root,
                           const std::vector<CaseOutcome>& cases, const Reporter& report);

}  // namespace vsph::pipe
