// Helpers shared by the pipeline unit and integration tests: temporary folders, a bin folder of
// fake stages (valvesph_fake_stage linked under each stage's name), case files, shell calls.
#pragma once
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "valvesph/core/config.hpp"
#include "valvesph/pipelines/record.hpp"
#include "valvesph/pipelines/stages.hpp"

namespace vsph::pipe::test {

namespace fs = std::filesystem;

inline fs::path fresh_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("vsph_pipe_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// DIR/bin with every stage executable except those in `absent`, all the fake stage.
inline fs::path fake_bin(const fs::path& dir, const std::set<std::string>& absent = {}) {
  fs::path bin = dir / "bin";
  fs::create_directories(bin);
  for (const auto& s : stages())
    if (!absent.count(s.name))
      fs::create_symlink(fs::path(VALVESPH_BIN_DIR) / "valvesph_fake_stage", bin / s.tool);
  return bin;
}

inline std::string driver() { return std::string(VALVESPH_BIN_DIR) + "/valvesph"; }

struct Shell {
  int rc = -1;
  std::string out;  // stdout and stderr together
};

inline Shell sh(const std::string& cmd) {
  Shell r;
  FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return r;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) r.out.append(buf, n);
  int st = ::pclose(p);
  r.rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

inline std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

/// Writes DIR/<id>.json: a case with the given stage sections (fake stage parameters).
inline fs::path write_case(const fs::path& dir, const std::string& id, const json& sections = {},
                           const std::string& scenario = "mitral_structural") {
  json c{{"id", id}, {"scenario", scenario}, {"inputs", {{"phantom", "mitral"}}}};
  if (sections.is_object())
    for (auto it = sections.begin(); it != sections.end(); ++it) c[it.key()] = it.value();
  fs::path f = dir / (id + ".json");
  std::ofstream(f) << c.dump(2);
  return f;
}

inline std::string read_text(const fs::path& f) {
  std::ifstream in(f);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// What pipeline.json says the driver last did with a stage ("" if nothing).
inline std::string outcome(const fs::path& case_dir, const std::string& stage) {
  auto r = CaseRecord::read(case_dir);
  if (!r || !r->stages.count(stage)) return "";
  return r->stages.at(stage).outcome;
}

}  // namespace vsph::pipe::test
