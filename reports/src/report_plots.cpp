// SVG plots: curves.csv grouped into panels (with compared scenarios overlaid), the loading
// the solver recorded, and leaflet stress distributions at peak systole.
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "report_sections.hpp"
#include "valvesph/core/units.hpp"
#include "valvesph/reports/html.hpp"

namespace vsph::reports {

std::string curve_panel(const std::string& n) {
  auto has = [&](const char* k) { return n.find(k) != std::string::npos; };
  if (has("contact") || has("coaptation")) return "Leaflet contact over time";
  if (has("separation")) return "Leaflet separation over time (penetration check)";
  if (has("orifice") || has("eoa") || has("area")) return "Orifice area over time";
  if (has("velocity")) return "Jet velocity over time";
  if (has("opening") || has("angle") || has("gap") || has("coaptation"))
    return "Valve opening over time";
  if (has("flow")) return "Flow over time";
  if (has("drop") || has("gradient")) return "Pressure drop over time";
  if (has("pressure") || has("load")) return "Loading waveforms";
  if (has("stress")) return "Stress over time";
  return "Other curves";
}

std::string ReportBuild::svg_figure(const std::string& name, const std::string& svg,
                                    const std::string& caption) {
  out.figures[name + ".svg"] = svg;
  ++figure_count;
  return "<figure class=\"plot\">" + svg + "<figcaption>" + html_escape(caption) +
         "</figcaption></figure>";
}

namespace {

std::string slug(std::string s) {
  for (char& c : s) c = std::isalnum(static_cast<unsigned char>(c)) ? std::tolower(c) : '_';
  return s;
}

struct Panel {
  std::string title, unit;
  LinePlot plot;
  std::vector<std::string> series;
};

void add_curves(std::map<std::pair<std::string, std::string>, Panel>& panels, const Curves& c,
                const std::string& prefix, int style) {
  for (const auto& s : c.series) {
    auto key = std::make_pair(curve_panel(s.name), s.unit);
    Panel& p = panels[key];
    p.title = key.first, p.unit = key.second;
    p.plot.lines.push_back({prefix + s.name, c.time_s, s.values, style});
    if (style == 0) p.series.push_back(s.name);
  }
}

}  // namespace

// Peak systole for the plots' marker: the leaflet state's, else the metrics stage's.
static std::optional<double> peak_time(const ReportBuild& b) {
  if (b.peak) return b.peak->time;
  const Metric* m = b.main.metrics.find("peak_systole_time");
  if (m && m->status == "ok" && m->is_number() && b.ctx.whole_cycle) return m->value.get<double>();
  return std::nullopt;
}

std::string curves_section(ReportBuild& b) {
  std::string s = "<h2 id=\"curves\">Curves over " +
                  std::string(b.ctx.whole_cycle ? "the cycle" : "the simulated window") + "</h2>";
  const auto peak = peak_time(b);
  std::map<std::pair<std::string, std::string>, Panel> panels;
  if (b.main.curves) {
    add_curves(panels, *b.main.curves, "", 0);
    for (size_t k = 0; k < b.compared.size(); ++k)
      if (b.compared[k].curves)
        add_curves(panels, *b.compared[k].curves, b.compared[k].metrics.case_id + ": ", 1 + k % 2);
  } else {
    b.appendix.push_back({"curves of the metrics stage", b.main.curves_note});
  }
  size_t plotted = 0;
  for (auto& [key, p] : panels) {
    if (p.series.empty()) continue;  // only compared cases have it: shown in the comparison
    p.plot.title = p.title;
    p.plot.x_label = "time [s]";
    p.plot.y_label = p.unit.empty() ? "value" : "[" + p.unit + "]";
    if (peak) p.plot.markers.push_back({*peak, "peak systole"});
    std::string cap = p.title + " (" + (p.unit.empty() ? "dimensionless" : p.unit) + "): ";
    for (size_t i = 0; i < p.series.size(); ++i) cap += (i ? ", " : "") + p.series[i];
    if (!b.compared.empty()) cap += "; dashed and dotted lines: compared scenarios";
    s += b.svg_figure("curve_" + slug(p.title + "_" + p.unit), svg_line_plot(p.plot), cap);
    plotted += p.series.size();
  }
  b.out.summary["curves_plotted"] = plotted;

  // The loading the solver applied, from its per-step scalars.
  int solver_plots = 0;
  const StageFolder* solver = b.main.stage("solver");
  if (solver && fs::exists(solver->dir / "results.h5")) {
    std::vector<double> t;
    auto sc = step_scalars(solver->dir / "results.h5", &t);
    std::map<std::string, std::vector<double>> pressure, flow;
    for (size_t k = 0; k < sc.size(); ++k)
      for (auto it = sc[k].begin(); it != sc[k].end(); ++it) {
        const std::string& n = it.key();
        if (!it->is_number()) continue;
        bool is_p = n == "transvalvular_pressure" || n.rfind("pressure_", 0) == 0;
        bool is_q = n.rfind("flow_", 0) == 0;
        if (!is_p && !is_q) continue;
        auto& v = (is_p ? pressure : flow)[n];
        v.resize(sc.size(), std::nan(""));
        v[k] = is_p ? it->get<double>() / units::kMmHg : it->get<double>() * 1e6;
      }
    for (auto* group : {&pressure, &flow}) {
      if (group->empty()) continue;
      bool is_p = group == &pressure;
      LinePlot lp{is_p ? "Loading applied by the solver" : "Flow through the openings (solver)",
                  "time [s]",
                  is_p ? "[mmHg]" : "[mL/s]",
                  {},
                  {}};
      for (auto& [n, v] : *group) lp.lines.push_back({n, t, v, 0});
      if (peak) lp.markers.push_back({*peak, "peak systole"});
      s +=
          b.svg_figure(is_p ? "solver_loading" : "solver_flow", svg_line_plot(lp),
                       std::string(is_p ? "Pressures" : "Flows") +
                           " recorded by the solver at each output step (results.h5 step scalars)" +
                           (peak ? "; dashed line: peak systole." : "."));
      ++solver_plots;
    }
  }
  if (plotted == 0 && solver_plots == 0) return "";
  return s;
}

// Stress statistics the metrics stage reported per scope (<quantity>_<stat>_<scope>).
std::string stress_statistics(ReportBuild& b, const std::string& quantity,
                              const std::string& label) {
  const std::vector<std::string> stats{"mean", "median", "p95", "max"};
  std::vector<std::string> leaflet_scopes, region_scopes;
  std::map<std::string, std::map<std::string, double>> v;  // scope -> stat -> kPa
  for (const auto& m : b.main.metrics.metrics) {
    for (const auto& st : stats) {
      std::string pre = quantity + "_" + st + "_";
      if (m.name.rfind(pre, 0) != 0 || m.status != "ok" || !m.value.is_number()) continue;
      std::string scope = m.name.substr(pre.size());
      double x = m.value.get<double>();
      if (m.unit != "kPa") {
        if (!units::known(m.unit) || units::lookup(m.unit).dimension != "pressure") continue;
        x = units::convert(x, m.unit, "kPa");
      }
      bool region = scope.size() == 2 && (scope[0] == 'A' || scope[0] == 'P') &&
                    std::isdigit(static_cast<unsigned char>(scope[1]));
      auto& list = region ? region_scopes : leaflet_scopes;
      if (std::find(list.begin(), list.end(), scope) == list.end()) list.push_back(scope);
      v[scope][st] = x;
    }
  }
  std::string s;
  for (const auto* scopes : {&leaflet_scopes, &region_scopes}) {
    if (scopes->empty()) continue;
    bool regions = scopes == &region_scopes;
    DotPlot dp{label + (regions ? " per region" : " per leaflet"), "[kPa]", *scopes, {}};
    for (const auto& st : stats) {
      DotSeries ds{st, {}};
      bool any = false;
      for (const auto& sc : *scopes) {
        auto it = v[sc].find(st);
        ds.values.push_back(it == v[sc].end() ? std::nan("") : it->second);
        any = any || it != v[sc].end();
      }
      if (any) dp.series.push_back(ds);
    }
    s += b.svg_figure("metrics_" + quantity + (regions ? "_regions" : "_leaflets"),
                      svg_dot_plot(dp), label + " statistics as reported in metrics.json.");
  }
  return s;
}

std::string stress_section(ReportBuild& b) {
  std::string stats = stress_statistics(b, "max_principal_stress", "Max principal stress") +
                      stress_statistics(b, "von_mises_stress", "Von Mises stress");
  if (!b.leaflets && stats.empty()) return "";  // no leaflet data: no section
  std::string s = "<h2 id=\"stress\">Leaflet stress at peak systole</h2>" + stats;
  if (!b.leaflets) {
    b.appendix.push_back({"per-particle stress distributions", b.solver_note});
    return s;
  }
  const LeafletState& L = *b.leaflets;
  s += "<p>Distributions over the leaflet particles of the maximum principal Cauchy stress at "
       "t = " +
       format_number(L.time) + " s (" + html_escape(b.leaflet_source) +
       "), peak systole as chosen by " + html_escape(b.peak->how) + ".</p>";
  auto by_leaflet = stress_by_leaflet(L, b.main.metrics.scenario);
  s += b.svg_figure("stress_by_leaflet",
                    svg_box_plot({"Max principal stress per leaflet", "[kPa]", by_leaflet}),
                    "Box: quartiles; line: median; whiskers: minimum and maximum.");
  auto by_region = stress_by_region(L);
  if (by_region.empty())
    s += "<p class=\"missing\">No per-region distribution: the leaflet particles carry no region "
         "tags.</p>";
  else
    s += b.svg_figure("stress_by_region",
                      svg_box_plot({"Max principal stress per region", "[kPa]", by_region}),
                      "Per Carpentier region (A1-A3, P1-P3) or aortic region tag.");
  std::vector<std::vector<std::string>> rows;
  for (const auto* set : {&by_leaflet, &by_region})
    for (const auto& x : *set)
      rows.push_back({html_escape(x.label), std::to_string(x.n), format_number(x.min),
                      format_number(x.q1), format_number(x.median), format_number(x.q3),
                      format_number(x.max)});
  s += html_table({"group", "n", "min [kPa]", "Q1 [kPa]", "median [kPa]", "Q3 [kPa]", "max [kPa]"},
                  rows, "stress");
  return s;
}

}  // namespace vsph::reports
