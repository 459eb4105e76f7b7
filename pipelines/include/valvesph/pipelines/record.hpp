// OUT/<case_id>/pipeline.json: what the driver last did with each stage of a case. A failing
// stage leaves no new output folder, so its error is kept here for `valvesph status`.
#pragma once
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "valvesph/core/config.hpp"

namespace vsph::pipe {

namespace fs = std::filesystem;

struct StageRecord {
  std::string outcome;  // "ran", "skipped", "failed" or "not_available"
  std::string error;    // the stage's one-line error when failed
  std::string time;     // when the driver recorded it (ISO 8601, UTC)
  double wall_s = 0.0;
  std::string log;  // the stage's output, relative to the case folder
  json case_file;   // the case file as it was when the stage last succeeded (for staleness)
};

struct CaseRecord {
  std::string case_id;
  fs::path case_file;  // absolute
  std::map<std::string, StageRecord> stages;

  /// Reads CASE_DIR/pipeline.json; nullopt when absent. Throws if it is not valid.
  static std::optional<CaseRecord> read(const fs::path& case_dir);
  /// Writes CASE_DIR/pipeline.json atomically.
  void write(const fs::path& case_dir) const;
};

/// The part of a case file that stages read (everything except description and _comments).
json case_content(const json& raw);

}  // namespace vsph::pipe
