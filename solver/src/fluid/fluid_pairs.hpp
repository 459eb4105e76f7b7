// The fluid's pair arithmetic for one particle i over its gathered neighbours, in fixed lanes:
// neighbour k adds to partial sum k % kLanes, the partial sums are added in lane order at the
// end. The order depends only on the neighbour list, so results do not depend on the thread
// count (the compiler vectorises across the lanes and does not reassociate).
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "valvesph/solver/fluid/terms.hpp"
#include "valvesph/solver/neighbour_list.hpp"

namespace vsph::solver::fluid {

/// Per-particle data the pair loop reads for a neighbour j, packed in one record of kPack
/// values so that a pair touches one cache line: velocity, density, pressure, mass, volume m/rho,
/// 1 for fluid (0 for boundary) — the first kFetched, loaded together — then the velocity the
/// viscous terms see (a fluid's own, a wall's no-slip ghost velocity).
constexpr size_t kPack = 12, kFetched = 8;
enum : size_t { kV = 0, kRho = 3, kP = 4, kM = 5, kVol = 6, kFluid = 7, kVvis = 8 };

/// Neighbours of one particle: index and x_i - x_j, r^2 as arrays, padded with entries that
/// add exactly zero (j = i, r^2 beyond the support, so F = 0) to a multiple of kLanes.
template <class T>
struct PairBatch : NeighbourList<T> {
  static constexpr size_t kLanes = 32 / sizeof(T);  // 8 floats, 4 doubles
  void pad(uint32_t self, T r2_outside) {
    this->reserve(this->n + kLanes);
    for (size_t k = this->n; k % kLanes; ++k)
      this->j[k] = self, this->dx[k] = this->dy[k] = this->dz[k] = 0, this->r2[k] = r2_outside;
  }
};

/// The particle i side of the pairs.
template <class T>
struct PairParticle {
  T vx, vy, vz, rho, p, inv_rho;
  T tau[6];           // tau_i / rho_i^2 (SPS)
  bool fluid = true;  // fluid: density diffusion and SPS on
};

template <class T>
struct PairSums {
  T ax = 0, ay = 0, az = 0;  // pressure, artificial viscosity, SPS
  T dr = 0, dd = 0;          // continuity (without the rho_i factor), density diffusion
  T lx = 0, ly = 0, lz = 0;  // laminar viscosity (before the Laplacian normalisation)
  T tr = 0;                  // -sum V_j F r^4 / (r^2 + eta^2), the Laplacian's second moment
};

/// All terms for particle i.
PairSums<float> pair_sums(const PairTerms<float>& c, const PairParticle<float>& i,
                          const PairBatch<float>& b);
PairSums<double> pair_sums(const PairTerms<double>& c, const PairParticle<double>& i,
                           const PairBatch<double>& b);
/// A fixed boundary particle: continuity only, sum V_j F u_ij . x_ij (returned in dr).
PairSums<float> boundary_density_sums(const PairTerms<float>& c, const PairParticle<float>& i,
                                      const PairBatch<float>& b);
PairSums<double> boundary_density_sums(const PairTerms<double>& c, const PairParticle<double>& i,
                                       const PairBatch<double>& b);

}  // namespace vsph::solver::fluid
