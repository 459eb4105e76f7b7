// Synthetic particle sets for the structure tests (no particle stage needed).
#pragma once
#include "valvesph/structure/solid_body.hpp"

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

}  // namespace vsph::structure::testing
