// Provenance and quality: stage versions and wall times, inputs with SHA-256 (named without
// their outside paths), resolved configuration, solver health and warnings.
#include <fstream>
#include <regex>

#include "report_sections.hpp"
#include "valvesph/reports/html.hpp"

namespace vsph::reports {

namespace {

// An input shown by stage folder and relative path; outside files only by kind.
std::string input_name(const ReportBuild& b, const std::string& path, int& outside) {
  fs::path p(path);
  for (const auto& [stage, f] : b.main.folders) {
    auto rel = p.lexically_relative(f.dir);
    if (!rel.empty() && *rel.begin() != "..") return stage + "/" + rel.generic_string();
    // Inputs recorded by earlier runs point into sibling stage folders of the same case.
    auto rel2 = p.lexically_relative(f.dir.parent_path());
    if (!rel2.empty() && *rel2.begin() != "..") return rel2.generic_string();
  }
  for (const auto& c : b.compared)
    for (const auto& [stage, f] : c.folders) {
      auto rel = p.lexically_relative(f.dir);
      if (!rel.empty() && *rel.begin() != "..")
        return "compared " + c.metrics.case_id + ": " + stage + "/" + rel.generic_string();
    }
  std::string ext = p.extension().string();
  if (ext == ".gz") ext = p.stem().extension().string() + ext;
  return "case input file " + std::to_string(++outside) + " (" +
         (ext.empty() ? "no extension" : ext) + "; path withheld)";
}

std::vector<std::string> log_warnings(const fs::path& log) {
  std::vector<std::string> out;
  std::ifstream in(log);
  std::string line;
  while (std::getline(in, line))
    if (line.find("[warn]") != std::string::npos || line.find("[error]") != std::string::npos)
      out.push_back(line);
  return out;
}

}  // namespace

std::string provenance_section(ReportBuild& b) {
  std::string s = "<h2 id=\"provenance\">Provenance</h2>";
  std::vector<std::vector<std::string>> rows;
  for (const auto& stage : report_input_stages()) {
    const StageFolder* f = b.main.stage(stage);
    if (!f) {
      rows.push_back(
          {stage, "<span class=\"note\">folder not given to the report</span>", "", "", "", ""});
      continue;
    }
    const Manifest& m = f->manifest;
    rows.push_back({stage, html_escape(m.tool_version),
                    "<code>" + html_escape(m.git_commit) + "</code>", html_escape(m.start),
                    format_number(m.wall_s), html_escape(m.status)});
  }
  rows.push_back({"report", html_escape(b.opt.tool_version),
                  "<code>" + html_escape(b.opt.git_commit) + "</code>", "this run", "", ""});
  s += html_table(
      {"stage", "valvesph version", "commit", "started (UTC)", "wall time [s]", "status"}, rows,
      "stages");

  int outside = 0;
  std::vector<std::vector<std::string>> in_rows;
  for (const auto& stage : report_input_stages()) {
    const StageFolder* f = b.main.stage(stage);
    if (!f) continue;
    for (const auto& [path, sha] : f->manifest.inputs)
      in_rows.push_back(
          {stage, html_escape(input_name(b, path, outside)), "<code>" + sha + "</code>"});
  }
  s += "<h3>Inputs of each stage</h3>";
  s += in_rows.empty() ? "<p>No stage recorded input files.</p>"
                       : html_table({"read by", "file", "SHA-256"}, in_rows, "inputs");

  s += "<h3>Resolved configuration</h3><p class=\"note\">As each stage recorded it in its "
       "manifest; file paths are withheld.</p>";
  for (const auto& stage : report_input_stages())
    if (const StageFolder* f = b.main.stage(stage))
      s += "<details><summary>" + stage + " (config hash <code>" +
           html_escape(f->manifest.config_hash.substr(0, 12)) + "</code>)</summary><pre>" +
           html_escape(redact_paths(f->manifest.config).dump(2)) + "</pre></details>";
  s += "<details><summary>report</summary><pre>" +
       html_escape(redact_paths(b.opt.report_config).dump(2)) + "</pre></details>";

  s += "<h3>Solver health</h3>";
  const StageFolder* solver = b.main.stage("solver");
  if (!solver) {
    s += "<p class=\"missing\">Not reported: no solver folder was given to the report.</p>";
  } else {
    const json& sum = solver->manifest.summary;
    const std::vector<std::pair<std::string, std::string>> checks{
        {"mass balance", "mass"},
        {"largest penetration", "penetration"},
        {"energy", "energy"},
        {"steps", "step"}};
    std::vector<std::vector<std::string>> hr;
    for (const auto& [label, key] : checks) {
      std::string found;
      for (auto it = sum.begin(); it != sum.end(); ++it)
        if (it.key().find(key) != std::string::npos)
          found += (found.empty() ? "" : "<br>") + std::string("<code>") + html_escape(it.key()) +
                   "</code> = " +
                   (it->is_number() ? format_number(it->get<double>()) : html_escape(it->dump()));
      hr.push_back({label, found.empty() ? "<span class=\"missing\">not reported</span>" : found});
    }
    s += html_table({"check", "solver manifest summary"}, hr, "health");
  }
  return s;
}

std::string warnings_section(ReportBuild& b) {
  for (const auto& stage : report_input_stages()) {
    const StageFolder* f = b.main.stage(stage);
    if (!f) continue;
    for (const auto& w : log_warnings(f->dir / "log.txt"))
      b.warnings.push_back(stage + " log: " + w);
    auto it = f->manifest.summary.find("warnings");
    if (it != f->manifest.summary.end() && it->is_array())
      for (const auto& w : *it)
        b.warnings.push_back(stage + ": " + (w.is_string() ? w.get<std::string>() : w.dump()));
  }
  b.out.summary["warnings"] = b.warnings.size();
  std::string s = "<h2 id=\"warnings\">Warnings</h2>";
  if (b.warnings.empty()) return s + "<p>None.</p>";
  s += "<ul class=\"warnings\">";
  for (const auto& w : b.warnings) s += "<li>" + html_escape(w) + "</li>";
  return s + "</ul>";
}

}  // namespace vsph::reports
