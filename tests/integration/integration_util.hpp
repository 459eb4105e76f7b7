// Helpers for the pipeline integration tests: manifests of a case, a copy of the examples.
#pragma once
#include <chrono>
#include <functional>
#include <map>
#include <thread>

#include "pipeline_test_util.hpp"
#include "valvesph/core/manifest.hpp"

namespace vsph::pipe::test {

/// stage -> manifest.json text for one case folder ("" where absent).
inline std::map<std::string, std::string> manifests(const fs::path& case_dir) {
  std::map<std::string, std::string> m;
  for (const auto& s : stages()) m[s.name] = read_text(case_dir / s.name / "manifest.json");
  return m;
}

inline std::string start_of(const std::string& manifest_text) {
  return json::parse(manifest_text).value("start", "");
}

/// The stages whose manifest changed between two snapshots.
inline std::vector<std::string> changed(const std::map<std::string, std::string>& a,
                                        const std::map<std::string, std::string>& b) {
  std::vector<std::string> v;
  for (const auto& s : stages())
    if (a.at(s.name) != b.at(s.name)) v.push_back(s.name);
  return v;
}

/// Manifest start times have one-second resolution: let the clock move on before a rerun.
inline void next_second() { std::this_thread::sleep_for(std::chrono::milliseconds(1100)); }

/// A copy of examples/{cohort,mitral_phantom,aorta_phantom} under DIR/examples.
inline fs::path copy_examples(const fs::path& dir) {
  fs::path ex = dir / "examples";
  fs::create_directories(ex);
  for (const char* d : {"cohort", "mitral_phantom", "aorta_phantom"})
    fs::copy(fs::path(VALVESPH_SOURCE_DIR) / "examples" / d, ex / d, fs::copy_options::recursive);
  return ex;
}

inline void edit_json(const fs::path& f, const std::function<void(json&)>& edit) {
  json j = json::parse(read_text(f));
  edit(j);
  std::ofstream(f) << j.dump(2);
}

}  // namespace vsph::pipe::test
