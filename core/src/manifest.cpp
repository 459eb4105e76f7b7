#include "valvesph/core/manifest.hpp"

#include <ctime>
#include <iomanip>
#include <sstream>

#include "valvesph/core/atomic.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/core/hash.hpp"

namespace vsph {

json Manifest::to_json() const {
  return json{{"stage", stage},           {"tool_version", tool_version},
              {"git_commit", git_commit}, {"inputs", inputs},
              {"config", config},         {"config_hash", config_hash},
              {"start", start},           {"end", end},
              {"wall_s", wall_s},         {"status", status},
              {"error", error},           {"outputs", outputs},
              {"summary", summary}};
}

Manifest Manifest::from_json(const json& j, const std::string& where) {
  Manifest m;
  try {
    m.stage = j.at("stage").get<std::string>();
    m.tool_version = j.at("tool_version").get<std::string>();
    m.git_commit = j.value("git_commit", "");
    m.inputs = j.at("inputs").get<std::map<std::string, std::string>>();
    m.config = j.at("config");
    m.config_hash = j.at("config_hash").get<std::string>();
    m.start = j.value("start", "");
    m.end = j.value("end", "");
    m.wall_s = j.value("wall_s", 0.0);
    m.status = j.at("status").get<std::string>();
    m.error = j.value("error", "");
    m.outputs = j.at("outputs").get<std::map<std::string, std::string>>();
    m.summary = j.value("summary", json::object());
  } catch (const json::exception& e) {
    VSPH_FAIL(where << ": not a valid manifest (" << e.what() << ")");
  }
  return m;
}

std::optional<Manifest> Manifest::read(const fs::path& dir) {
  fs::path p = dir / "manifest.json";
  if (!fs::exists(p)) return std::nullopt;
  return from_json(read_json_file(p.string()), p.string());
}

void Manifest::write(const fs::path& dir) const {
  write_file_atomic(dir / "manifest.json", to_json().dump(2) + "\n");
}

std::string config_hash(const json& config) { return sha256_string(config.dump()); }

namespace {
constexpr const char* kCasePrefix = "case:";
}

std::string input_key(const fs::path& file, const fs::path& stage_dir, const fs::path& case_file,
                      bool from_stage) {
  const fs::path a = fs::absolute(file).lexically_normal();
  const fs::path base = from_stage ? fs::absolute(stage_dir).lexically_normal()
                                   : fs::absolute(case_file).lexically_normal().parent_path();
  const std::string rel = a.lexically_relative(base).generic_string();
  return from_stage ? rel : kCasePrefix + rel;
}

fs::path input_path(const std::string& key, const fs::path& stage_dir, const fs::path& case_file) {
  const std::string prefix = kCasePrefix;
  if (key.rfind(prefix, 0) == 0)
    return (fs::absolute(case_file).parent_path() / key.substr(prefix.size())).lexically_normal();
  return (fs::absolute(stage_dir) / key).lexically_normal();
}

std::map<std::string, std::string> hash_inputs(const std::vector<InputFile>& files) {
  std::map<std::string, std::string> out;
  for (const InputFile& f : files) {
    VSPH_CHECK(fs::is_regular_file(f.path), f.path.string() << ": input file does not exist");
    out[f.key] = sha256_file(f.path);
  }
  return out;
}

std::map<std::string, std::string> hash_outputs(const fs::path& dir) {
  std::map<std::string, std::string> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    fs::path rel = fs::relative(e.path(), dir);
    if (rel == "manifest.json") continue;
    out[rel.generic_string()] = sha256_file(e.path());
  }
  return out;
}

std::string identity_mismatch(const Manifest& m, const std::string& tool_version,
                              const json& config,
                              const std::map<std::string, std::string>& inputs) {
  if (m.tool_version != tool_version)
    return "tool version changed (" + m.tool_version + " -> " + tool_version + ")";
  if (m.config_hash != config_hash(config)) return "configuration changed";
  if (m.inputs == inputs) return {};
  for (const auto& [key, sha] : inputs) {
    auto it = m.inputs.find(key);
    if (it == m.inputs.end()) return "new input " + key;
    if (it->second != sha) return "input changed: " + key;
  }
  return "inputs changed";
}

SkipDecision decide_skip(const fs::path& stage_dir, const std::string& tool_version,
                         const json& config, const std::map<std::string, std::string>& inputs) {
  std::optional<Manifest> m;
  try {
    m = Manifest::read(stage_dir);
  } catch (const Error& e) {
    return {false, std::string("manifest unreadable: ") + e.what()};
  }
  if (!m) return {false, "no manifest"};
  if (m->status != "ok") return {false, "last run " + m->status};
  if (std::string why = identity_mismatch(*m, tool_version, config, inputs); !why.empty())
    return {false, why};
  for (const auto& [rel, sha] : m->outputs) {
    fs::path p = stage_dir / rel;
    if (!fs::exists(p)) return {false, "output missing: " + rel};
    if (sha256_file(p) != sha) return {false, "output modified: " + rel};
  }
  return {true, "up to date"};
}

std::string now_iso8601() {
  std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  std::ostringstream os;
  os << std::put_time(&tm, "%Y-%m-%dT%H:%M:%SZ");
  return os.str();
}

}  // namespace vsph
