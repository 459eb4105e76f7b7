// Side-by-side comparison with other scenarios of the same patient (report.compare).
#include <map>
#include <set>

#include "report_sections.hpp"
#include "valvesph/core/units.hpp"
#include "valvesph/reports/html.hpp"
#include "valvesph/reports/reference_ranges.hpp"

namespace vsph::reports {

std::string comparison_section(ReportBuild& b) {
  if (b.compared.empty()) return "";
  const auto& mf = b.main.metrics;
  std::string s = "<h2 id=\"comparison\">Scenario comparison</h2><p>This case against " +
                  std::to_string(b.compared.size()) +
                  " other scenario(s) named in report.compare. Values of a compared case are "
                  "converted to this case's unit where the units differ; &ndash;: not computed "
                  "for that case (its report's appendix says why).</p>";
  std::vector<Applicability> of;
  for (const auto& c : b.compared) of.push_back(case_context(c).applicability());
  std::vector<std::string> head{"metric", "unit", html_escape(mf.case_id) + " (this case)"};
  for (const auto& c : b.compared) head.push_back(html_escape(c.metrics.case_id));
  std::vector<std::vector<std::string>> rows;
  for (const auto& m : mf.metrics) {
    std::vector<std::string> r{"<code>" + html_escape(m.name) + "</code>", html_escape(m.unit),
                               m.status == "ok" ? format_value(m.value) : "&ndash;"};
    for (size_t k = 0; k < b.compared.size(); ++k) {
      const CaseData& c = b.compared[k];
      const Metric* o = c.metrics.find(m.name);
      if (!o)
        r.push_back("<span class=\"note\">absent</span>");
      else if (o->status != "ok")
        r.push_back("&ndash;");
      else if (o->unit != m.unit && o->value.is_number() && units::known(o->unit) &&
               units::known(m.unit) &&
               units::lookup(o->unit).dimension == units::lookup(m.unit).dimension) {
        double v = units::convert(o->value.get<double>(), o->unit, m.unit);
        r.push_back(format_number(v));
      } else if (o->unit != m.unit) {
        r.push_back(format_value(o->value) + " " + html_escape(o->unit));
      } else {
        r.push_back(format_value(o->value));
      }
      auto g = o ? grade_metric(*o, c.metrics.scenario, b.opt.mr_etiology, of[k]) : std::nullopt;
      if (g && g->flagged) r.back() += " <span class=\"flagmark\">&#9873;</span>";
    }
    auto g = grade_metric(m, mf.scenario, b.opt.mr_etiology, b.ctx.applicability());
    if (g && g->flagged) r[2] += " <span class=\"flagmark\">&#9873;</span>";
    rows.push_back(r);
  }
  s += html_table(head, rows, "comparison");
  std::set<std::string> only_other;
  for (const auto& c : b.compared)
    for (const auto& m : c.metrics.metrics)
      if (!mf.find(m.name)) only_other.insert(m.name);
  if (!only_other.empty())
    s += "<p class=\"note\">" + std::to_string(only_other.size()) +
         " metric(s) exist only in compared cases and are not listed (this case's metrics.json "
         "lacks them).</p>";
  s += "<p class=\"note\">The curve plots above overlay the compared scenarios (dashed, dotted) "
       "where they share a panel and unit with this case.</p>";
  return s;
}

}  // namespace vsph::reports
