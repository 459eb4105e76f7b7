// The wall shear stress of the validation cases' walls (body 1) from their fluid (body 0).
#pragma once
#include <vector>

#include "valvesph/solver/fluid/wall_shear_stress.hpp"

namespace vsph::solver::testcase {

/// 3 values per particle, indexed like the store (fluid/wall_shear_stress.hpp).
inline std::vector<double> wall_shear(const System& s, double mu, double rho0) {
  std::vector<double> wss(3 * s.store.size());
  fluid::WallShearParams wp;
  wp.viscosity = mu;
  wp.density = rho0;
  fluid::wall_shear_stress(s, body_bit(1), body_bit(0), wp, wss.data());
  return wss;
}

}  // namespace vsph::solver::testcase
