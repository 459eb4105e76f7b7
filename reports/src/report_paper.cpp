// The values the SPH aortic FSI paper (../shared/seeds 001: a native and a 25 mm St. Jude
// bileaflet mechanical valve in one patient's aorta) publishes, beside this case's.
#include <optional>

#include "report_sections.hpp"
#include "valvesph/reports/html.hpp"
#include "valvesph/reports/reference_ranges.hpp"

namespace vsph::reports {

namespace {

struct Published {
  std::string quantity, metric, unit;
  std::optional<double> mechanical, native;
  std::string as_reported;  // what the paper says it is
};

// From the paper's text: EOA at peak systole (its Fig. 10), the maximum pressure drop at peak
// systole, and the mechanical valve's peak velocity.
const std::vector<Published>& published() {
  static const std::vector<Published> p{
      {"Effective orifice area", "eoa_continuity", "cm^2", 2.7, 3.43,
       "EOA at peak systole (method not stated)"},
      {"Peak transvalvular pressure drop", "pressure_drop_peak", "mmHg", 17.64, 9.27,
       "maximum pressure drop at peak systole"},
      {"Peak jet velocity", "peak_jet_velocity", "m/s", 2.5, std::nullopt,
       "\"may reach as high as 2.5 m/s during the peak systole\" (mechanical valve)"}};
  return p;
}

}  // namespace

std::string paper_comparison(const ReportBuild& b) {
  const bool mech = b.ctx.valve_kind == "mechanical";
  std::string rows;
  for (const Published& p : published()) {
    const Metric* m = b.main.metrics.find(p.metric);
    std::string ours = "&mdash;";  // not computed: the appendix says why
    if (m && m->status == "ok" && m->is_number()) {
      auto v = convert_unit(m->value.get<double>(), m->unit, p.unit);
      ours = html_escape(v ? value_with_unit(*v, p.unit)
                           : value_with_unit(m->value.get<double>(), m->unit));
    }
    auto cell = [&](const std::optional<double>& v, bool same) {
      std::string t = v ? value_with_unit(*v, p.unit) : "not reported";
      return "<td" + std::string(same ? " class=\"same-valve\"" : "") + ">" + html_escape(t) +
             "</td>";
    };
    rows += "<tr data-paper=\"" + html_escape(p.metric) + "\"><td>" + html_escape(p.quantity) +
            "</td><td>" + ours + " <span class=\"note\">(" + html_escape(p.metric) +
            ")</span></td>" + cell(p.mechanical, mech) + cell(p.native, !mech) + "<td>" +
            html_escape(p.as_reported) + "</td></tr>";
  }
  return "<table class=\"paper\" id=\"paper-values\"><caption>Beside the SPH aortic FSI paper "
         "(native and 25 mm St. Jude bileaflet mechanical valve in one patient's aorta; its "
         "values as published, this case's valve: " +
         std::string(mech ? "mechanical" : "native") +
         ")</caption><thead><tr><th>quantity</th><th>this case</th><th>paper: mechanical "
         "valve</th><th>paper: native valve</th><th>as the paper reports it</th></tr></thead>"
         "<tbody>" +
         rows + "</tbody></table>";
}

}  // namespace vsph::reports
