// Kernel-gradient correction (Bonet & Lok 1999): L_i = (sum_j V_j grad_i W_ij (x_j - x_i)^T)^-1,
// so that sum_j V_j (f_j - f_i) L_i grad_i W_ij is exact for linear f.
#pragma once
#include <cstddef>

#include "valvesph/solver/cell_grid.hpp"
#include "valvesph/solver/kernel.hpp"

namespace vsph::solver {

/// Fills L (9 values per particle, row-major, indexed like pos) for particles [begin, end)
/// from neighbours in `mask`, with volumes `volume`. Where the moment matrix is near singular
/// (|det| below `min_det` of the full-support value) L is the identity.
void kernel_gradient_correction(const CellGrid& grid, const WendlandC2& kernel, const double* pos,
                                const double* volume, size_t begin, size_t end, BodyMask mask,
                                double* L, double min_det = 1e-3);

/// Inverts a 3x3 row-major matrix; returns false (and leaves out untouched) if |det| <= eps.
bool invert3(const double* m, double* out, double eps);

}  // namespace vsph::solver
