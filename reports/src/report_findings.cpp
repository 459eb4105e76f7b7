// Page one of the report: the scenario's key findings, each with value, unit, grade and the
// guideline it is graded against (only where the case offers what the grade needs), and the
// one picture that shows them.
#include <algorithm>
#include <cmath>

#include "report_sections.hpp"
#include "valvesph/reports/html.hpp"

namespace vsph::reports {

namespace {

struct Row {
  std::string id, title, result, grade, guideline;
  bool flagged = false;
};

struct Findings {
  const ReportBuild& b;
  std::vector<Row> rows;
  std::vector<std::pair<std::string, std::string>> absent;  // {finding, why}

  const Metric* ok(const std::string& name) const {
    const Metric* m = b.main.metrics.find(name);
    return m && m->status == "ok" && m->is_number() ? m : nullptr;
  }
  // Why a metric gives no value: the metrics stage's reason, or that it is not in metrics.json.
  std::string why(const std::string& name) const {
    const Metric* m = b.main.metrics.find(name);
    if (!m) return "metrics.json has no " + name + " (the metrics stage does not compute it)";
    if (m->status == "ok") return name + " is not a single number";
    return m->reason.empty() ? name + ": the metrics stage gave no reason" : m->reason;
  }
  std::string value(const Metric& m) const {
    return value_with_unit(m.value.get<double>(), m.unit);
  }

  // A guideline-graded finding: "none or mild MR" with "EROA 0.94 mm^2 (< 20 mm^2)".
  void graded(const std::string& id, const std::string& title, const std::string& abbrev,
              const std::string& name) {
    const Metric* m = ok(name);
    if (!m) return absent.push_back({title, why(name)});
    Row r{id, title, abbrev + " " + value(*m), "", ""};
    const auto& mf = b.main.metrics;
    const Applicability a = b.ctx.applicability();
    if (auto g = grade_metric(*m, mf.scenario, b.opt.mr_etiology, a)) {
      std::string core = g->band.substr(0, g->band.find(" ("));
      r.grade = html_escape(core);
      r.flagged = g->flagged;
      r.result += g->band_ref
                      ? " (" + html_escape(band_limits(*g->range, *g->band_ref, m->unit)) + ")"
                      : "";
      r.guideline = html_escape(g->range->source) + "<br><span class=\"note\">" +
                    html_escape(describe_range(*g->range)) + "</span>";
    } else if (std::string w = why_not_graded(*m, mf.scenario, b.opt.mr_etiology, a); !w.empty()) {
      r.grade = "not graded";
      r.guideline = html_escape(w);
    } else {
      r.grade = "no guideline grade";
    }
    rows.push_back(r);
  }

  // Values without a guideline grade, in one row ("mean 130 kPa; p95 663 kPa").
  void measured(const std::string& id, const std::string& title,
                const std::vector<std::pair<std::string, std::string>>& parts,
                const std::string& note = "") {
    std::string result, missing;
    for (const auto& [label, name] : parts) {
      if (const Metric* m = ok(name))
        result += (result.empty() ? "" : "; ") + (label.empty() ? "" : label + " ") + value(*m);
      else
        missing += (missing.empty() ? "" : "; ") + why(name);
    }
    if (result.empty()) return absent.push_back({title, missing});
    rows.push_back({id, title, html_escape(result), "no guideline grade", html_escape(note)});
  }

  void timings() {
    const Metric *c = ok("valve_closing_time"), *o = ok("valve_opening_time");
    if (!c && !o) return absent.push_back({"Valve closing and opening", why("valve_closing_time")});
    const double t0 = b.ctx.cycle_start.value_or(0), p = b.ctx.cycle_period.value_or(0);
    auto at = [&](const Metric& m) {
      double f = m.value.get<double>();
      return format_number(100 * f) + " % of the cycle" +
             (p > 0 ? " (t = " + format_number(t0 + f * p) + " s)" : "");
    };
    std::string r = (c ? "closes at " + at(*c) : "") + std::string(c && o ? "; " : "") +
                    (o ? "opens at " + at(*o) : "");
    rows.push_back({"timing", "Valve closing and opening", html_escape(r), "no guideline grade",
                    html_escape("orifice area below / above " +
                                std::string("the metrics stage's closed_area_fraction of its cycle "
                                            "maximum"))});
  }

  // Prolapse: a scallop beyond 2 mm into the atrium (echocardiographic criterion).
  void prolapse() {
    std::string result, beyond;
    for (const char* s : {"A1", "A2", "A3", "P1", "P2", "P3"})
      if (const Metric* m = ok(std::string("prolapse_height_") + s)) {
        double mm = convert_unit(m->value.get<double>(), m->unit, "mm").value_or(std::nan(""));
        result += (result.empty() ? "" : ", ") + std::string(s) + " " + value(*m);
        if (mm > 2.0) beyond += (beyond.empty() ? "" : ", ") + std::string(s);
      }
    if (result.empty()) return absent.push_back({"Prolapse by scallop", why("prolapse_height_P2")});
    Row r{"prolapse", "Prolapse by scallop", html_escape(result), "", ""};
    if (b.ctx.whole_cycle) {
      r.grade = beyond.empty() ? "no scallop beyond 2 mm" : "prolapse of " + beyond;
      r.flagged = !beyond.empty();
      r.guideline =
          "leaflet more than 2 mm beyond the saddle-shaped annulus into the atrium at peak systole"
          "<br><span class=\"note\">echocardiographic prolapse criterion (Freed et al. "
          "1999, N Engl J Med 341)</span>";
    } else {
      r.grade = "not graded";
      r.guideline = "the simulated window is shorter than a cardiac cycle (no peak systole)";
    }
    rows.push_back(r);
  }

  // Statistics per leaflet (scopes other than "all" and the Carpentier regions).
  void stress_per_leaflet() {
    std::vector<std::string> scopes;
    const std::string pre = "max_principal_stress_mean_";
    for (const auto& m : b.main.metrics.metrics)
      if (m.name.rfind(pre, 0) == 0) {
        std::string s = m.name.substr(pre.size());
        bool region = s.size() == 2 && (s[0] == 'A' || s[0] == 'P') && std::isdigit(s[1]);
        if (!region && s != "all") scopes.push_back(s);
      }
    if (scopes.empty())
      return absent.push_back({"Leaflet stress", why("max_principal_stress_mean_anterior")});
    for (const auto& s : scopes)
      measured("stress_" + s, "Max principal stress, " + s + " leaflet",
               {{"mean", pre + s}, {"p95", "max_principal_stress_p95_" + s}},
               "at peak systole; maximum principal Cauchy stress over the leaflet's particles");
  }

  // The mechanical leaflets' per-leaflet lists in one row ("opens 1: 0.03 s, 2: 0.03 s; ...").
  void leaflets() {
    const std::vector<std::pair<std::string, std::string>> parts{
        {"opens", "leaflet_opening_time"},
        {"fully open", "leaflet_fully_open_time"},
        {"closes", "leaflet_closing_time"},
        {"largest angle", "valve_opening_angle_max"}};
    std::string result, missing;
    for (const auto& [label, name] : parts) {
      const Metric* m = b.main.metrics.find(name);
      if (!m || m->status != "ok" || !m->value.is_array()) {
        missing += (missing.empty() ? "" : "; ") + why(name);
        continue;
      }
      std::string v;
      for (size_t i = 0; i < m->value.size(); ++i)
        if (m->value[i].is_number())
          v += (v.empty() ? "" : ", ") + std::to_string(i + 1) + ": " +
               value_with_unit(m->value[i].get<double>(), m->unit);
      result += (result.empty() ? "" : "; ") + label + " " + v;
    }
    const std::string title = "Leaflet opening and closing (per leaflet)";
    if (result.empty()) return absent.push_back({title, missing});
    rows.push_back({"leaflets", title, html_escape(result), "no guideline grade",
                    html_escape("times after the cycle start; open / closed: the angle beyond "
                                "the closed stop + the metrics stage's leaflet_open_fraction of "
                                "the stops' span, fully open: within it of the open stop")});
  }

  void outflow_split() {
    std::string result;
    for (const auto& m : b.main.metrics.metrics)
      if (m.name.rfind("outflow_share_", 0) == 0 && ok(m.name))
        result += (result.empty() ? "" : ", ") + m.name.substr(14) + " " + value(m);
    if (result.empty()) {
      const Metric* any = nullptr;
      for (const auto& m : b.main.metrics.metrics)
        if (m.name.rfind("outflow_share_", 0) == 0) any = &m;
      return absent.push_back(
          {"Outflow split", any ? why(any->name) : why("outflow_share_descending")});
    }
    rows.push_back({"outflow", "Outflow split", html_escape(result), "no guideline grade",
                    "share of the cycle's outflow volume per outlet"});
  }
};

}  // namespace

std::string value_with_unit(double v, const std::string& unit) {
  if (unit.empty() || unit == "1") return format_number(v);
  return format_number(v) + (unit == "%" ? "" : " ") + unit;
}

std::string findings_section(ReportBuild& b) {
  Findings f{b, {}, {}};
  const std::string& sc = b.main.metrics.scenario;
  std::string set;
  if (sc == "mitral_structural") {
    set = "mitral valve";
    f.graded("mr_grade", "Mitral regurgitation", "EROA", "regurgitant_orifice_area");
    f.measured("coaptation", "Coaptation length and height",
               {{"length along the free edge", "coaptation_length"},
                {"height along the valve axis", "coaptation_height"}},
               "at peak systole");
    f.prolapse();
    f.stress_per_leaflet();
    f.timings();
  } else if (sc == "aortic_fsi") {
    if (b.ctx.valve && b.ctx.valve_kind == "mechanical") {
      set = "mechanical aortic valve and aorta";
      f.graded("eoa", "Effective orifice area (continuity)", "EOA", "eoa_continuity");
      f.graded("eoa_gorlin", "Effective orifice area (Gorlin)", "EOA", "eoa_gorlin");
      f.graded("mean_gradient", "Mean transvalvular gradient", "mean", "pressure_drop_mean");
      f.measured("peak_gradient", "Peak transvalvular gradient",
                 {{"computed", "pressure_drop_peak"}, {"4 v^2", "bernoulli_pressure_drop"}},
                 "computed: upstream less downstream plane pressure; 4 v^2: simplified "
                 "Bernoulli of the peak jet velocity");
      f.graded("peak_velocity", "Peak jet velocity", "Vmax", "peak_jet_velocity");
      f.graded("dvi", "Doppler velocity index", "DVI", "doppler_velocity_index");
      f.graded("acceleration_time", "Acceleration time", "AT", "acceleration_time");
      f.graded("regurgitant_fraction", "Regurgitant fraction", "RF", "regurgitant_fraction");
      f.measured("backflow", "Closing and leakage volumes",
                 {{"closing", "closing_volume"},
                  {"leakage", "leakage_volume"},
                  {"forward", "forward_volume"}},
                 "backflow through the valve plane while the leaflets close, and after they "
                 "are closed (ISO 5840-2 terms)");
      f.leaflets();
      f.timings();
    } else if (b.ctx.valve) {
      set = "aortic valve and aorta";
      f.graded("eoa", "Effective orifice area", "EOA", "eoa_continuity");
      f.graded("mean_gradient", "Mean transvalvular gradient", "mean", "pressure_drop_mean");
      f.measured("peak_gradient", "Peak transvalvular gradient", {{"peak", "pressure_drop_peak"}});
      f.graded("peak_velocity", "Peak jet velocity", "Vmax", "peak_jet_velocity");
      f.measured("dvi", "Doppler velocity index", {{"DVI", "doppler_velocity_index"}});
      f.measured("regurgitant_fraction", "Regurgitant fraction", {{"RF", "regurgitant_fraction"}});
      f.timings();
    } else {
      set = "aorta (no valve in this case: no valve or stenosis finding)";
      f.measured("pressure_drop", "Pressure drop (upstream to downstream plane)",
                 {{"peak", "pressure_drop_peak"}, {"mean", "pressure_drop_mean"}});
    }
    f.outflow_split();
    f.measured("tawss_low_area", "Wall area at risk: low TAWSS (< 0.4 Pa)",
               {{"", "area_fraction_low_tawss_all"}}, "atherogenic below 0.4 Pa (Malek 1999)");
    f.measured("tawss_high_area", "Wall area at risk: high TAWSS (> 2.5 Pa)",
               {{"", "area_fraction_high_tawss_all"}}, "above the physiological 0.4-2.5 Pa");
    f.measured("osi_area", "Wall area at risk: high OSI (> 0.3)",
               {{"", "area_fraction_high_osi_all"}}, "disturbed flow above 0.3 (He & Ku 1996)");
    f.measured("ecap_area", "Wall area at risk: high ECAP (>= 1.38 1/Pa)",
               {{"", "area_fraction_high_ecap_all"}},
               "thrombogenic from 1.38 1/Pa (Di Achille et al. 2014)");
  }
  std::string s = "<section id=\"findings\" class=\"findings\"><h2>Findings</h2>";
  if (!b.ctx.whole_cycle)
    s += "<p class=\"window-note flagmark\" id=\"window-note\">" + b.ctx.window_note + "</p>";
  s += "<p class=\"note\">Key results for the " + html_escape(set) +
       "; grades only where a guideline gives one and the case offers what it needs. Details, "
       "curves and the appendix of what was not computed follow.</p>";
  if (!f.rows.empty()) {
    s += "<table class=\"findings\"><thead><tr><th>finding</th><th>result</th><th>grade</th>"
         "<th>graded against</th></tr></thead><tbody>";
    for (const auto& r : f.rows)
      s += "<tr class=\"finding" + std::string(r.flagged ? " flag" : "") + "\" data-finding=\"" +
           r.id + "\"><td><b>" + html_escape(r.title) + "</b></td><td>" + r.result + "</td><td>" +
           (r.flagged ? "<span class=\"flagmark\">&#9873; " : "<span>") + r.grade +
           "</span></td><td>" + r.guideline + "</td></tr>";
    s += "</tbody></table>";
  }
  if (sc == "aortic_fsi" && b.ctx.valve) s += paper_comparison(b);
  if (!f.absent.empty()) {
    s += "<p class=\"note\" id=\"findings-absent\">Not available for this case (why: see the "
         "appendix): ";
    for (size_t i = 0; i < f.absent.size(); ++i)
      s += (i ? "; " : "") + html_escape(f.absent[i].first);
    s += ".</p>";
  }
  for (const auto& [what, why] : f.absent) b.appendix.push_back({"finding: " + what, why});
  // The one picture: the mitral valve's stress (atrial view), the aortic valve's jet, else the
  // wall's TAWSS.
  const std::vector<std::string> key =
      sc == "mitral_structural" ? std::vector<std::string>{"valve_stress_1"}
      : b.ctx.valve
          ? std::vector<std::string>{"flow_velocity_plane", "valve_stress_1", "wall_tawss_1"}
          : std::vector<std::string>{"wall_tawss_1", "flow_velocity_plane"};
  for (const auto& name : key) {
    auto it = std::find_if(b.pictures.begin(), b.pictures.end(),
                           [&](const Picture& p) { return p.name == name && !p.png.empty(); });
    if (it == b.pictures.end()) continue;
    b.key_picture = name;
    s += "<div class=\"figs\">" + picture_figure(b, *it) + "</div>";
    break;
  }
  b.out.summary["findings"] = f.rows.size();
  b.out.summary["findings_absent"] = f.absent.size();
  return s + "</section>";
}

std::string appendix_section(ReportBuild& b) {
  const auto& mf = b.main.metrics;
  for (const auto& m : mf.metrics)
    if (m.status == "not_computed")
      b.appendix.push_back({"metric <code>" + html_escape(m.name) + "</code>",
                            m.reason.empty() ? "the metrics stage gave no reason" : m.reason});
  size_t not_computed = std::count_if(mf.metrics.begin(), mf.metrics.end(),
                                      [](const Metric& m) { return m.status == "not_computed"; });
  b.out.summary["metrics_not_computed"] = not_computed;
  if (not_computed)
    b.warnings.push_back(std::to_string(not_computed) +
                         " metric(s) not computed (see the appendix)");
  std::string s = "<h2 id=\"appendix\">Appendix: not computed, not shown, and why</h2>";
  if (b.appendix.empty()) return s + "<p>Nothing: every metric was computed and shown.</p>";
  s += "<ul class=\"appendix\">";
  for (const auto& [what, why] : b.appendix)
    s += "<li class=\"not-computed\">" +
         (what.rfind("metric <code>", 0) == 0 ? what : html_escape(what)) + ": " +
         html_escape(why) + "</li>";
  return s + "</ul>";
}

}  // namespace vsph::reports
