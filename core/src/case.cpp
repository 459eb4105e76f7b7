#include "valvesph/core/case.hpp"

#include <regex>

#include "valvesph/core/check.hpp"

namespace vsph {

const std::vector<std::string>& case_sections() {
  static const std::vector<std::string> s{"inputs",  "segmentation", "particles", "solver",
                                          "metrics", "report",       "pipeline"};
  return s;
}

fs::path Case::resolve(const std::string& path) const {
  fs::path p(path);
  if (p.is_relative()) p = file.parent_path() / p;
  return p.lexically_normal();
}

const json& Case::section(const std::string& name) const {
  static const json null_json;
  auto it = raw.find(name);
  return it == raw.end() ? null_json : *it;
}

Config Case::config(const std::string& name, const Schema& schema) const {
  try {
    return schema.load(section(name), name);
  } catch (const Error& e) {
    throw Error(file.string() + ": " + e.what());
  }
}

Case load_case(const fs::path& file) {
  Case c;
  c.file = fs::absolute(file).lexically_normal();
  VSPH_CHECK(fs::is_regular_file(c.file), c.file.string() << ": case file does not exist");
  c.raw = read_json_file(c.file.string());
  const std::string f = c.file.string();
  VSPH_CHECK(c.raw.is_object(), f << ": a case file must hold a JSON object");
  for (auto it = c.raw.begin(); it != c.raw.end(); ++it) {
    const std::string& k = it.key();
    if (k == "id" || k == "scenario" || (!k.empty() && k[0] == '_')) continue;
    if (k == "description") {
      VSPH_CHECK(it->is_string(), f << ": description: expected a string");
      continue;
    }
    bool known = false;
    for (const auto& s : case_sections()) known = known || s == k;
    VSPH_CHECK(known, f << ": " << k << ": unknown key");
    VSPH_CHECK(it->is_object(), f << ": " << k << ": expected an object");
  }
  VSPH_CHECK(c.raw.contains("id") && c.raw["id"].is_string(), f << ": id: required string");
  c.id = c.raw["id"].get<std::string>();
  VSPH_CHECK(std::regex_match(c.id, std::regex("[A-Za-z0-9_-]{1,64}")),
             f << ": id: '" << c.id << "' must be 1-64 letters, digits, '_' or '-'");
  VSPH_CHECK(c.raw.contains("scenario") && c.raw["scenario"].is_string(),
             f << ": scenario: required string");
  c.scenario = c.raw["scenario"].get<std::string>();
  // which scenarios exist is the stages' to say (StageSpec::scenarios), not the case reader's
  VSPH_CHECK(std::regex_match(c.scenario, std::regex("[a-z][a-z0-9_]{0,63}")),
             f << ": scenario: '" << c.scenario << "' is not a scenario name (lower case, "
               << "digits, '_')");
  return c;
}

}  // namespace vsph
