// First-order consistent SPH interpolation at an arbitrary point (a ghost node) and the
// extrapolation of the fitted linear field to another point: how Tafuni et al. 2018 give
// buffer particles the fluid's velocity, density or pressure.
#pragma once
#include <array>

#include "valvesph/solver/cell_grid.hpp"
#include "valvesph/solver/kernel.hpp"
#include "valvesph/solver/neighbour_list.hpp"

namespace vsph::solver::boundary {

/// What a fit could use: order 1 (value and gradient), 0 (Shepard average: too few or badly
/// placed neighbours), -1 (no neighbour in the support; value and gradient untouched).
struct FitResult {
  int order = -1;
  int neighbours = 0;
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};  // range of each component over the neighbours
};

/// Fits value (nc) and gradient (3 x nc, gradient of component c at grad[3 c + a]) at xg of
/// the per-particle field f (n x nc, row-major) from the particles of `mask` (positions `pos`,
/// the store's as x, y, z arrays), with volumes mass / density. The scaled system's determinant
/// must exceed det_min (1 for a full support) for the linear fit; otherwise the Shepard average is
/// returned with a zero gradient. With a 2-D kernel the particles lie in a z = const plane and the
/// z gradient is 0.
FitResult fit_linear(const CellGrid& grid, const WendlandC2& kernel, const SoaPositions& pos,
                     const double* mass, const double* density, BodyMask mask, const double* xg,
                     const double* f, int nc, double* value, double* grad, double det_min = 1e-3);

/// fit_linear of a scalar f (value, grad: 1 + 3 values) and a vector g (g_value, g_grad: 3 + 9)
/// in one neighbour pass, e.g. density and velocity at a velocity inlet's ghost node: the same
/// results (each field's own order and ranges) as two fit_linear calls, at the cost of one.
std::array<FitResult, 2> fit_linear_pair(const CellGrid& grid, const WendlandC2& kernel,
                                         const SoaPositions& pos, const double* mass,
                                         const double* density, BodyMask mask, const double* xg,
                                         const double* f, double* value, double* grad,
                                         const double* g, double* g_value, double* g_grad,
                                         double det_min = 1e-3);

/// Clamps each of nc components of out to the range the fit's neighbours span (Barth &
/// Jespersen 1989, AIAA 89-0366: a reconstruction creates no new extremum).
void bound_to_neighbours(const FitResult& fit, int nc, double* out);

/// The fitted field at x: out = value + (x - xg) . grad (nc components).
void extrapolate(const double* xg, const double* x, int nc, const double* value, const double* grad,
                 double* out);

}  // namespace vsph::solver::boundary
