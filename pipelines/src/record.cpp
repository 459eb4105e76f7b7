#include "valvesph/pipelines/record.hpp"

#include "valvesph/core/atomic.hpp"
#include "valvesph/core/check.hpp"

namespace vsph::pipe {

json case_content(const json& raw) {
  json out = json::object();
  for (auto it = raw.begin(); it != raw.end(); ++it)
    if (it.key() != "description" && !it.key().starts_with("_")) out[it.key()] = it.value();
  return out;
}

std::optional<CaseRecord> CaseRecord::read(const fs::path& case_dir) {
  fs::path p = case_dir / "pipeline.json";
  if (!fs::exists(p)) return std::nullopt;
  VSPH_CHECK(fs::is_regular_file(p), p.string()
                                         << ": not a file (the driver's record of the case)");
  json j = read_json_file(p.string());
  CaseRecord r;
  try {
    r.case_id = j.at("case_id").get<std::string>();
    r.case_file = j.at("case_file").get<std::string>();
    for (const auto& [name, s] : j.at("stages").items()) {
      StageRecord sr;
      sr.outcome = s.at("outcome").get<std::string>();
      sr.error = s.value("error", "");
      sr.time = s.value("time", "");
      sr.wall_s = s.value("wall_s", 0.0);
      sr.log = s.value("log", "");
      sr.case_file = s.value("case_file", json());
      r.stages[name] = sr;
    }
  } catch (const json::exception& e) {
    VSPH_FAIL(p.string() << ": not a valid pipeline record (" << e.what() << ")");
  }
  return r;
}

void CaseRecord::write(const fs::path& case_dir) const {
  json st = json::object();
  for (const auto& [name, s] : stages)
    st[name] = {{"outcome", s.outcome}, {"error", s.error}, {"time", s.time},
                {"wall_s", s.wall_s},   {"log", s.log},     {"case_file", s.case_file}};
  json j{{"case_id", case_id}, {"case_file", case_file.string()}, {"stages", st}};
  write_file_atomic(case_dir / "pipeline.json", j.dump(2) + "\n");
}

}  // namespace vsph::pipe
