#include "valvesph/reports/reference_ranges.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <regex>
#include <sstream>

#include "valvesph/core/units.hpp"

namespace vsph::reports {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Names of statistics that a range for a mean or single value must not grade.
const std::regex kNotAMean("(^|_)(max|min|peak|fraction|frac|area|percent|pct|std|p[0-9]{2})(_|$)");

std::vector<ReferenceRange> make_ranges(const std::string& mr) {
  const std::string acc = "2020 ACC/AHA valvular heart disease guideline (Otto et al. 2021)";
  // Metric names a native and a prosthetic grade share.
  const std::string eoa = "(^|_)(eoa|ava|effective_orifice_area|aortic_valve_area|valve_area)(_|$)",
                    gradient = "mean.*(gradient|pressure_drop)|(gradient|pressure_drop).*mean",
                    velocity =
                        "(jet.*velocity|velocity.*jet|(^|_)vmax(_|$)|peak_velocity|velocity_peak)",
                    rf = "(^|_)regurgitant_fraction$";
  std::vector<ReferenceRange> r;
  r.push_back({"aortic valve area (EOA)",
               "aortic_fsi",
               eoa,
               "cm^2",
               {{0, 1.0, "severe stenosis (< 1.0 cm^2)", true},
                {1.0, 1.5, "moderate stenosis (1.0-1.5 cm^2)", true},
                {1.5, 3.0, "mild reduction (1.5-3.0 cm^2)", true},
                {3.0, 4.0 + 1e-12, "normal (3-4 cm^2)", false},
                {4.0 + 1e-12, kInf, "above the normal native range (> 4 cm^2)", true}},
               acc + "; ESC/EACTS 2021",
               true});
  r.push_back({"aortic mean pressure gradient",
               "aortic_fsi",
               gradient,
               "mmHg",
               {{-kInf, 5, "normal (< 5 mmHg)", false},
                {5, 20, "elevated, mild stenosis range (5-20 mmHg)", true},
                {20, 40, "moderate stenosis (20-39 mmHg)", true},
                {40, kInf, "severe stenosis (>= 40 mmHg)", true}},
               acc,
               true});
  r.push_back({"aortic peak jet velocity",
               "aortic_fsi",
               velocity,
               "m/s",
               {{0, 2.0, "normal (< 2 m/s)", false},
                {2.0, 3.0, "mild stenosis (2.0-2.9 m/s)", true},
                {3.0, 4.0, "moderate stenosis (3.0-3.9 m/s)", true},
                {4.0, kInf, "severe stenosis (>= 4 m/s)", true}},
               acc,
               true});
  r.push_back({"aortic regurgitant fraction",
               "aortic_fsi",
               rf,
               "%",
               {{0, 30, "none or mild regurgitation (< 30 %)", false},
                {30, 50, "moderate regurgitation (30-49 %)", true},
                {50, 100 + 1e-12, "severe regurgitation (>= 50 %)", true}},
               acc + " (chronic aortic regurgitation)",
               true});
  // Prosthetic aortic valve (Zoghbi et al. 2009, Tables 8 and 11; the same criteria in
  // Lancellotti et al. 2016): normal / possible stenosis / significant stenosis suggested.
  const std::string ase =
      "ASE/EACVI prosthetic valve recommendations (Zoghbi et al. 2009, J Am Soc Echocardiogr "
      "22:975; Lancellotti et al. 2016, Eur Heart J Cardiovasc Imaging 17:589)";
  auto prosthetic = [&](ReferenceRange x) {
    x.scenario = "aortic_fsi";
    x.source = ase;
    x.needs_valve = true;
    x.valve_kind = "mechanical";
    r.push_back(std::move(x));
  };
  prosthetic({"prosthetic aortic valve EOA",
              "",
              eoa,
              "cm^2",
              {{0, 0.8, "significant stenosis suggested (< 0.8 cm^2)", true},
               {0.8, 1.2 + 1e-12, "possible stenosis (0.8-1.2 cm^2)", true},
               {1.2 + 1e-12, kInf, "normal prosthetic function (> 1.2 cm^2)", false}}});
  prosthetic({"prosthetic aortic mean gradient",
              "",
              gradient,
              "mmHg",
              {{-kInf, 20, "normal prosthetic function (< 20 mmHg)", false},
               {20, 35 + 1e-12, "possible stenosis (20-35 mmHg)", true},
               {35 + 1e-12, kInf, "significant stenosis suggested (> 35 mmHg)", true}}});
  prosthetic({"prosthetic aortic peak velocity",
              "",
              velocity,
              "m/s",
              {{0, 3, "normal prosthetic function (< 3 m/s)", false},
               {3, 4 + 1e-12, "possible stenosis (3-4 m/s)", true},
               {4 + 1e-12, kInf, "significant stenosis suggested (> 4 m/s)", true}}});
  prosthetic({"prosthetic aortic Doppler velocity index",
              "",
              "(^|_)doppler_velocity_index$",
              "1",
              {{0, 0.25, "significant stenosis suggested (< 0.25)", true},
               {0.25, 0.30, "possible stenosis (0.25-0.29)", true},
               {0.30, kInf, "normal prosthetic function (>= 0.30)", false}}});
  prosthetic({"prosthetic aortic acceleration time",
              "",
              "(^|_)acceleration_time$",
              "ms",
              {{0, 80, "normal prosthetic function (< 80 ms)", false},
               {80, 100 + 1e-12, "possible stenosis (80-100 ms)", true},
               {100 + 1e-12, kInf, "significant stenosis suggested (> 100 ms)", true}}});
  prosthetic({"prosthetic aortic acceleration / ejection time",
              "",
              "(^|_)acceleration_time_ratio$",
              "1",
              {{0, 0.32, "normal prosthetic function (< 0.32)", false},
               {0.32, 0.37 + 1e-12, "possible stenosis (0.32-0.37)", true},
               {0.37 + 1e-12, kInf, "significant stenosis suggested (> 0.37)", true}}});
  prosthetic({"prosthetic aortic regurgitant fraction",
              "",
              rf,
              "%",
              {{0, 30,
                "mild regurgitation (< 30 %; a mechanical valve's closing and leakage "
                "backflow is built in)",
                false},
               {30, 50 + 1e-12, "moderate regurgitation (30-50 %)", true},
               {50 + 1e-12, 100 + 1e-12, "severe regurgitation (> 50 %)", true}}});
  const double severe = mr == "secondary" ? 0.30 : 0.40;
  std::ostringstream sev, mod;
  sev << "severe " << mr << " MR (>= " << severe << " cm^2)";
  mod << "moderate MR (0.20-" << severe << " cm^2)";
  r.push_back({"mitral effective regurgitant orifice area (" + mr + " MR)",
               "mitral_structural",
               "(^|_)eroa(_|$)|regurgitant_orifice",
               "cm^2",
               {{0, 0.20, "none or mild MR (< 0.20 cm^2)", false},
                {0.20, severe, mod.str(), true},
                {severe, kInf, sev.str(), true}},
               acc + "; ESC/EACTS 2021 (secondary MR severe from about 0.30 cm^2)"});
  r.push_back({"time-averaged wall shear stress",
               "aortic_fsi",
               "(^|_)tawss|time_averaged_wall_shear",
               "Pa",
               {{0, 0.4, "atherogenic (< 0.4 Pa)", true},
                {0.4, 1.5, "intermediate (0.4-1.5 Pa)", false},
                {1.5, 2.5, "protective (1.5-2.5 Pa)", false},
                {2.5, kInf, "above the physiological 0.4-2.5 Pa", true}},
               "Malek, Alper & Izumo 1999 (JAMA 282); physiological range per the SPH aortic FSI "
               "reference"});
  r.push_back({"oscillatory shear index",
               "aortic_fsi",
               "(^|_)osi(_|$)|oscillatory_shear",
               "1",
               {{0, 0.3 + 1e-12, "undisturbed (0-0.3)", false},
                {0.3 + 1e-12, 0.5 + 1e-12, "disturbed flow (> 0.3)", true}},
               "He & Ku 1996 (J Biomech Eng 118); OSI is bounded by 0 and 0.5"});
  r.push_back({"endothelial cell activation potential",
               "aortic_fsi",
               "(^|_)ecap(_|$)",
               "1/Pa",
               {{0, 1.38, "below the thrombogenic threshold (< 1.38 1/Pa)", false},
                {1.38, kInf, "above the thrombogenic threshold (>= 1.38 1/Pa)", true}},
               "Di Achille et al. 2014 (Proc R Soc A 470); threshold as in the SPH aortic FSI "
               "reference"});
  return r;
}

bool is_reciprocal_pa(const std::string& u) { return u == "1/Pa" || u == "Pa^-1"; }

std::optional<double> in_unit(double v, const std::string& from, const std::string& to) {
  if (from == to || (is_reciprocal_pa(from) && is_reciprocal_pa(to))) return v;
  if (!units::known(from) || !units::known(to)) return std::nullopt;
  if (units::lookup(from).dimension != units::lookup(to).dimension) return std::nullopt;
  return units::convert(v, from, to);
}

}  // namespace

std::optional<double> convert_unit(double v, const std::string& from, const std::string& to) {
  return in_unit(v, from, to);
}

const std::vector<ReferenceRange>& reference_ranges(const std::string& mr_etiology) {
  static const std::vector<ReferenceRange> primary = make_ranges("primary");
  static const std::vector<ReferenceRange> secondary = make_ranges("secondary");
  return mr_etiology == "secondary" ? secondary : primary;
}

std::string describe_range(const ReferenceRange& r) {
  std::string s;
  for (const auto& b : r.bands) s += (s.empty() ? "" : "; ") + b.label;
  return s;
}

bool range_applies(const ReferenceRange& r, const std::string& scenario, const Applicability& a) {
  return r.scenario == scenario && (!r.needs_valve || (a.valve && r.valve_kind == a.valve_kind));
}

const ReferenceRange* matching_range(const Metric& m, const std::string& scenario,
                                     const std::string& mr_etiology,
                                     const std::string& valve_kind) {
  if (m.status != "ok" || !m.value.is_number()) return nullptr;
  std::string name = m.name;
  std::transform(name.begin(), name.end(), name.begin(), ::tolower);
  for (const auto& r : reference_ranges(mr_etiology)) {
    if (r.scenario != scenario || (r.needs_valve && r.valve_kind != valve_kind) ||
        !std::regex_search(name, std::regex(r.name_regex)))
      continue;
    bool shear = r.unit == "Pa" || r.unit == "1" || r.unit == "1/Pa";
    if (shear && std::regex_search(name, kNotAMean)) continue;
    auto v = in_unit(m.value.get<double>(), m.unit, r.unit);
    if (!v || !std::isfinite(*v)) continue;
    return &r;
  }
  return nullptr;
}

std::string why_not_graded(const Metric& m, const std::string& scenario,
                           const std::string& mr_etiology, const Applicability& a) {
  const ReferenceRange* r = matching_range(m, scenario, mr_etiology, a.valve_kind);
  if (!r) return "";
  if (r->needs_valve && !a.valve) return "no valve in this case: a stenosis grade needs a valve";
  if (!a.whole_cycle)
    return "the simulated window is shorter than a cardiac cycle: the guideline grades values "
           "of a whole cycle";
  return "";
}

std::optional<Grade> grade_metric(const Metric& m, const std::string& scenario,
                                  const std::string& mr_etiology, const Applicability& a) {
  const ReferenceRange* r = matching_range(m, scenario, mr_etiology, a.valve_kind);
  if (!r || !why_not_graded(m, scenario, mr_etiology, a).empty()) return std::nullopt;
  const double v = *in_unit(m.value.get<double>(), m.unit, r->unit);
  for (const auto& b : r->bands)
    if (v >= b.lo && v < b.hi) return Grade{r, b.label, b.flagged, describe_range(*r), &b};
  return Grade{r, "outside the range the guideline defines", true, describe_range(*r), nullptr};
}

std::string band_limits(const ReferenceRange& r, const Band& b, const std::string& unit) {
  auto shown = [&](double x) {
    double y = in_unit(x, r.unit, unit).value_or(x);
    // The bands' 1e-12 nudges (closed upper limits) do not show.
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", y);
    return std::string(buf);
  };
  const std::string u = in_unit(1.0, r.unit, unit) ? unit : r.unit;
  const std::string us = u == "1" ? "" : " " + u;
  if (!std::isfinite(b.lo) || b.lo <= 0) return "< " + shown(b.hi) + us;
  if (!std::isfinite(b.hi)) return ">= " + shown(b.lo) + us;
  return shown(b.lo) + "-" + shown(b.hi) + us;
}

}  // namespace vsph::reports
