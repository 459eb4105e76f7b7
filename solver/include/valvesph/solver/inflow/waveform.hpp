// Inlet velocity waveforms (mean velocity over the inlet against time, periodic per cycle) and
// spatial profiles (local / mean velocity).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace vsph::solver::inflow {

class Waveform {
 public:
  /// Built-in physiological aortic ejection: zero in diastole, a smooth pulse in systole
  /// [0, systole] rising as sin^2 to `peak` at `peak_time` and falling as cos^2 (no backflow).
  static Waveform aortic(double peak, double cycle, double peak_time, double systole);
  /// CSV with header and columns time_s, velocity_m_s (strictly increasing times within one
  /// cycle), linearly interpolated and repeated every `cycle`.
  static Waveform csv(const std::filesystem::path& file, double cycle);
  static Waveform constant(double v);
  /// Mean inlet velocity at time t (m/s).
  double operator()(double t) const;

 private:
  enum class Kind { Aortic, Table, Constant } kind_ = Kind::Constant;
  double peak_ = 0, cycle_ = 1, tp_ = 0, ts_ = 0;
  std::vector<double> t_, v_;
};

/// Local velocity / mean velocity at normalised radius s = r / R in [0, 1]: plug (1) or
/// parabolic, Poiseuille 2 (1 - s^2). Throws on another name.
double profile_factor(const std::string& profile, double s);

}  // namespace vsph::solver::inflow
