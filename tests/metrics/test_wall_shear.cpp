// TAWSS, OSI, ECAP, RRT of WSS histories with known integrals (constant, sign reversing,
// rotating, unevenly saved), against closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "valvesph/metrics/wall_shear.hpp"

using namespace vsph::metrics;

namespace {
WssIndices indices(const std::vector<double>& t, const std::vector<Vec3>& h, double t0, double t1) {
  return wss_indices(window_nodes(t, t0, t1), h);
}
}  // namespace

TEST(WallShear, Constant) {
  std::vector<double> t{0.0, 0.05, 0.3, 0.31, 0.8};
  std::vector<Vec3> h(t.size(), Vec3(1.5, 0, 0));
  WssIndices r = indices(t, h, 0.0, 0.8);
  EXPECT_NEAR(r.tawss, 1.5, 1e-12);
  EXPECT_NEAR(r.osi, 0.0, 1e-12);
  EXPECT_NEAR(r.ecap, 0.0, 1e-12);
  EXPECT_NEAR(r.rrt, 1.0 / 1.5, 1e-12);
}

TEST(WallShear, SignReversingUnevenSamples) {
  // tau = f(t) x, f piecewise linear with zeros at saved times: int |f| = 0.525, int f = -0.025.
  std::vector<double> t{0.0, 0.1, 0.25, 0.5, 0.8};
  std::vector<double> f{0.0, 2.0, 0.0, -1.0, 0.0};
  std::vector<Vec3> h;
  for (double v : f) h.emplace_back(v, 0, 0);
  WssIndices r = indices(t, h, 0.0, 0.8);
  EXPECT_NEAR(r.tawss, 0.525 / 0.8, 1e-12);
  EXPECT_NEAR(r.osi, 0.5 * (1.0 - 0.025 / 0.525), 1e-12);
  EXPECT_NEAR(r.ecap, r.osi / r.tawss, 1e-12);
  EXPECT_NEAR(r.rrt, 1.0 / ((0.025 / 0.525) * (0.525 / 0.8)), 1e-9);  // = 32 1/Pa
  // Equal weights per saved step would give mean |f| = 0.6, not 0.65625.
  EXPECT_GT(std::abs(r.tawss - 0.6), 0.05);
}

TEST(WallShear, CosineAndRotatingOverOneCycle) {
  // tau = a cos(2 pi t / T) x: TAWSS = 2a / pi, OSI = 1/2; rotating unit vector: TAWSS 1, OSI 1/2.
  const double T = 0.8, a = 3.0;
  std::vector<double> t;
  std::vector<Vec3> c, rot;
  for (int k = 0; k <= 4000; ++k) {
    double tk = T * (k + 0.3 * std::sin(k)) / 4000.0;  // uneven spacing
    if (k == 4000) tk = T;
    t.push_back(tk);
    double w = 2 * M_PI * tk / T;
    c.emplace_back(a * std::cos(w), 0, 0);
    rot.emplace_back(std::cos(w), std::sin(w), 0);
  }
  WssIndices r = indices(t, c, 0.0, T);
  EXPECT_NEAR(r.tawss, 2 * a / M_PI, 1e-5);  // trapezoid error O(dt^2)
  EXPECT_NEAR(r.osi, 0.5, 1e-5);
  WssIndices q = indices(t, rot, 0.0, T);
  EXPECT_NEAR(q.tawss, 1.0, 1e-5);
  EXPECT_NEAR(q.osi, 0.5, 1e-5);
}

TEST(WallShear, WindowInsideSavedTimesIsInterpolated) {
  // f(t) = t on [0, 1], window [0.1, 0.9]: int f = 0.4, T = 0.8, TAWSS = 0.5 (linear: exact).
  std::vector<double> t{0.0, 0.3, 0.7, 1.0};
  std::vector<Vec3> h;
  for (double v : t) h.emplace_back(0, v, 0);
  WssIndices r = indices(t, h, 0.1, 0.9);
  EXPECT_NEAR(r.tawss, 0.5, 1e-12);
  EXPECT_NEAR(r.osi, 0.0, 1e-12);
}

TEST(WallShear, ZeroShearGivesInfiniteEcap) {
  std::vector<double> t{0.0, 1.0};
  std::vector<Vec3> h(2, Vec3::Zero());
  WssIndices r = indices(t, h, 0.0, 1.0);
  EXPECT_EQ(r.tawss, 0.0);
  EXPECT_TRUE(std::isinf(r.ecap));
}
