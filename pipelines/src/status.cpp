#include "valvesph/pipelines/status.hpp"

#include <iomanip>
#include <sstream>

#include "valvesph/core/check.hpp"
#include "valvesph/core/hash.hpp"
#include "valvesph/core/manifest.hpp"
#include "valvesph/core/version.hpp"
#include "valvesph/pipelines/record.hpp"
#include "valvesph/pipelines/stages.hpp"

namespace vsph::pipe {

namespace {

// Why a finished stage no longer matches what it would run with now; empty if it matches.
// The stage's own skip rule is the authority; this repeats its checks from the driver's side
// (the configuration by comparing the case sections the stage recorded in its manifest).
std::string stale_reason(const Manifest& m, const StageInfo& s, const fs::path& case_dir,
                         const fs::path& case_file, const StageRecord* rec, const json* case_now) {
  if (m.status != "ok") return "last run " + m.status;
  if (m.tool_version != tool_version())
    return "built by " + m.tool_version + ", tools are now " + tool_version();
  for (const auto& [key, sha] : m.inputs) {
    const fs::path path = input_path(key, case_dir / s.name, case_file);
    if (!fs::is_regular_file(path)) return "input missing: " + path.string();
    if (sha256_file(path) != sha) return "input changed: " + path.string();
  }
  const fs::path dir = case_dir / s.name;
  for (const auto& [rel, sha] : m.outputs) {
    if (!fs::exists(dir / rel)) return "output missing: " + rel;
    if (sha256_file(dir / rel) != sha) return "output modified: " + rel;
  }
  if (case_now && rec && rec->case_file.is_object()) {
    for (const auto& [key, used] : m.config.items()) {
      json now = case_now->contains(key) ? (*case_now)[key] : json();
      json then = rec->case_file.contains(key) ? rec->case_file[key] : json();
      if (now != then) return "case file changed: " + key;
    }
  }
  return {};
}

std::string seconds(double s) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(1) << s << " s";
  return os.str();
}

}  // namespace

CaseStatus case_status(const fs::path& case_dir) {
  CaseStatus cs;
  cs.case_dir = case_dir;
  cs.case_id = case_dir.filename().string();
  std::optional<CaseRecord> rec;
  std::string record_error;
  try {
    rec = CaseRecord::read(case_dir);
  } catch (const Error& e) {
    record_error = e.what();
  }
  json case_now;
  std::string case_error;
  if (rec) {
    cs.case_file = rec->case_file;
    try {
      case_now = case_content(read_json_file(rec->case_file.string()));
    } catch (const Error& e) {
      case_error = e.what();
    }
  }
  std::string upstream;  // the first earlier stage that is not done
  for (const StageInfo& s : stages()) {
    StageStatus st;
    st.stage = s.name;
    const StageRecord* sr = nullptr;
    if (rec && rec->stages.count(s.name)) sr = &rec->stages.at(s.name);
    std::optional<Manifest> m;
    std::string manifest_error;
    try {
      m = Manifest::read(case_dir / s.name);
    } catch (const Error& e) {
      manifest_error = e.what();
    }
    if (sr && sr->outcome == "failed" && (!m || m->end <= sr->time)) {
      st.state = "failed";
      st.detail = sr->error + (sr->log.empty() ? "" : " (log: " + sr->log + ")");
    } else if (!manifest_error.empty()) {
      st.state = "stale";
      st.detail = "manifest unreadable: " + manifest_error;
    } else if (!m) {
      bool na = sr && sr->outcome == "not_available";
      st.state = na ? "not_available" : "missing";
      st.detail = na ? sr->error : "";
    } else {
      std::string why;
      if (!case_error.empty()) {
        why = "case file unreadable: " + case_error;
      } else {
        why = stale_reason(*m, s, case_dir, cs.case_file, sr, rec ? &case_now : nullptr);
      }
      if (why.empty() && !upstream.empty()) why = "upstream stage " + upstream + " is not done";
      st.state = why.empty() ? "done" : "stale";
      st.detail = why.empty() ? m->end + ", " + seconds(m->wall_s) : why;
      if (why.empty() && !rec)
        st.detail += " (configuration not compared: no pipeline.json, not run by valvesph)";
    }
    if (!record_error.empty() && st.state == "done") st.detail += " (" + record_error + ")";
    if (st.state != "done" && upstream.empty()) upstream = s.name;
    cs.stages.push_back(st);
  }
  return cs;
}

std::vector<CaseStatus> tree_status(const fs::path& out_root) {
  VSPH_CHECK(fs::exists(out_root), out_root.string() << ": output folder does not exist");
  VSPH_CHECK(fs::is_directory(out_root),
             out_root.string() << ": not a folder (status takes the --out folder of run or batch)");
  std::vector<fs::path> dirs;
  for (const auto& e : fs::directory_iterator(out_root)) {
    if (!e.is_directory()) continue;
    bool is_case = fs::exists(e.path() / "pipeline.json");
    for (const StageInfo& s : stages()) is_case = is_case || fs::is_directory(e.path() / s.name);
    if (is_case) dirs.push_back(e.path());
  }
  std::sort(dirs.begin(), dirs.end());
  std::vector<CaseStatus> out;
  for (const auto& d : dirs) out.push_back(case_status(d));
  return out;
}

std::string format_status(const std::vector<CaseStatus>& cases) {
  std::ostringstream os;
  for (const auto& c : cases) {
    os << c.case_id;
    if (!c.case_file.empty()) os << "  (" << c.case_file.string() << ")";
    os << "\n";
    for (const auto& s : c.stages) {
      os << "  " << std::left << std::setw(14) << s.stage << std::setw(15) << s.state << s.detail
         << "\n";
    }
  }
  if (cases.empty()) os << "no cases found\n";
  return os.str();
}

}  // namespace vsph::pipe
