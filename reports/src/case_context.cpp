#include "valvesph/reports/case_context.hpp"

#include <algorithm>

#include "valvesph/core/results.hpp"
#include "valvesph/reports/html.hpp"

namespace vsph::reports {

namespace {

std::optional<double> config_number(const StageFolder& f, const std::string& section,
                                    const std::string& key) {
  const json& c = f.manifest.config;
  if (!c.contains(section) || !c[section].is_object()) return std::nullopt;
  const json& v = c[section].value(key, json());
  return v.is_number() ? std::optional<double>(v.get<double>()) : std::nullopt;
}

std::optional<std::pair<double, double>> simulated_span(const CaseData& c) {
  std::vector<double> t;
  if (c.curves) t = c.curves->time_s;
  const StageFolder* solver = c.stage("solver");
  if (t.empty() && solver && fs::exists(solver->dir / "results.h5")) {
    try {
      t = ResultsReader(solver->dir / "results.h5").times();
    } catch (const Error&) {
      t.clear();
    }
  }
  if (t.empty()) return std::nullopt;
  auto [lo, hi] = std::minmax_element(t.begin(), t.end());
  return std::make_pair(*lo, *hi);
}

// The particles stage's particles.aortic_valve.kind from its manifest ("" when not recorded).
std::string aortic_valve_kind(const CaseData& c) {
  if (const StageFolder* p = c.stage("particles")) {
    const json& cfg = p->manifest.config;
    if (cfg.contains("particles") && cfg["particles"].is_object() &&
        cfg["particles"].value("aortic_valve", json()).is_object()) {
      const json& kind = cfg["particles"]["aortic_valve"].value("kind", json());
      if (kind.is_string()) return kind.get<std::string>();
    }
  }
  return "";
}

// A mechanical valve: the particles stage built one, or the metrics measured its leaflets.
std::string valve_kind(const CaseData& c) {
  if (c.metrics.scenario != "aortic_fsi") return "native";
  const std::string k = aortic_valve_kind(c);
  if (!k.empty()) return k == "mechanical" ? "mechanical" : "native";
  for (const char* n : {"valve_opening_angle_max", "leaflet_opening_time"})
    if (const Metric* m = c.metrics.find(n); m && m->status == "ok") return "mechanical";
  return "native";
}

// An aortic case has a valve when the particles stage built one, or when a valve metric was
// computed (the metrics stage found a leaflets or mechanical valve body).
bool has_valve(const CaseData& c) {
  if (c.metrics.scenario == "mitral_structural") return true;
  if (const std::string k = aortic_valve_kind(c); !k.empty()) return k != "none";
  for (const char* n : {"orifice_area_max", "geometric_orifice_area", "valve_opening_time",
                        "valve_closing_time", "valve_opening_angle_max"})
    if (const Metric* m = c.metrics.find(n); m && m->status == "ok") return true;
  return false;
}

}  // namespace

CaseContext case_context(const CaseData& c) {
  CaseContext x;
  x.simulated = simulated_span(c);
  const StageFolder& m = c.folders.at("metrics");
  x.cycle_start = config_number(m, "metrics", "cycle_start");
  // The cycle the metrics stage used (its summary: declared or the solver's), else its config.
  const json& used = m.manifest.summary.value("cycle", json::object()).value("period_s", json());
  x.cycle_period = used.is_number() ? std::optional<double>(used.get<double>())
                                    : config_number(m, "metrics", "cycle_period");
  x.valve = has_valve(c);
  x.valve_kind = valve_kind(c);
  if (const StageFolder* p = c.stage("particles"))
    if (auto sp = p->manifest.config.value("particles", json::object()).value("spacing_mm", json());
        sp.is_number() && sp.get<double>() > 0)
      x.spacing_mm = sp.get<double>();
  if (!x.simulated) {
    x.window_note =
        "The simulated time span is not known (no curves.csv and no solver results): "
        "no value is graded against a guideline.";
    return x;
  }
  const auto [t0, t1] = *x.simulated;
  const std::string span = format_number(t0) + "&ndash;" + format_number(t1) + " s";
  if (!x.cycle_period || *x.cycle_period <= 0) {
    x.window_note = "Simulated " + span +
                    "; the metrics stage recorded no cardiac cycle (metrics.cycle_period): no "
                    "value is graded against a guideline.";
    return x;
  }
  const double a = x.cycle_start.value_or(0.0), p = *x.cycle_period, tol = 1e-3 * p;
  x.whole_cycle = t0 <= a + tol && t1 >= a + p - tol;
  if (!x.whole_cycle)
    x.window_note = "Simulated window " + span + " (" + format_number(100 * (t1 - t0) / p) +
                    " % of the " + format_number(p) + " s cycle from " + format_number(a) +
                    " s) is shorter than a whole cardiac cycle: peak systole, cycle means and "
                    "guideline grades need one, so nothing is graded and peak values are the "
                    "window's.";
  return x;
}

}  // namespace vsph::reports
