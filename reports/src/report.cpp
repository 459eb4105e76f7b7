#include "valvesph/reports/report.hpp"

#include "report_sections.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/core/manifest.hpp"
#include "valvesph/reports/html.hpp"

namespace vsph::reports {

namespace {

// The leaflet state at peak systole: from the metrics stage's fields.h5 (the same peak systole
// and stress as the metric values), else from the solver's results.h5 at the metrics stage's
// peak_systole_time.
void read_leaflets_state(ReportBuild& b) {
  const StageFolder& metrics = b.main.folders.at("metrics");
  const json& mcfg = metrics.manifest.config;
  double threshold_kpa = 50.0;  // the metrics stage's default (Rim et al. 2014)
  if (mcfg.contains("metrics") && mcfg["metrics"].is_object() &&
      mcfg["metrics"].value("contact_pressure_threshold", json()).is_number())
    threshold_kpa = mcfg["metrics"]["contact_pressure_threshold"].get<double>();
  std::string why_fields;
  if (auto f = leaflets_from_fields(metrics.dir / "fields.h5", threshold_kpa * 1e3, why_fields)) {
    b.leaflets = std::move(f);
    b.peak = StepChoice{0, b.leaflets->time,
                        "the metrics stage (fields.h5 at its peak systole; contact where the "
                        "contact pressure reaches " +
                            format_number(threshold_kpa) + " kPa)"};
    b.leaflet_source = "metrics/fields.h5";
    return;
  }
  const StageFolder* solver = b.main.stage("solver");
  if (!solver) {
    b.solver_note = why_fields + ", and no solver folder was given to the report (--in)";
    return;
  }
  fs::path r = solver->dir / "results.h5";
  if (!fs::exists(r)) {
    b.solver_note = why_fields + ", and the solver folder has no results.h5";
    return;
  }
  // Peak systole is the metrics stage's decision; the report does not choose again.
  const Metric* peak = b.main.metrics.find("peak_systole_time");
  if (!peak || !peak->is_number()) {
    b.solver_note = why_fields + ", and the metrics stage did not compute peak_systole_time" +
                    (peak && !peak->reason.empty() ? " (" + peak->reason + ")" : "");
    return;
  }
  try {
    const double t = peak->value.get<double>();
    b.peak = StepChoice{output_step_at(r, t), t, "the metrics stage, " + peak->definition};
    b.leaflets = read_leaflets(r, b.peak->step);
    b.leaflet_source = "solver/results.h5 output step " + std::to_string(b.peak->step);
  } catch (const Error& e) {
    b.peak.reset();
    b.solver_note = why_fields + ", and results.h5 has no usable leaflet state at peak systole (" +
                    e.what() + ")";
  }
}

std::string header(const ReportBuild& b) {
  const auto& mf = b.main.metrics;
  const Manifest& mm = b.main.folders.at("metrics").manifest;
  std::string versions;
  for (const auto& [stage, f] : b.main.folders)
    if (f.manifest.tool_version != mm.tool_version)
      versions = " (stages ran with different versions: see Provenance)";
  std::string s = "<h1>valvesph report: <span id=\"case-id\">" + html_escape(mf.case_id) +
                  "</span></h1><p class=\"meta\">Scenario <b>" + html_escape(mf.scenario) +
                  "</b> &middot; report " + html_escape(now_iso8601()) + " UTC &middot; metrics " +
                  html_escape(mm.end) + " &middot; valvesph " + html_escape(mm.tool_version) +
                  versions + " (<code>" + html_escape(mm.git_commit.substr(0, 12)) + "</code>)";
  if (mf.scenario == "mitral_structural")
    s += " &middot; EROA graded as " + html_escape(b.opt.mr_etiology) + " MR";
  s += "<br><span class=\"note\">Pseudonymous case id only; no file path of the machine "
       "appears in this report.</span></p>";
  return s;
}

std::string contents(const std::vector<std::pair<std::string, std::string>>& sections) {
  std::string s = "<p class=\"note contents\">Contents: ";
  for (size_t i = 0; i < sections.size(); ++i)
    s += (i ? " &middot; " : "") + std::string("<a href=\"#") + sections[i].first + "\">" +
         sections[i].second + "</a>";
  return s + "</p>";
}

// The folders whose absolute paths the report replaces by names: each case folder.
std::vector<std::pair<fs::path, std::string>> path_names(const ReportBuild& b) {
  std::vector<std::pair<fs::path, std::string>> n;
  auto add = [&](const CaseData& c, const std::string& prefix) {
    for (const auto& [stage, f] : c.folders) n.push_back({f.dir, prefix + stage});
    if (!c.folders.empty())
      n.push_back({c.folders.begin()->second.dir.parent_path(), prefix + "[case folder]"});
  };
  add(b.main, "");
  for (const auto& c : b.compared) add(c, c.metrics.case_id + ": ");
  n.push_back({b.opt.work_dir, "[scratch]"});
  return n;
}

}  // namespace

ReportOutput build_report(const CaseData& main, const std::vector<CaseData>& compared,
                          const ReportOptions& opt) {
  ReportBuild b{main, compared, opt};
  b.ctx = case_context(main);
  read_leaflets_state(b);
  if (b.leaflets) b.ctx.valve = true;  // a leaflets body is a valve
  render_report_pictures(b);
  // Page one: the findings (they take their picture); then the details; then the appendix.
  std::string findings = findings_section(b);
  std::string metrics = metrics_section(b);
  std::string curves = curves_section(b);
  std::string stress = stress_section(b);
  std::string pictures = pictures_section(b);
  std::string comparison = comparison_section(b);
  std::string provenance = provenance_section(b);
  std::string appendix = appendix_section(b);
  std::string warnings = warnings_section(b);
  std::vector<std::pair<std::string, std::string>> toc{{"findings", "findings"},
                                                       {"metrics", "metrics"}};
  if (!curves.empty()) toc.push_back({"curves", "curves"});
  if (!stress.empty()) toc.push_back({"stress", "stress"});
  if (!pictures.empty()) toc.push_back({"pictures", "pictures"});
  if (!comparison.empty()) toc.push_back({"comparison", "comparison"});
  toc.push_back({"provenance", "provenance"});
  toc.push_back({"appendix", "appendix"});
  if (!warnings.empty()) toc.push_back({"warnings", "warnings"});
  std::string body = header(b) + findings + "<div class=\"details\">" + contents(toc) + metrics +
                     curves + stress + pictures + comparison + provenance + appendix + warnings +
                     "</div>";
  const auto names = path_names(b);
  b.out.html = withhold_paths(html_page("valvesph report " + main.metrics.case_id, body), names);
  for (auto& [name, content] : b.out.figures)
    if (name.size() > 4 && name.substr(name.size() - 4) == ".svg")
      content = withhold_paths(content, names);
  if (!b.colour_ranges.empty()) b.out.figures["pictures.json"] = b.colour_ranges.dump(2) + "\n";
  b.out.summary["figures"] = b.out.figures.size();
  b.out.summary["compared_cases"] = compared.size();
  if (b.peak) b.out.summary["peak_systole_time_s"] = b.peak->time;
  b.out.summary["whole_cycle"] = b.ctx.whole_cycle;
  b.out.summary["valve"] = b.ctx.valve;
  return std::move(b.out);
}

}  // namespace vsph::reports
