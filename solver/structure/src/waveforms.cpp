#include "valvesph/structure/waveforms.hpp"

#include <cmath>

#include "valvesph/core/check.hpp"
#include "valvesph/core/csv.hpp"
#include "valvesph/core/units.hpp"

namespace vsph::structure {

double Waveform::operator()(double time) const {
  double s = std::fmod(time, period);
  if (s < 0) s += period;
  if (s <= t.front()) return v.front();
  if (s >= t.back()) return v.back();
  size_t k = 1;
  while (t[k] < s) ++k;
  const double a = (s - t[k - 1]) / (t[k] - t[k - 1]);
  return (1 - a) * v[k - 1] + a * v[k];
}

void Waveform::validate(const std::string& what) const {
  VSPH_CHECK(period > 0.0, what << ": cycle period must be > 0");
  VSPH_CHECK(t.size() >= 2 && t.size() == v.size(), what << ": needs at least two points");
  for (size_t k = 0; k < t.size(); ++k) {
    VSPH_CHECK(std::isfinite(t[k]) && std::isfinite(v[k]),
               what << ": non-finite value at row " << k + 1);
    VSPH_CHECK(t[k] >= 0.0 && t[k] <= period * (1 + 1e-9),
               what << ": time " << t[k] << " s outside the cycle [0, " << period << "] s");
    VSPH_CHECK(k == 0 || t[k] > t[k - 1], what << ": times not increasing at row " << k + 1);
  }
}

namespace {

Waveform from_fractions(const std::vector<std::pair<double, double>>& knots, double period,
                        double scale) {
  Waveform w;
  w.period = period;
  for (const auto& [f, val] : knots) {
    w.t.push_back(f * period);
    w.v.push_back(val * scale);
  }
  return w;
}

}  // namespace

Waveform default_transvalvular_pressure(double period, double peak_mmhg) {
  // (cycle fraction, fraction of the peak): Wiggers-diagram shape, see the header
  const double d = -3.0 / 110.0;  // diastolic LV - LA of about -3 mmHg at a 110 mmHg peak
  return from_fractions({{0.0, d},
                         {0.15, d},
                         {0.22, 0.0},
                         {0.27, 0.25},
                         {0.32, 0.75},
                         {0.40, 1.0},
                         {0.50, 0.97},
                         {0.58, 0.85},
                         {0.64, 0.5},
                         {0.68, 0.1},
                         {0.72, d},
                         {1.0, d}},
                        period, peak_mmhg * units::kMmHg);
}

Waveform default_papillary_motion(double period, double amplitude_m) {
  return from_fractions(
      {{0.0, 0.0}, {0.22, 0.0}, {0.35, 0.8}, {0.45, 1.0}, {0.60, 0.8}, {0.72, 0.0}, {1.0, 0.0}},
      period, amplitude_m);
}

Waveform read_waveform_csv(const std::filesystem::path& path, const std::string& unit,
                           double period) {
  Waveform w;
  w.period = period;
  const double factor = units::to_si(1.0, unit);
  for (const NumberRow& r : read_number_csv(path, 2, "time_s,value_" + unit)) {
    w.t.push_back(r.values[0]);
    w.v.push_back(r.values[1] * factor);
  }
  w.validate(path.string());
  return w;
}

}  // namespace vsph::structure
