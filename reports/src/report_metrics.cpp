// Metric tables (computed metrics) with units, guideline ranges where they apply, and flags.
#include <algorithm>
#include <regex>
#include <set>

#include "report_sections.hpp"
#include "valvesph/reports/html.hpp"
#include "valvesph/reports/reference_ranges.hpp"

namespace vsph::reports {

namespace {

std::string unit_cell(const std::string& u) {
  return u.empty() || u == "1" ? "1 (dimensionless)" : html_escape(u);
}

// The time of a value, or the window a time integral covers.
std::string time_cell(const Metric& m) {
  if (m.time_s) return format_number(*m.time_s);
  if (m.window_s)
    return format_number(m.window_s->first) + "&ndash;" + format_number(m.window_s->second);
  return "";
}

}  // namespace

std::string metrics_section(ReportBuild& b) {
  const auto& mf = b.main.metrics;
  const Applicability a = b.ctx.applicability();
  std::vector<std::string> groups;
  for (const auto& m : mf.metrics)
    if (m.status == "ok" && std::find(groups.begin(), groups.end(), m.group) == groups.end())
      groups.push_back(m.group);
  std::string s =
      "<h2 id=\"metrics\">Details: computed metrics</h2><p class=\"note\">Every computed entry "
      "of metrics.json, grouped as the metrics stage grouped them (what was not computed is in "
      "the appendix). A grade is shown where a guideline gives one and the case offers what it "
      "needs; <span class=\"flagmark\">&#9873;</span> marks a value outside the normal range.</p>";
  int flagged = 0, graded = 0;
  for (const auto& g : groups) {
    s += "<h3>" + html_escape(g.empty() ? "ungrouped" : g) + "</h3>";
    s += "<table class=\"metrics\"><thead><tr><th>metric</th><th>value</th><th>unit</th>"
         "<th>at t [s]</th><th>reference range</th><th>grade</th><th>definition</th></tr></thead>"
         "<tbody>";
    for (const auto& m : mf.metrics) {
      if (m.group != g || m.status != "ok") continue;
      auto grade = grade_metric(m, mf.scenario, b.opt.mr_etiology, a);
      graded += grade.has_value();
      bool flag = grade && grade->flagged;
      flagged += flag;
      std::string ref, gr;
      if (grade) {
        ref = html_escape(grade->range_text) + "<br><span class=\"note\">" +
              html_escape(grade->range->source) + "</span>";
        gr = (flag ? "<span class=\"flagmark\">&#9873; " : "<span>") + html_escape(grade->band) +
             "</span>";
      } else if (std::string w = why_not_graded(m, mf.scenario, b.opt.mr_etiology, a); !w.empty()) {
        gr = "<span class=\"note\">not graded: " + html_escape(w) + "</span>";
      }
      s += "<tr class=\"metric" + std::string(flag ? " flag" : "") + "\" data-metric=\"" +
           html_escape(m.name) + "\" data-unit=\"" + html_escape(m.unit) + "\" data-status=\"" +
           m.status + "\"><td><code>" + html_escape(m.name) + "</code></td><td class=\"num\">" +
           format_value(m.value) + "</td><td>" + unit_cell(m.unit) + "</td><td class=\"num\">" +
           time_cell(m) + "</td><td>" + ref + "</td><td>" + gr + "</td><td>" +
           html_escape(m.definition) +
           (m.region.empty()
                ? ""
                : " <span class=\"note\">(in region " + html_escape(m.region) + ")</span>") +
           "</td></tr>";
    }
    s += "</tbody></table>";
  }
  if (groups.empty()) s += "<p class=\"missing\">metrics.json holds no computed metric.</p>";
  b.out.summary["metrics"] = mf.metrics.size();
  b.out.summary["metrics_graded"] = graded;
  b.out.summary["metrics_flagged"] = flagged;
  if (flagged)
    b.warnings.push_back(std::to_string(flagged) +
                         " metric(s) outside the guideline's normal range (flagged in the tables)");
  // Guideline quantities of this scenario that no metric in metrics.json provides.
  std::vector<std::string> absent;
  for (const auto& r : reference_ranges(b.opt.mr_etiology)) {
    if (!range_applies(r, mf.scenario, a)) continue;
    bool found = false;
    for (const auto& m : mf.metrics) {
      std::string n = m.name;
      std::transform(n.begin(), n.end(), n.begin(), ::tolower);
      found = found || std::regex_search(n, std::regex(r.name_regex));
    }
    if (!found) {
      absent.push_back(r.quantity);
      b.appendix.push_back({"guideline quantity " + r.quantity,
                            "no metric in metrics.json provides it, so no grade can be given"});
    }
  }
  b.out.summary["guideline_quantities_absent"] = absent;
  return s;
}

}  // namespace vsph::reports
