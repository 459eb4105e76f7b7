#include "valvesph/reports/cohort.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "valvesph/core/atomic.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/core/csv.hpp"
#include "valvesph/core/manifest.hpp"
#include "valvesph/reports/case_data.hpp"
#include "valvesph/reports/html.hpp"
#include "valvesph/reports/reference_ranges.hpp"
#include "valvesph/reports/svg_plot.hpp"

namespace vsph::reports {

std::vector<CohortCase> collect_cohort(const fs::path& dir, const fs::path& skip) {
  VSPH_CHECK(fs::is_directory(dir), dir.string() << ": --cohort folder does not exist");
  std::vector<fs::path> subs;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_directory() && (skip.empty() || !fs::equivalent(e.path(), skip)))
      subs.push_back(e.path());
  std::sort(subs.begin(), subs.end());
  std::vector<CohortCase> out;
  for (const auto& d : subs) {
    bool any = false;
    for (const auto& s : report_input_stages()) any = any || fs::exists(d / s / "manifest.json");
    any = any || fs::exists(d / "report" / "manifest.json");
    if (!any) continue;
    CohortCase c{d.filename().string(), fs::absolute(d).lexically_normal(), {}, {}, {}};
    try {  // one case's unreadable files leave that case without metrics, not the cohort
      auto mm = Manifest::read(d / "metrics");
      if (!mm)
        c.missing = "no metrics stage folder";
      else if (mm->status != "ok")
        c.missing = "the metrics stage did not finish";
      else if (!fs::exists(d / "metrics" / "metrics.json"))
        c.missing = "metrics folder has no metrics.json";
      else {
        c.metrics = read_metrics_file(d / "metrics" / "metrics.json");
        c.case_id = c.metrics->case_id;
      }
    } catch (const Error& e) {
      c.metrics.reset();
      c.missing = e.what();
    }
    if (fs::exists(d / "report" / "report.html")) c.report = c.case_dir / "report" / "report.html";
    out.push_back(std::move(c));
  }
  VSPH_CHECK(!out.empty(), dir.string()
                               << ": no case output folders (OUT/<case_id>/<stage>/) found");
  return out;
}

namespace {

struct Column {
  std::string key, name, unit, group, definition;
};

// Wide columns in first-seen order: one per (measurement, unit, list index).
std::vector<Column> wide_columns(const std::vector<CohortCase>& cases,
                                 std::map<std::string, std::string>& units_of_name) {
  std::vector<Column> cols;
  std::map<std::string, size_t> seen;
  std::map<std::string, std::vector<std::string>> units;
  for (const auto& c : cases)
    if (c.metrics)
      for (const auto& m : c.metrics->metrics) {
        auto& u = units[m.name];
        if (std::find(u.begin(), u.end(), m.unit) == u.end()) u.push_back(m.unit);
      }
  auto col_name = [&](const Metric& m) {
    return units[m.name].size() > 1 ? m.name + " (" + m.unit + ")" : m.name;
  };
  for (const auto& c : cases) {
    if (!c.metrics) continue;
    for (const auto& m : c.metrics->metrics) {
      size_t n = m.value.is_array() ? m.value.size() : 1;
      for (size_t i = 0; i < n; ++i) {
        std::string key = col_name(m) + (m.value.is_array() ? "[" + std::to_string(i) + "]" : "");
        if (seen.count(key)) continue;
        seen[key] = cols.size();
        cols.push_back({key, m.name, m.unit, m.group, m.definition});
      }
      units_of_name[m.name] = col_name(m);
    }
  }
  return cols;
}

std::string cell(const json& v) { return v.is_number() ? csv_number(v.get<double>()) : ""; }

// The per-patient findings (report_findings.cpp) that are single numbers, per scenario; the
// outflow shares are added by prefix.
const std::vector<std::string>& finding_metrics(const std::string& scenario) {
  static const std::vector<std::string> mitral{"regurgitant_orifice_area",
                                               "coaptation_length",
                                               "coaptation_height",
                                               "max_principal_stress_mean_anterior",
                                               "max_principal_stress_p95_anterior",
                                               "max_principal_stress_mean_posterior",
                                               "max_principal_stress_p95_posterior",
                                               "valve_closing_time",
                                               "valve_opening_time"};
  static const std::vector<std::string> aortic{"eoa_continuity",
                                               "pressure_drop_mean",
                                               "pressure_drop_peak",
                                               "peak_jet_velocity",
                                               "area_fraction_low_tawss_all",
                                               "area_fraction_high_tawss_all",
                                               "area_fraction_high_ecap_all",
                                               "tawss_mean",
                                               "osi_mean",
                                               "ecap_mean"};
  static const std::vector<std::string> none;
  return scenario == "mitral_structural" ? mitral : scenario == "aortic_fsi" ? aortic : none;
}

// One plot per finding across the cases of each scenario, with the guideline's bands.
std::string cohort_plots(const std::vector<CohortCase>& cases, const std::string& mr) {
  std::string s;
  std::vector<std::string> scenarios;
  for (const auto& c : cases)
    if (c.metrics &&
        std::find(scenarios.begin(), scenarios.end(), c.metrics->scenario) == scenarios.end())
      scenarios.push_back(c.metrics->scenario);
  int plots = 0;
  for (const auto& sc : scenarios) {
    std::vector<const CohortCase*> of;
    for (const auto& c : cases)
      if (c.metrics && c.metrics->scenario == sc) of.push_back(&c);
    std::vector<std::string> names = finding_metrics(sc);
    for (const auto* c : of)
      for (const auto& m : c->metrics->metrics)
        if (m.name.rfind("outflow_share_", 0) == 0 &&
            std::find(names.begin(), names.end(), m.name) == names.end())
          names.push_back(m.name);
    for (const auto& name : names) {
      const Metric* first = nullptr;
      for (const auto* c : of)
        if (const Metric* m = c->metrics->find(name); m && m->status == "ok" && m->is_number()) {
          first = m;
          break;
        }
      if (!first) continue;
      DotPlot dp{name, "[" + (first->unit.empty() ? std::string("1") : first->unit) + "]", {}, {}};
      DotSeries values{"case value", {}};
      for (const auto* c : of) {
        dp.categories.push_back(c->case_id);
        const Metric* m = c->metrics->find(name);
        std::optional<double> v;
        if (m && m->status == "ok" && m->is_number())
          v = convert_unit(m->value.get<double>(), m->unit, first->unit);
        values.values.push_back(v.value_or(std::nan("")));
      }
      dp.series.push_back(values);
      std::string source;
      if (const ReferenceRange* r = matching_range(*first, sc, mr)) {
        for (const auto& b : r->bands) {
          auto lo = convert_unit(b.lo, r->unit, first->unit);
          auto hi = convert_unit(b.hi, r->unit, first->unit);
          if (lo && hi) dp.bands.push_back({*lo, *hi, b.label, b.flagged});
        }
        source = "; bands: " + r->quantity + " (" + r->source + ")";
      }
      s += "<figure class=\"plot\" data-cohort-plot=\"" + html_escape(name) + "\">" +
           svg_dot_plot(dp) + "<figcaption>" +
           html_escape(sc + ": " + name + ", " + first->definition) +
           html_escape(source.empty() ? "; no guideline band" : source) +
           ". A case without a dot has no computed value.</figcaption></figure>";
      ++plots;
    }
  }
  if (plots == 0) return "";
  return "<h2>Findings across patients</h2><div class=\"figs\">" + s + "</div>";
}

}  // namespace

void write_cohort(const std::vector<CohortCase>& cases, const fs::path& out_dir,
                  const std::string& mr) {
  StagingDir staging(fs::absolute(out_dir).lexically_normal());
  std::string longt = csv_line({"case_id", "scenario", "measurement", "index", "value", "unit",
                                "status", "time_s", "reason"}) +
                      "\n";
  for (const auto& c : cases) {
    if (!c.metrics) continue;
    for (const auto& m : c.metrics->metrics) {
      std::string t = m.time_s ? csv_number(*m.time_s) : "";
      if (m.value.is_array()) {
        for (size_t i = 0; i < m.value.size(); ++i)
          longt += csv_line({c.case_id, c.metrics->scenario, m.name, std::to_string(i),
                             cell(m.value[i]), m.unit, m.status, t, m.reason}) +
                   "\n";
      } else {
        longt += csv_line({c.case_id, c.metrics->scenario, m.name, "", cell(m.value), m.unit,
                           m.status, t, m.reason}) +
                 "\n";
      }
    }
  }
  std::map<std::string, std::string> col_of;
  auto cols = wide_columns(cases, col_of);
  std::vector<std::string> head{"case_id", "scenario"};
  for (const auto& c : cols) head.push_back(c.key);
  std::string wide = csv_line(head) + "\n";
  std::string unitst = csv_line({"column", "measurement", "unit", "group", "definition"}) + "\n";
  for (const auto& c : cols)
    unitst += csv_line({c.key, c.name, c.unit, c.group, c.definition}) + "\n";

  std::string rows;
  for (const auto& c : cases) {
    std::map<std::string, std::string> vals;
    int ok = 0, missing = 0, flagged = 0;
    if (c.metrics)
      for (const auto& m : c.metrics->metrics) {
        (m.status == "ok" ? ok : missing)++;
        auto g = grade_metric(m, c.metrics->scenario, mr);
        flagged += g && g->flagged;
        const std::string& base = col_of[m.name];
        if (m.value.is_array())
          for (size_t i = 0; i < m.value.size(); ++i)
            vals[base + "[" + std::to_string(i) + "]"] = cell(m.value[i]);
        else
          vals[base] = cell(m.value);
      }
    if (c.metrics) {
      std::vector<std::string> line{c.case_id, c.metrics->scenario};
      for (const auto& col : cols) line.push_back(vals.count(col.key) ? vals[col.key] : "");
      wide += csv_line(line) + "\n";
    }
    std::string link =
        c.report
            ? "<a href=\"" +
                  html_escape(c.report->lexically_relative(staging.final_dir()).generic_string()) +
                  "\">report</a>"
            : "<span class=\"missing\">no report</span>";
    rows += "<tr data-case=\"" + html_escape(c.case_id) + "\"><td>" + html_escape(c.case_id) +
            "</td><td>" + (c.metrics ? html_escape(c.metrics->scenario) : "") +
            "</td><td class=\"num\">" + (c.metrics ? std::to_string(ok) : "") +
            "</td><td class=\"num\">" + (c.metrics ? std::to_string(missing) : "") +
            "</td><td class=\"num\">" + (c.metrics ? std::to_string(flagged) : "") + "</td><td>" +
            link + "</td><td>" +
            (c.metrics ? "" : "<span class=\"missing\">" + html_escape(c.missing) + "</span>") +
            "</td></tr>";
  }
  std::string body =
      "<h1>valvesph cohort</h1><p>" + std::to_string(cases.size()) + " case(s); generated " +
      html_escape(now_iso8601()) +
      " UTC. Tables: <a href=\"cohort_long.csv\">long</a>, "
      "<a href=\"cohort_wide.csv\">wide</a>, <a href=\"cohort_units.csv\">units</a>.</p>"
      "<table class=\"cohort\"><thead><tr><th>case</th><th>scenario</th><th>metrics computed</th>"
      "<th>not computed</th><th>outside guideline range</th><th>report</th><th>note</th></tr>"
      "</thead><tbody>" +
      rows + "</tbody></table>" + cohort_plots(cases, mr);
  write_file_atomic(staging.dir() / "cohort_long.csv", longt);
  write_file_atomic(staging.dir() / "cohort_wide.csv", wide);
  write_file_atomic(staging.dir() / "cohort_units.csv", unitst);
  write_file_atomic(staging.dir() / "cohort.html", html_page("valvesph cohort", body));
  staging.commit();
}

}  // namespace vsph::reports
