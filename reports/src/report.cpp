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
  std::string s =
      "<h1>valvesph report: " + html_escape(mf.case_id) + "</h1><table class=\"header\">";
  auto row = [&](const std::string& k, const std::string& v) {
    s += "<tr><td><b>" + k + "</b></td><td>" + v + "</td></tr>";
  };
  row("case (pseudonymous id)", "<span id=\"case-id\">" + html_escape(mf.case_id) + "</span>");
  row("scenario", html_escape(mf.scenario));
  row("report date (UTC)", html_escape(now_iso8601()));
  row("metrics computed (UTC)", html_escape(mm.end));
  row("valvesph version", html_escape(mm.tool_version) + versions);
  row("commit", "<code>" + html_escape(mm.git_commit) + "</code>");
  if (mf.scenario == "mitral_structural")
    row("EROA grading",
        html_escape(b.opt.mr_etiology) + " mitral regurgitation (report.mitral_regurgitation)");
  s += "</table><p class=\"note\">No identifying data: only the pseudonymous case id; input file "
       "paths are withheld.</p>";
  s += "<p class=\"note\">Contents: <a href=\"#metrics\">metrics</a> &middot; <a href=\"#missing\">"
       "missing</a> &middot; <a href=\"#curves\">curves</a> &middot; <a href=\"#stress\">stress</a>"
       " &middot; <a href=\"#pictures\">pictures</a>" +
       std::string(b.compared.empty() ? "" : " &middot; <a href=\"#comparison\">comparison</a>") +
       " &middot; <a href=\"#provenance\">provenance</a> &middot; <a "
       "href=\"#warnings\">warnings</a></p>";
  return s;
}

}  // namespace

ReportOutput build_report(const CaseData& main, const std::vector<CaseData>& compared,
                          const ReportOptions& opt) {
  ReportBuild b{main, compared, opt};
  read_leaflets_state(b);
  std::string metrics = metrics_section(b);
  std::string missing = missing_section(b);
  std::string curves = curves_section(b);
  std::string stress = stress_section(b);
  std::string pictures = pictures_section(b);
  std::string comparison = comparison_section(b);
  std::string provenance = provenance_section(b);
  std::string warnings = warnings_section(b);
  std::string body = header(b) + metrics + missing + curves + stress + pictures + comparison +
                     provenance + warnings;
  b.out.html = html_page("valvesph report " + main.metrics.case_id, body);
  b.out.summary["figures"] = b.out.figures.size();
  b.out.summary["compared_cases"] = compared.size();
  if (b.peak) b.out.summary["peak_systole_time_s"] = b.peak->time;
  return std::move(b.out);
}

}  // namespace vsph::reports
