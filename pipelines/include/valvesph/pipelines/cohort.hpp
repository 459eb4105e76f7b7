// A cohort CSV: a header row with a `case` column (case files, relative to the CSV's folder);
// other columns are allowed and ignored by the driver; '#' lines and blank lines are skipped.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace vsph::pipe {

namespace fs = std::filesystem;

struct CohortEntry {
  int row = 0;          // 1-based data row (SLURM_ARRAY_TASK_ID selects it)
  int line = 0;         // line in the CSV, for messages
  fs::path case_file;   // absolute
  std::string case_id;  // empty when the case file cannot be read (it fails when run)
  std::string load_error;
};

/// Reads and checks a cohort (core parse_csv_rows: RFC 4180 quoting, "#" comment rows): every case
/// file exists, no two cases share an id, no id is one of the driver's own names under OUT. Throws
/// one line naming the CSV, line and value otherwise.
std::vector<CohortEntry> read_cohort(const fs::path& csv);

}  // namespace vsph::pipe
