// A patient case file (DESIGN.md "A case"): id, scenario, inputs and one section per stage.
// The top level is validated here; each stage validates the sections it owns with its schema.
#pragma once
#include <filesystem>
#include <string>

#include "valvesph/core/config.hpp"

namespace vsph {

namespace fs = std::filesystem;

struct Case {
  std::string id;        // pseudonymous, [A-Za-z0-9_-]+
  std::string scenario;  // "mitral_structural" or "aortic_fsi"
  fs::path file;         // absolute path of the case file
  json raw;              // the whole file as read

  /// A path from the case file, resolved against the case file's folder.
  fs::path resolve(const std::string& path) const;
  /// The raw JSON of one section (null if absent).
  const json& section(const std::string& name) const;
  /// Validates section `name` against `schema`; errors name the case file and JSON path.
  Config config(const std::string& name, const Schema& schema) const;
};

/// The top-level keys a case may have.
const std::vector<std::string>& case_sections();

/// Reads and validates the top level of a case file.
Case load_case(const fs::path& file);

}  // namespace vsph
