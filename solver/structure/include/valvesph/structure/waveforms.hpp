// Periodic loading waveforms of the cardiac cycle: transvalvular pressure and papillary-tip
// motion, as tables over the cycle (defaults below, or a two-column CSV).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace vsph::structure {

/// A periodic piecewise-linear table value(t), t in s, repeating every `period`.
struct Waveform {
  std::vector<double> t;  // s, increasing, in [0, period]
  std::vector<double> v;  // SI
  double period = 0.8;

  double operator()(double time) const;
  /// Throws unless the table has >= 2 increasing points inside [0, period].
  void validate(const std::string& what) const;
};

/// Default left-ventricle minus left-atrium pressure (Pa) over a cycle of `period` s. Shape of
/// the Wiggers diagram (Wiggers 1915; Guyton & Hall, Textbook of Medical Physiology, ch. 9):
/// LA above LV by a few mmHg in diastole, isovolumic rise from 25 % of the cycle, LV - LA about
/// 110 mmHg (LV 120, LA ~10) in mid-systole, fall below zero at ~70 %; the timing is that of
/// the mitral SPH paper's Fig. 1 (closing from 25 %, reopening at 70 %).
Waveform default_transvalvular_pressure(double period, double peak_mmhg = 110.0);

/// Default papillary-tip displacement (m) along the valve axis, positive towards the annulus:
/// the tips approach the annulus during systole as the ventricle contracts (shape of the
/// mitral SPH paper's Fig. 1 after its ref. 14), peak `amplitude` at mid-systole.
/// The amplitude is a declared assumption of the case (default 3 mm), not patient data.
Waveform default_papillary_motion(double period, double amplitude_m = 3e-3);

/// Reads a CSV with a header line and columns time (s) and value in `unit` (converted to SI).
Waveform read_waveform_csv(const std::filesystem::path& path, const std::string& unit,
                           double period);

}  // namespace vsph::structure
