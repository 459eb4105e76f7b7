// `valvesph status DIR`: per case and stage, done, stale (and why), failed (and the error),
// not available or missing, from the stage manifests and the driver's pipeline.json.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace vsph::pipe {

namespace fs = std::filesystem;

struct StageStatus {
  std::string stage;
  std::string state;   // done, stale, failed, not_available, missing
  std::string detail;  // why stale, the error, or when it finished
};

struct CaseStatus {
  std::string case_id;
  fs::path case_dir, case_file;
  std::vector<StageStatus> stages;
};

/// The status of one case folder OUT/<case_id>.
CaseStatus case_status(const fs::path& case_dir);

/// Every case folder under `out_root` (folders holding pipeline.json or a stage folder).
std::vector<CaseStatus> tree_status(const fs::path& out_root);

/// The table printed by `valvesph status`.
std::string format_status(const std::vector<CaseStatus>& cases);

}  // namespace vsph::pipe
