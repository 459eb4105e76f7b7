// Flow rate and pressure of a synthetic Poiseuille pipe flow, and the EOA of a synthetic plug
// jet, on sampling planes.
#include <gtest/gtest.h>

#include <cmath>

#include "valvesph/core/check.hpp"
#include "valvesph/metrics/plane_flux.hpp"

using namespace vsph::metrics;

namespace {

struct Lattice {
  std::vector<double> x, u, vol, p;
};

// Pipe of radius R along z in [0, L], lattice pitch s; u(r) = umax (1 - r^2/R^2) or a plug jet
// of radius Rj; p = p0 - G z.
Lattice pipe(double R, double L, double s, double umax, double G, double Rj = 0) {
  Lattice f;
  const double p0 = 1e4;
  int n = static_cast<int>(std::ceil(R / s));
  for (int k = 0; k * s < L; ++k)
    for (int j = -n; j <= n; ++j)
      for (int i = -n; i <= n; ++i) {
        double x = i * s, y = j * s, z = (k + 0.5) * s, r2 = x * x + y * y;
        if (r2 > R * R) continue;
        double u = Rj > 0 ? (r2 <= Rj * Rj ? umax : 0.0) : umax * (1 - r2 / (R * R));
        f.x.insert(f.x.end(), {x, y, z});
        f.u.insert(f.u.end(), {0.0, 0.0, u});
        f.vol.push_back(s * s * s);
        f.p.push_back(p0 - G * z);
      }
  return f;
}

}  // namespace

TEST(PlaneFlux, PoiseuilleFlowRateAndPressureDrop) {
  const double R = 5e-3, L = 20e-3, s = 0.2e-3, umax = 0.8, G = 2000.0;  // G in Pa/m
  Lattice f = pipe(R, L, s, umax, G);
  Plane up{"up", Vec3(0, 0, 5e-3), Vec3::UnitZ(), R};
  Plane down{"down", Vec3(0, 0, 15e-3), Vec3::UnitZ(), R};
  PlaneSample a = sample_plane(up, 2 * s, f.x, f.u, f.vol, &f.p);
  PlaneSample b = sample_plane(down, 2 * s, f.x, f.u, f.vol, &f.p);
  // Q = pi R^2 umax / 2; the lattice's disc area differs from pi R^2 by < 1 % at R / s = 25.
  const double Q = M_PI * R * R * umax / 2;
  EXPECT_NEAR(a.flow, Q, 0.01 * Q);
  EXPECT_NEAR(b.flow, Q, 0.01 * Q);
  // Linear pressure, symmetric slab: the drop is G * 10 mm exactly (to rounding).
  EXPECT_NEAR(a.pressure - b.pressure, G * 10e-3, 1e-9);
  EXPECT_NEAR(a.max_velocity, umax, 0.01 * umax);
  // A reversed normal reverses the flow.
  Plane rev{"rev", up.centre, -Vec3::UnitZ(), R};
  EXPECT_NEAR(sample_plane(rev, 2 * s, f.x, f.u, f.vol, nullptr).flow, -a.flow, 1e-15);
}

TEST(PlaneFlux, PlugJetEffectiveOrificeArea) {
  // Jet of radius 3 mm at 1.5 m/s in a still 10 mm pipe: EOA = Q / v_max = pi Rj^2.
  const double R = 10e-3, Rj = 3e-3, s = 0.2e-3;
  Lattice f = pipe(R, 4e-3, s, 1.5, 0.0, Rj);
  PlaneSample j =
      sample_plane({"vc", Vec3(0, 0, 2e-3), Vec3::UnitZ(), R}, 2 * s, f.x, f.u, f.vol, nullptr);
  const double eoa = j.flow / j.max_velocity;
  EXPECT_NEAR(eoa, M_PI * Rj * Rj, 0.02 * M_PI * Rj * Rj);  // lattice disc of 15 spacings: 2 %
}

TEST(PlaneFlux, PlaneCuttingNoFluidIsNamed) {
  Lattice f = pipe(2e-3, 4e-3, 0.5e-3, 1.0, 0.0);
  try {
    sample_plane({"aortic_root", Vec3(0, 0, 0.1), Vec3::UnitZ(), 2e-3}, 1e-3, f.x, f.u, f.vol,
                 nullptr);
    FAIL() << "no error";
  } catch (const vsph::Error& e) {
    EXPECT_NE(std::string(e.what()).find("plane aortic_root cuts no fluid"), std::string::npos);
  }
}
