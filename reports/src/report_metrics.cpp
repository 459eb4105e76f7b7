// Metric tables with units, guideline ranges and flags; the list of what is missing and why.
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
  std::vector<std::string> groups;
  for (const auto& m : mf.metrics)
    if (std::find(groups.begin(), groups.end(), m.group) == groups.end()) groups.push_back(m.group);
  std::string s =
      "<h2 id=\"metrics\">Metrics</h2><p class=\"note\">Every entry of metrics.json, "
      "grouped as the metrics stage grouped them. Reference ranges are shown where a "
      "guideline gives one; <span class=\"flagmark\">&#9873;</span> marks a value "
      "outside the normal range.</p>";
  int flagged = 0, graded = 0;
  for (const auto& g : groups) {
    s += "<h3>" + html_escape(g.empty() ? "ungrouped" : g) + "</h3>";
    s += "<table class=\"metrics\"><thead><tr><th>metric</th><th>value</th><th>unit</th>"
         "<th>at t [s]</th><th>reference range</th><th>grade</th><th>definition</th></tr></thead>"
         "<tbody>";
    for (const auto& m : mf.metrics) {
      if (m.group != g) continue;
      auto grade = grade_metric(m, mf.scenario, b.opt.mr_etiology);
      graded += grade.has_value();
      bool flag = grade && grade->flagged;
      flagged += flag;
      std::string value =
          m.status == "ok" ? format_value(m.value) : "<span class=\"missing\">not computed</span>";
      std::string ref = grade ? html_escape(grade->range_text) + "<br><span class=\"note\">" +
                                    html_escape(grade->range->source) + "</span>"
                              : "<span class=\"note\">no guideline range</span>";
      std::string gr =
          grade
              ? (flag ? "<span class=\"flagmark\">&#9873; " : "<span>") + html_escape(grade->band) +
                    "</span>"
              : (m.status == "ok" ? ""
                                  : html_escape(m.reason.empty() ? "reason not given" : m.reason));
      s += "<tr class=\"metric" + std::string(flag ? " flag" : "") + "\" data-metric=\"" +
           html_escape(m.name) + "\" data-unit=\"" + html_escape(m.unit) + "\" data-status=\"" +
           m.status + "\"><td><code>" + html_escape(m.name) + "</code></td><td class=\"num\">" +
           value + "</td><td>" + unit_cell(m.unit) + "</td><td class=\"num\">" + time_cell(m) +
           "</td><td>" + ref + "</td><td>" + gr + "</td><td>" + html_escape(m.definition) +
           (m.region.empty()
                ? ""
                : " <span class=\"note\">(in region " + html_escape(m.region) + ")</span>") +
           "</td></tr>";
    }
    s += "</tbody></table>";
  }
  if (mf.metrics.empty()) s += "<p class=\"missing\">metrics.json holds no metrics.</p>";
  b.out.summary["metrics"] = mf.metrics.size();
  b.out.summary["metrics_graded"] = graded;
  b.out.summary["metrics_flagged"] = flagged;
  if (flagged)
    b.warnings.push_back(std::to_string(flagged) +
                         " metric(s) outside the guideline's normal range (flagged in the tables)");
  return s;
}

std::string missing_section(ReportBuild& b) {
  const auto& mf = b.main.metrics;
  std::vector<std::vector<std::string>> rows;
  for (const auto& m : mf.metrics)
    if (m.status == "not_computed")
      rows.push_back(
          {"<code>" + html_escape(m.name) + "</code>", html_escape(m.group),
           html_escape(m.reason.empty() ? "the metrics stage gave no reason" : m.reason)});
  // Guideline quantities of this scenario that no metric in metrics.json provides.
  std::vector<std::string> absent;
  for (const auto& r : reference_ranges(b.opt.mr_etiology)) {
    if (r.scenario != mf.scenario) continue;
    bool found = false;
    for (const auto& m : mf.metrics) {
      std::string n = m.name;
      std::transform(n.begin(), n.end(), n.begin(), ::tolower);
      found = found || std::regex_search(n, std::regex(r.name_regex));
    }
    if (!found) absent.push_back(r.quantity);
  }
  b.out.summary["metrics_not_computed"] = rows.size();
  b.out.summary["guideline_quantities_absent"] = absent;
  std::string s = "<h2 id=\"missing\">Missing metrics</h2>";
  if (rows.empty() && absent.empty()) return s + "<p>None: every metric was computed.</p>";
  if (!rows.empty()) {
    s += "<p class=\"missing\">" + std::to_string(rows.size()) +
         " metric(s) were not computed; the metrics stage says why:</p>" +
         html_table({"metric", "group", "why not computed"}, rows, "missing-table");
    b.warnings.push_back(std::to_string(rows.size()) +
                         " metric(s) not computed (see Missing metrics)");
  }
  if (!absent.empty()) {
    s += "<p class=\"missing\">Guideline-graded quantities for this scenario that metrics.json "
         "does not contain (no metric matched, so no grade can be given): ";
    for (size_t i = 0; i < absent.size(); ++i) s += (i ? "; " : "") + html_escape(absent[i]);
    s += ".</p>";
  }
  return s;
}

}  // namespace vsph::reports
