// Helpers for the segmentation tests: temporary folders, case files and running the stage.
#pragma once
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace segtest {

namespace fs = std::filesystem;
using json = nlohmann::json;

inline fs::path shared(const std::string& rel) {
  return fs::path(VALVESPH_SHARED_DIR) / "data" / rel;
}

inline fs::path tmp_root() {
  return fs::temp_directory_path() / ("vsph_seg_" + std::to_string(::getpid()));
}
// Removes this process's scratch folders when the test program ends.
inline struct TmpCleanup {
  ~TmpCleanup() {
    std::error_code ec;
    fs::remove_all(tmp_root(), ec);
  }
} tmp_cleanup;

inline fs::path tmp_dir(const std::string& name) {
  fs::path d = tmp_root() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

struct RunResult {
  int rc;
  std::string err;  // stderr
};

/// Writes `kase` to dir/case.json and runs valvesph-segment --out dir/out.
inline RunResult run_segment(const json& kase, const fs::path& dir) {
  std::ofstream(dir / "case.json") << kase.dump(2);
  std::string cmd = std::string(VALVESPH_BIN_DIR) + "/valvesph-segment --case " +
                    (dir / "case.json").string() + " --out " + (dir / "out").string() +
                    " --log-level error 2> " + (dir / "err.txt").string() + " > /dev/null";
  int st = std::system(cmd.c_str());
  std::ifstream e(dir / "err.txt");
  std::stringstream ss;
  ss << e.rdbuf();
  return {WEXITSTATUS(st), ss.str()};
}

inline json read_json(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

}  // namespace segtest
