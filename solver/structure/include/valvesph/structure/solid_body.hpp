// The state of one total-Lagrangian elastic body: one array per field, no algorithms.
#pragma once
#include <cstdint>
#include <vector>

#include "valvesph/structure/half_pairs.hpp"
#include "valvesph/structure/neo_hookean.hpp"
#include "valvesph/structure/pair_simd.hpp"

namespace vsph::structure {

/// One reference neighbour j of particle i, fixed for the whole run (total-Lagrangian).
struct RefPair {
  int32_t j = 0;
  Vec3 shift = Vec3::Zero();  // periodic lattice shift: x_j + shift is the image of j near i
  Vec3 X = Vec3::Zero();      // X_j + shift - X_i in the reference configuration
  double w = 0.0;             // W(|X_ij|)
  Vec3 g_ij = Vec3::Zero();   // corrected reference gradient of particle i (eq. 3 correction)
  Vec3 g_ji = Vec3::Zero();   // corrected reference gradient of particle j for the same pair
};

struct SolidBody {
  std::vector<Vec3> X;      // reference positions (m)
  std::vector<Vec3> x;      // current positions (m)
  std::vector<Vec3> v;      // velocities (m/s)
  std::vector<Vec3> force;  // total force of this step (N)
  std::vector<double> volume, mass;
  std::vector<uint8_t> fixed;    // 1: position prescribed (clamp, annulus)
  std::vector<int32_t> body_id;  // contact body (leaflet id, block id)
  std::vector<int32_t> bond;     // reference neighbours only within the same bond group
  std::vector<Vec3> normal0;     // reference outward unit normal (surface particles, else 0)
  std::vector<double> area0;     // reference surface area carried by the particle (m^2)
  std::vector<uint8_t> loaded;   // 1: the transvalvular pressure acts here
  // Per-particle derived fields (updated each step).
  // F only: the stress and cof F are functions of it (first_piola, cofactor in
  // tlsph_deformation.hpp), computed where needed instead of stored each step
  std::vector<Mat3> F;
  // Reference neighbourhoods: pairs of particle i are pairs[offset[i] .. offset[i+1]).
  std::vector<int32_t> offset;
  std::vector<RefPair> pairs;
  // The same pairs compacted for the per-step loops (built with them): neighbour index and
  // a_k = V_j grad_i W_ij, the volume-weighted uncorrected kernel gradient (3 doubles per pair,
  // a quarter of RefPair's memory traffic). The correction B_i^-1 is applied once per particle
  // instead of per pair: F_i = (sum_j x_ij (x) a_k) B_i^-1 (tlsph_deformation.cpp); the force
  // pass visits each pair once instead (`half`, tlsph_stress_force.cpp).
  // Double precision: single would cost the exact reproduction of linear fields (F error 3e-8
  // instead of 1e-15).
  std::vector<int32_t> pair_j;
  std::vector<double> pair_a;
  std::vector<Mat3> BinvT;  // B_i^-T, the gradient correction (tlsph_reference.hpp)
  HalfPairs half;           // each pair once, for the force pass (half_pairs.hpp)
  // Per-step products of the per-particle matrices with B_i^-T (update_deformation), stored
  // as padded columns for the pair loops (pair_simd.hpp).
  std::vector<simd::Columns3> PB;            // P_i B_i^-T
  std::vector<simd::Columns3> CB;            // J_i F_i^-T B_i^-T
  std::vector<simd::V4> x_padded, v_padded;  // x, v as padded registers (pair-pass scratch)
  bool shifted = false;                      // some pair has a periodic lattice shift

  size_t size() const { return X.size(); }
  /// Appends a particle at rest in its reference position.
  void add(const Vec3& X0, double vol, double m, int32_t body = 0, bool is_fixed = false,
           int32_t bond_group = 0);
  /// Sizes derived arrays to the particle count.
  void resize_derived();
  Vec3 momentum() const;
  double kinetic_energy() const;
};

}  // namespace vsph::structure
