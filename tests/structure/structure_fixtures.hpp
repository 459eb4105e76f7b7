// Synthetic particle sets for the structure tests (no particle stage needed).
#pragma once
#include <algorithm>

#include "valvesph/structure/solid_body.hpp"
#include "valvesph/structure/solid_stepper.hpp"

namespace vsph::structure::testing {

/// A box of nx x ny x nz particles on a cubic lattice of spacing dp starting at origin + dp/2.
inline void add_box(SolidBody& b, const Vec3& origin, int nx, int ny, int nz, double dp, double rho,
                    int32_t body = 0, int32_t bond = 0) {
  const double V = dp * dp * dp;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        b.add(origin + dp * Vec3(i + 0.5, j + 0.5, k + 0.5), V, rho * V, body, false, bond);
}

/// A sheet's discretisation: `layers` particle layers through `thickness`, columns `spacing`
/// apart in its plane, smoothing length h. Cubic lattice: spacing = thickness / layers; the
/// particle stage's leaflets: the case's spacing, h = smoothing_factor x spacing.
struct SheetLattice {
  double thickness = 0.0, spacing = 0.0, h = 0.0;
  int layers = 0;
  double layer_gap() const { return thickness / layers; }
  static SheetLattice cubic(double thickness, int layers, double h_over_dp) {
    const double dp = thickness / layers;
    return {thickness, dp, h_over_dp * dp, layers};
  }
};

/// The mitral model's step (mitral_model.cpp): the stable step on h, shortened when the closest
/// particles (the layers of a sheet) are nearer than h / 2.
inline double sheet_dt(const SolidModel& m, const SheetLattice& s, double vmax = 0.0) {
  const double closest = std::min({s.spacing, s.layer_gap(), s.h});
  return m.stable_dt(vmax) * std::min(1.0, 2.0 * closest / s.h);
}

}  // namespace vsph::structure::testing
