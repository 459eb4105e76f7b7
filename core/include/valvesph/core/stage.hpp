// The common command line and life cycle of every stage executable (DESIGN.md):
//   valvesph-<stage> --case CASE.json [--in PREVIOUS_STAGE_DIR ...] --out STAGE_DIR
// Parses arguments, loads and validates the case sections the stage owns, applies the skip
// rule, runs the stage into a staging folder, writes manifest.json and swaps the folder in.
#pragma once
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "valvesph/core/case.hpp"
#include "valvesph/core/config.hpp"
#include "valvesph/core/manifest.hpp"

namespace vsph {

namespace fs = std::filesystem;

struct StageContext {
  const Case& kase;
  std::map<std::string, Config> sections;  // resolved, per owned case section
  std::vector<fs::path> in_dirs;           // earlier stages' folders, as given with --in
  fs::path out;                            // the staging folder: write every output here
  fs::path final_out;                      // where the outputs will be once the stage succeeds
  fs::path scratch;  // kept across failed runs (checkpoints); removed on success
  int threads = 1;
  bool resume = false;
  json summary = json::object();  // the stage's figures, copied into the manifest
  /// What this run is made from (tool version, resolved config, input hashes), as a manifest
  /// with status "checkpoint"; resume_ignores: config keys a checkpoint may differ in.
  Manifest identity;
  std::vector<std::string> resume_ignores;

  const Config& section(const std::string& name) const;
  /// Writes DIR/identity.json: the checkpoints in DIR were made by this run.
  void mark_checkpoint_dir(const fs::path& dir) const;
  /// Why the checkpoint described by `manifest_file` (a scratch identity.json or a finished
  /// stage's manifest.json) cannot be continued by this run; empty if it can.
  std::string resume_mismatch(const fs::path& manifest_file) const;
};

struct StageSpec {
  std::string stage;    // manifest name, e.g. "segmentation"
  std::string tool;     // executable name, e.g. "valvesph-segment"
  std::string purpose;  // one line for --help
  /// The case sections this stage owns and validates, with their schemas.
  std::vector<std::pair<std::string, std::shared_ptr<Schema>>> sections;
  /// The case scenarios this stage runs (a case of another scenario is refused naming them).
  std::vector<std::string> scenarios;
  int min_in = 0, max_in = 0;  // how many --in folders
  bool supports_resume = false;
  /// JSON pointers of config keys a run may change and still continue a checkpoint
  /// ("/solver/time/duration": a longer run continues a shorter one).
  std::vector<std::string> resume_ignores;
  /// Input files named by the case (label maps, surfaces), hashed for the skip rule.
  std::function<std::vector<fs::path>(const Case&, const std::map<std::string, Config>&)>
      case_inputs;
  std::function<void(StageContext&)> run;
};

/// main() of a stage executable: returns the process exit code (0 ok or skipped, 1 error,
/// 2 usage). Prints one line naming the file, key or value on error.
int run_stage(int argc, char** argv, const StageSpec& spec);

/// The resolved configuration a stage records: {"id":..., "scenario":..., <section>: {...}}.
json resolved_config(const Case& c, const std::map<std::string, Config>& sections);

}  // namespace vsph
