// The metrics stage's outputs as the report reads them (docs/contracts.md "metrics/"):
// metrics.json (named values with units and status) and curves.csv (time series).
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "valvesph/core/config.hpp"

namespace vsph::reports {

namespace fs = std::filesystem;

struct Metric {
  std::string name, group, unit, definition;
  json value;                    // number, list of numbers or null
  std::optional<double> time_s;  // when the value was taken (null: not a point in time)
  std::string status;            // "ok" or "not_computed"
  std::string reason;            // why not computed
  std::string region;            // optional: the region where a maximum sits
  std::optional<std::pair<double, double>> window_s;  // optional: cycle a time integral covers
  bool is_number() const { return value.is_number(); }
};

struct MetricsFile {
  std::string case_id, scenario;
  std::vector<Metric> metrics;
  const Metric* find(const std::string& name) const;
};

/// Reads and validates metrics.json; errors name the file and the offending entry.
MetricsFile read_metrics_file(const fs::path& path);

/// One column of curves.csv: "name [unit]" header.
struct Series {
  std::string name, unit;
  std::vector<double> values;  // NaN where the cell is empty
};

struct Curves {
  std::vector<double> time_s;
  std::vector<Series> series;
};

/// Reads curves.csv (first column time_s); errors name the file, line and column.
Curves read_curves_file(const fs::path& path);

/// Splits "name [unit]" into name and unit ("" when there is no bracket).
std::pair<std::string, std::string> split_header(const std::string& header);

}  // namespace vsph::reports
