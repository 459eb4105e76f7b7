#include "valvesph/pipelines/stages.hpp"

#include <unistd.h>

#include "valvesph/core/check.hpp"

namespace vsph::pipe {

const std::vector<StageInfo>& stages() {
  static const std::vector<StageInfo> s{
      {"segmentation", "segment", "valvesph-segment", {}, false},
      {"particles", "particles", "valvesph-particles", {"segmentation"}, false},
      {"solver", "solve", "valvesph-solve", {"particles"}, true},
      {"metrics", "metrics", "valvesph-metrics", {"solver", "particles", "segmentation"}, false},
      {"report",
       "report",
       "valvesph-report",
       {"metrics", "solver", "particles", "segmentation"},
       false},
  };
  return s;
}

std::size_t stage_index(const std::string& name) {
  const auto& s = stages();
  std::string known;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (name == s[i].name || name == s[i].short_name) return i;
    known += (i ? ", " : "") + s[i].name;
  }
  VSPH_FAIL("stage '" << name << "' is not one of " << known);
}

fs::path stage_executable(const fs::path& bin_dir, const StageInfo& s) {
  fs::path p = bin_dir / s.tool;
  if (fs::is_regular_file(p) && ::access(p.c_str(), X_OK) == 0) return p;
  return {};
}

fs::path self_bin_dir() {
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  VSPH_CHECK(!ec, "/proc/self/exe: cannot find the driver's own folder (" << ec.message() << ")");
  return exe.parent_path();
}

}  // namespace vsph::pipe
