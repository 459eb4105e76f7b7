// Everything the report reads about one case: its stage folders (identified by the "stage"
// field of their manifest.json), metrics.json and curves.csv.
#pragma once
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "valvesph/core/manifest.hpp"
#include "valvesph/reports/metrics_data.hpp"

namespace vsph::reports {

namespace fs = std::filesystem;

struct StageFolder {
  fs::path dir;
  Manifest manifest;
};

/// The stages a report reads, in pipeline order.
const std::vector<std::string>& report_input_stages();

/// Reads each folder's manifest; errors on a folder without one, a failed stage, a stage the
/// report does not read, or the same stage twice. The metrics folder is required.
std::map<std::string, StageFolder> identify_stage_folders(const std::vector<fs::path>& dirs);

/// The stage folders of a case output folder OUT/<case_id>/ (subfolders with a manifest).
std::map<std::string, StageFolder> case_output_folders(const fs::path& case_dir);

struct CaseData {
  MetricsFile metrics;
  std::optional<Curves> curves;
  std::string curves_note;  // why there are no curves
  std::map<std::string, StageFolder> folders;
  const StageFolder* stage(const std::string& name) const;
};

/// Loads metrics.json (required) and curves.csv (when the metrics manifest lists it).
CaseData load_case_data(std::map<std::string, StageFolder> folders);

/// Files of a compared case that the report reads (for the skip rule's input hashes).
std::vector<fs::path> compared_case_files(const fs::path& case_dir);

}  // namespace vsph::reports
