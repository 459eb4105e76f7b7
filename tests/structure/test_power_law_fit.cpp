// The least-squares power-law fit of the bending convergence tests (power_law_fit.hpp): it
// recovers a known law y = y0 + C d^p and leaves a residual where no power law fits.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "power_law_fit.hpp"

using vsph::structure::testing::fit_power_law;

TEST(PowerLawFit, RecoversAKnownLaw) {
  const std::vector<double> d{1.0 / 4, 1.0 / 5, 1.0 / 6, 1.0 / 7};
  std::vector<double> y;
  for (double x : d) y.push_back(0.25 + 0.9 * std::pow(x, 1.8));
  const auto f = fit_power_law(d, y);
  EXPECT_NEAR(f.p, 1.8, 2e-3);
  EXPECT_NEAR(f.y0, 0.25, 1e-4);
  EXPECT_NEAR(f.C, 0.9, 5e-3);
  EXPECT_LT(f.max_residual, 1e-5);
}

TEST(PowerLawFit, LeavesAResidualWhereNoPowerLawFits) {
  // an error that changes sign between resolutions: no y0 + C d^p passes through all four
  const std::vector<double> d{1.0 / 4, 1.0 / 5, 1.0 / 6, 1.0 / 7}, y{1.3, 1.1, 1.2, 1.0};
  EXPECT_GT(fit_power_law(d, y).max_residual, 0.03);
}
