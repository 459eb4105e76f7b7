// Cohort tables over many case output folders, in the layout of SlicerHeart's batch export:
//   cohort_long.csv   one row per case and measurement value
//                     (case_id, scenario, measurement, index, value, unit, status, time_s, reason)
//   cohort_wide.csv   one row per case, one column per measurement (list values: name[i])
//   cohort_units.csv  one row per wide column (column, measurement, unit, group, definition)
//   cohort.html       one row per case linking to its report/report.html
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "valvesph/reports/metrics_data.hpp"

namespace vsph::reports {

namespace fs = std::filesystem;

struct CohortCase {
  std::string case_id;  // the folder name when there are no metrics
  fs::path case_dir;    // OUT/<case_id>
  std::optional<MetricsFile> metrics;
  std::string missing;             // why there are no metrics
  std::optional<fs::path> report;  // report/report.html when present
};

/// Every subfolder of `dir` holding stage folders (OUT/<case_id>/<stage>/manifest.json),
/// sorted by name; the folder `skip` (the cohort output) is ignored.
std::vector<CohortCase> collect_cohort(const fs::path& dir, const fs::path& skip = {});

/// Writes the four cohort files into `out` atomically (all or none).
void write_cohort(const std::vector<CohortCase>& cases, const fs::path& out,
                  const std::string& mr_etiology = "primary");

/// CLI: valvesph-report --cohort DIR --out DIR/cohort [--mitral-regurgitation primary|secondary].
int cohort_main(int argc, char** argv);

}  // namespace vsph::reports
