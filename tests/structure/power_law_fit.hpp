// Least-squares fit of y(d) = y0 + C d^p through four or more resolutions d. Unlike a curve
// through exactly three points (which any three numbers fit), it leaves a residual: a set of
// runs that does not follow one power law shows up as a misfit.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace vsph::structure::testing {

struct PowerLawFit {
  double y0 = 0.0, C = 0.0, p = 0.0;
  double max_residual = 0.0;  // largest |y_i - fit(d_i)|
};

/// For each p on a 1e-3 grid over [p_lo, p_hi], y0 and C by linear least squares; the p of the
/// least sum of squares wins (a minimum at an end of the range means no order inside it fits).
inline PowerLawFit fit_power_law(const std::vector<double>& d, const std::vector<double>& y,
                                 double p_lo = 0.2, double p_hi = 6.0) {
  const size_t n = d.size();
  PowerLawFit best;
  double best_ss = INFINITY;
  for (double p = p_lo; p <= p_hi + 1e-12; p += 1e-3) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (size_t i = 0; i < n; ++i) {
      const double x = std::pow(d[i], p);
      sx += x, sy += y[i], sxx += x * x, sxy += x * y[i];
    }
    const double C = (n * sxy - sx * sy) / (n * sxx - sx * sx), y0 = (sy - C * sx) / n;
    double ss = 0, worst = 0;
    for (size_t i = 0; i < n; ++i) {
      const double r = y[i] - y0 - C * std::pow(d[i], p);
      ss += r * r;
      worst = std::max(worst, std::abs(r));
    }
    if (ss < best_ss) best_ss = ss, best = {y0, C, p, worst};
  }
  return best;
}

/// Fits y(d), prints the fit, and expects y0 within `tolerance` of `reference`, every run within
/// `max_residual` (both relative to reference) of the fitted law and p in [p_min, p_max].
inline PowerLawFit expect_power_law_convergence(const char* what, const std::vector<double>& d,
                                                const std::vector<double>& y, double reference,
                                                double tolerance, double max_residual, double p_min,
                                                double p_max) {
  const PowerLawFit f = fit_power_law(d, y);
  const double err = f.y0 / reference - 1.0, residual = f.max_residual / reference;
  std::printf(
      "%s: fit %.5g + %.5g d^%.3f, largest residual %.3f %% of theory, extrapolated error "
      "%+.2f %%\n",
      what, f.y0, f.C, f.p, 100.0 * residual, 100.0 * err);
  EXPECT_LT(std::abs(err), tolerance) << what << ": extrapolated value";
  EXPECT_LT(residual, max_residual) << what << ": the runs do not follow one power law";
  EXPECT_GT(f.p, p_min) << what << ": observed order";
  EXPECT_LT(f.p, p_max) << what << ": observed order";
  return f;
}

}  // namespace vsph::structure::testing
