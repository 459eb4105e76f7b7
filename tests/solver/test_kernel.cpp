#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "valvesph/solver/cell_grid.hpp"
#include "valvesph/solver/kernel.hpp"
#include "valvesph/solver/kernel_correction.hpp"

using namespace vsph::solver;

TEST(WendlandC2, NormalisedInOneTwoThreeDimensions) {
  // A fine lattice (h = 3 dp) so the sum is a good quadrature of the integral.
  const double dp = 0.01, h = 3 * dp;
  for (int dim = 1; dim <= 3; ++dim) {
    WendlandC2 k(h, dim);
    double sum = 0;
    int n = 7;
    for (int i = -n; i <= n; ++i)
      for (int j = (dim > 1 ? -n : 0); j <= (dim > 1 ? n : 0); ++j)
        for (int l = (dim > 2 ? -n : 0); l <= (dim > 2 ? n : 0); ++l) {
          double r = dp * std::sqrt(double(i * i + j * j + l * l));
          sum += k.w(r) * std::pow(dp, dim);
        }
    EXPECT_NEAR(sum, 1.0, 1e-3) << "dim " << dim;
  }
}

TEST(WendlandC2, GradientMatchesFiniteDifferenceAndVanishesOutside) {
  WendlandC2 k(0.02);
  for (double r = 0.001; r < 0.04; r += 0.0013) {
    double fd = (k.w(r + 1e-7) - k.w(r - 1e-7)) / 2e-7;
    EXPECT_NEAR(k.grad_factor(r) * r, fd, 1e-6 * std::fabs(k.w(0.0)) / 0.02);
  }
  EXPECT_EQ(k.w(0.04), 0.0);
  EXPECT_EQ(k.grad_factor(0.05), 0.0);
  EXPECT_FLOAT_EQ(k.grad_factor(0.01f), static_cast<float>(k.grad_factor(0.01)));
}

TEST(KernelCorrection, LinearGradientExactOnDisorderedParticles) {
  Domain d;
  d.hi = {0.1, 0.1, 0.1};
  const double dp = 0.01;
  ParticleStore s;
  int f = s.add_body("fluid", "fluid");
  s.add_real("position", 3, "m");
  s.add_real("volume", 1, "m^3");
  s.add_real("L", 9, "1");
  s.append(f, 1000);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  double* x = s.real("position");
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      for (int l = 0; l < 10; ++l) {
        size_t p = static_cast<size_t>(i * 100 + j * 10 + l);
        x[3 * p] = (i + 0.5 + u(rng)) * dp;
        x[3 * p + 1] = (j + 0.5 + u(rng)) * dp;
        x[3 * p + 2] = (l + 0.5 + u(rng)) * dp;
        s.real("volume")[p] = dp * dp * dp;
      }
  WendlandC2 k(1.4 * dp);
  CellGrid g(d, k.support());
  g.sort(s);
  x = s.real("position");
  kernel_gradient_correction(g, k, x, s.real("volume"), 0, s.size(), kAllBodies, s.real("L"));
  const double c[3] = {2.0, -1.0, 0.5};
  const double* L = s.real("L");
  double worst_raw = 0, worst = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    double gr[3] = {0, 0, 0};
    auto fval = [&](size_t p) { return c[0] * x[3 * p] + c[1] * x[3 * p + 1] + c[2] * x[3 * p + 2]; };
    g.for_each_neighbour(x + 3 * i, x, kAllBodies, i, [&](size_t j, double dx, double dy,
                                                          double dz, double r2) {
      double F = k.grad_factor(std::sqrt(r2)) * dp * dp * dp * (fval(j) - fval(i));
      gr[0] += F * dx, gr[1] += F * dy, gr[2] += F * dz;
    });
    for (int a = 0; a < 3; ++a) {
      double corr = L[9 * i + 3 * a] * gr[0] + L[9 * i + 3 * a + 1] * gr[1] +
                    L[9 * i + 3 * a + 2] * gr[2];
      worst = std::max(worst, std::fabs(corr - c[a]));
      worst_raw = std::max(worst_raw, std::fabs(gr[a] - c[a]));
    }
  }
  EXPECT_LT(worst, 1e-10);
  EXPECT_GT(worst_raw, 0.1);  // without correction the boundary and disorder show
}
