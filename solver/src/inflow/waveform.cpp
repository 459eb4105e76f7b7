#include "valvesph/solver/inflow/waveform.hpp"

#include <algorithm>
#include <cmath>

#include "valvesph/core/check.hpp"
#include "valvesph/core/csv.hpp"

namespace vsph::solver::inflow {

Waveform Waveform::aortic(double peak, double cycle, double peak_time, double systole) {
  VSPH_CHECK(cycle > 0 && peak_time > 0 && peak_time < systole && systole <= cycle,
             "aortic waveform: need 0 < peak_time (" << peak_time << ") < systole (" << systole
                                                     << ") <= cycle (" << cycle << ")");
  Waveform w;
  w.kind_ = Kind::Aortic;
  w.peak_ = peak, w.cycle_ = cycle, w.tp_ = peak_time, w.ts_ = systole;
  return w;
}

Waveform Waveform::csv(const std::filesystem::path& file, double cycle) {
  Waveform w;
  w.kind_ = Kind::Table;
  w.cycle_ = cycle;
  for (const NumberRow& r : read_number_csv(file, 2, "time_s,velocity_m_s")) {
    const double t = r.values[0], v = r.values[1];
    VSPH_CHECK(w.t_.empty() || t > w.t_.back(),
               file.string() << ":" << r.line << ": time " << t << " s is not increasing");
    VSPH_CHECK(t >= 0 && t <= cycle, file.string() << ":" << r.line << ": time " << t
                                                   << " s outside the cycle [0, " << cycle << "]");
    w.t_.push_back(t);
    w.v_.push_back(v);
  }
  VSPH_CHECK(w.t_.size() >= 2, file.string() << ": needs at least two rows");
  return w;
}

Waveform Waveform::constant(double v) {
  Waveform w;
  w.peak_ = v;
  return w;
}

double Waveform::operator()(double t) const {
  const double pi = 3.14159265358979323846;
  if (kind_ == Kind::Constant) return peak_;
  double tc = std::fmod(t, cycle_);
  if (tc < 0) tc += cycle_;
  if (kind_ == Kind::Aortic) {
    if (tc >= ts_) return 0.0;
    if (tc < tp_) {
      double s = std::sin(0.5 * pi * tc / tp_);
      return peak_ * s * s;
    }
    double c = std::cos(0.5 * pi * (tc - tp_) / (ts_ - tp_));
    return peak_ * c * c;
  }
  // Table: linear, wrapping from the last row to the first over the cycle end.
  if (tc <= t_.front() || tc >= t_.back()) {
    double span = t_.front() + cycle_ - t_.back();
    double x = tc >= t_.back() ? tc - t_.back() : tc + cycle_ - t_.back();
    double w = span > 0 ? x / span : 0.0;
    return v_.back() + w * (v_.front() - v_.back());
  }
  size_t k = 1;
  while (t_[k] < tc) ++k;
  double w = (tc - t_[k - 1]) / (t_[k] - t_[k - 1]);
  return v_[k - 1] + w * (v_[k] - v_[k - 1]);
}

double profile_factor(const std::string& profile, double s) {
  if (profile == "plug") return 1.0;
  VSPH_CHECK(profile == "parabolic", "inlet profile: unknown '" << profile << "'");
  s = std::min(std::max(s, 0.0), 1.0);
  return 2.0 * (1.0 - s * s);
}

}  // namespace vsph::solver::inflow
