// Each reference pair of a total-Lagrangian body once (j > i), for the pair-force pass: the
// pair's force is computed once, added to i and subtracted from j (tlsph_stress_force.cpp).
// The particles are cut into fixed blocks, each summed by one thread into its own accumulators
// and merged in block order, so the sums do not depend on the thread count.
#pragma once
#include <cstdint>
#include <vector>

#include "valvesph/structure/pair_simd.hpp"

namespace vsph::structure {

struct HalfPairs {
  std::vector<int32_t> offset;  // pairs of particle i: [offset[i], offset[i + 1])
  std::vector<int32_t> j;       // the neighbour, j > i (or j == i for a periodic self-image)
  std::vector<double> c;        // V_i V_j grad_i W_ij, uncorrected (3 per pair)
  std::vector<double> shift;    // periodic shift of j's image (3 per pair; empty: none)
  std::vector<int32_t> block;   // block b holds particles [block[b], block[b + 1])
  std::vector<int32_t> reach;   // 1 + the largest j a pair of block b reaches
  std::vector<int32_t> first;   // the first block whose pairs reach into block b
  int32_t max_pairs = 0;        // most pairs of one particle
  std::vector<std::vector<simd::V4>> acc;  // block b's accumulators for [block[b], reach[b])
};

/// Particle p's sum (p in block blk): its own block's accumulator, then those of the earlier
/// blocks whose pairs reach p, in block order (the same bits on any thread count).
inline simd::V4 merged(const HalfPairs& hp, size_t blk, int32_t p) {
  simd::V4 s = hp.acc[blk][size_t(p - hp.block[blk])];
  for (size_t q = size_t(hp.first[blk]); q < blk; ++q)
    if (p < hp.reach[q]) s += hp.acc[q][size_t(p - hp.block[q])];
  return s;
}

}  // namespace vsph::structure
