// The stage chain the driver runs: folder (= manifest) name, executable, the earlier stage
// folders passed with --in, and whether the stage can resume from a checkpoint.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace vsph::pipe {

namespace fs = std::filesystem;

struct StageInfo {
  std::string name;                 // output folder and manifest stage, e.g. "solver"
  std::string short_name;           // the executable's suffix, e.g. "solve"
  std::string tool;                 // executable, e.g. "valvesph-solve"
  std::vector<std::string> inputs;  // earlier stage folders, in --in order
  bool resumable = false;           // takes --resume when its scratch checkpoint exists
};

/// segmentation -> particles -> solver -> metrics -> report.
const std::vector<StageInfo>& stages();

/// Index of a stage by folder or short name ("solver" or "solve"); throws on anything else.
std::size_t stage_index(const std::string& name);

/// The stage executable in `bin_dir`, or an empty path when it is not built there.
fs::path stage_executable(const fs::path& bin_dir, const StageInfo& s);

/// The folder of the running executable (where the stage executables are installed too).
fs::path self_bin_dir();

}  // namespace vsph::pipe
