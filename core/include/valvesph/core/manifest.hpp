// manifest.json of a stage folder (DESIGN.md) and the skip rule: same inputs, resolved config
// and tool version as the manifest means the stage is skipped.
#pragma once
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "valvesph/core/config.hpp"

namespace vsph {

namespace fs = std::filesystem;

struct Manifest {
  std::string stage;
  std::string tool_version;
  std::string git_commit;
  std::map<std::string, std::string> inputs;  // input key (input_key) -> SHA-256
  json config;                                // resolved config sections the stage used
  std::string config_hash;
  std::string start, end;  // ISO 8601, UTC
  double wall_s = 0.0;
  std::string status;                          // "ok" or "failed"
  std::string error;                           // the one-line error when failed
  std::map<std::string, std::string> outputs;  // path relative to the stage folder -> SHA-256
  json summary = json::object();               // stage-specific figures (counts, timings)

  json to_json() const;
  static Manifest from_json(const json& j, const std::string& where);
  /// Reads DIR/manifest.json; nullopt if the file does not exist.
  static std::optional<Manifest> read(const fs::path& dir);
  /// Writes DIR/manifest.json atomically.
  void write(const fs::path& dir) const;
};

/// Hash of a resolved configuration (canonical JSON dump: keys sorted).
std::string config_hash(const json& config);

/// The key a stage records an input under, the same wherever the folders are moved or copied:
/// an earlier stage's output relative to this stage's folder ("../particles/particles.h5"),
/// a file the case names as "case:" and its path relative to the case file's folder.
std::string input_key(const fs::path& file, const fs::path& stage_dir, const fs::path& case_file,
                      bool from_stage);
/// The file an input key names (the inverse of input_key).
fs::path input_path(const std::string& key, const fs::path& stage_dir, const fs::path& case_file);

/// One input of a stage: its key and where it is now.
struct InputFile {
  std::string key;
  fs::path path;
};

/// SHA-256 of each input file, by key.
std::map<std::string, std::string> hash_inputs(const std::vector<InputFile>& files);

/// SHA-256 of every regular file under `dir` (except manifest.json), relative paths as keys.
std::map<std::string, std::string> hash_outputs(const fs::path& dir);

struct SkipDecision {
  bool skip = false;
  std::string reason;  // why it must run (or "up to date")
};

/// Why `m` was made with another tool version, configuration or inputs than these; empty if it
/// was not (the skip rule's test, also applied to the identity of a checkpoint).
std::string identity_mismatch(const Manifest& m, const std::string& tool_version,
                              const json& config, const std::map<std::string, std::string>& inputs);

/// The skip rule: the stage folder's manifest says ok, with the same tool version, config hash
/// and input hashes, and its outputs are present and unchanged.
SkipDecision decide_skip(const fs::path& stage_dir, const std::string& tool_version,
                         const json& config, const std::map<std::string, std::string>& inputs);

/// Current UTC time as ISO 8601.
std::string now_iso8601();

}  // namespace vsph
