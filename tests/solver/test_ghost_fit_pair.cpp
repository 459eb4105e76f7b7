// The paired ghost-node fit (density and velocity of a velocity inlet in one neighbour pass)
// gives exactly what two separate fits give, each field with its own order decision.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "plane_and_one_above.hpp"
#include "valvesph/solver/boundary/ghost_extrapolation.hpp"
#include "valvesph/solver/system.hpp"

using namespace vsph::solver;
using namespace vsph::solver::boundary;

namespace {

constexpr double kDp = 1e-3;

// Fits density rho and velocity v at xg separately and paired; expects bit-identical values,
// gradients, ranges and orders; returns the orders (density, velocity).
std::pair<int, int> compare(const System& s, const std::vector<double>& rho,
                            const std::vector<double>& v, const double* xg, double det_min) {
  SoaPositions xs;
  xs.assign(s.store.real("position"), s.store.size());
  const std::vector<double> m(rho.size(), 1e-6);
  double r1[1], g1[3], r3[3], g3[9], p1[1], pg1[3], p3[3], pg3[9];
  const FitResult a = fit_linear(s.grid, s.kernel, xs, m.data(), rho.data(), kAllBodies, xg,
                                 rho.data(), 1, r1, g1, det_min);
  const FitResult b = fit_linear(s.grid, s.kernel, xs, m.data(), rho.data(), kAllBodies, xg,
                                 v.data(), 3, r3, g3, det_min);
  const auto pr = fit_linear_pair(s.grid, s.kernel, xs, m.data(), rho.data(), kAllBodies, xg,
                                  rho.data(), p1, pg1, v.data(), p3, pg3, det_min);
  EXPECT_EQ(pr[0].order, a.order);
  EXPECT_EQ(pr[1].order, b.order);
  EXPECT_EQ(pr[0].neighbours, a.neighbours);
  EXPECT_EQ(pr[1].neighbours, b.neighbours);
  EXPECT_EQ(p1[0], r1[0]);  // bit-identical: the same sums and elimination
  EXPECT_EQ(pr[0].lo[0], a.lo[0]);
  EXPECT_EQ(pr[0].hi[0], a.hi[0]);
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(pg1[c], g1[c]);
    EXPECT_EQ(p3[c], r3[c]);
    EXPECT_EQ(pr[1].lo[c], b.lo[c]);
    EXPECT_EQ(pr[1].hi[c], b.hi[c]);
  }
  for (int c = 0; c < 9; ++c) EXPECT_EQ(pg3[c], g3[c]);
  return {a.order, b.order};
}

}  // namespace

TEST(GhostFitPair, SameAsTwoSeparateFitsOnAJitteredLattice) {
  System s;
  s.store.add_body("fluid", "fluid");
  s.store.add_real("position", 3, "m");
  const size_t n = 8 * 8 * 8;
  s.store.append(0, n);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  double* x = s.store.real("position");
  for (size_t k = 0; k < n; ++k) {
    x[3 * k] = (k % 8 + 0.5 + u(rng)) * kDp;
    x[3 * k + 1] = (k / 8 % 8 + 0.5 + u(rng)) * kDp;
    x[3 * k + 2] = (k / 64 + 0.5 + u(rng)) * kDp;
  }
  Domain dom;
  dom.hi = {8 * kDp, 8 * kDp, 8 * kDp};
  s.configure(dom, 1.4 * kDp);
  s.grid.sort(s.store);
  x = s.store.real("position");
  std::vector<double> rho(n), v(3 * n);
  for (size_t i = 0; i < n; ++i) {
    rho[i] = 1000 + 3e3 * x[3 * i] - 1e3 * x[3 * i + 2];
    v[3 * i] = 0.1 + 20 * x[3 * i + 1];
    v[3 * i + 1] = std::sin(1e3 * x[3 * i]);
    v[3 * i + 2] = u(rng);
  }
  for (size_t k = 0; k < n; k += 7) {
    const double xg[3] = {x[3 * k] + 0.3 * kDp, x[3 * k + 1], x[3 * k + 2] - 0.2 * kDp};
    SCOPED_TRACE(k);
    compare(s, rho, v, xg, 1e-3);
  }
}

TEST(GhostFitPair, EachFieldKeepsItsOwnOrder) {
  // A plane of particles and one 0.02 dp above it: density linear in x (supported), the
  // velocity's z component 1 on that particle only (its fitted z gradient is no trend of the
  // samples): linear density, Shepard velocity, as separate fits give.
  System s;
  vsph::solver::testing::plane_and_one_above(s, kDp);
  const double* x = s.store.real("position");
  std::vector<double> rho(26), v(3 * 26, 0.0);
  for (size_t i = 0; i < 26; ++i) {
    rho[i] = 1000 + 2e3 * x[3 * i];
    v[3 * i + 2] = x[3 * i + 2] > 2e-3 + 1e-9 ? 1.0 : 0.0;
  }
  const double xg[3] = {2e-3, 2e-3, 2e-3};
  const auto orders = compare(s, rho, v, xg, 0.0);
  EXPECT_EQ(orders.first, 1);
  EXPECT_EQ(orders.second, 0);
}
