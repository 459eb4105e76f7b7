#include "valvesph/solver/boundary/ghost_extrapolation.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace vsph::solver::boundary {

namespace {

// Solves the leading n x n block of A X = B (n <= 4, nc right-hand sides) by Gaussian
// elimination with partial pivoting; returns det (0 when singular; X is then unspecified).
double solve(double A[4][4], double B[4][4], int n, int nc) {
  double det = 1.0;
  for (int c = 0; c < n; ++c) {
    int p = c;
    for (int r = c + 1; r < n; ++r)
      if (std::fabs(A[r][c]) > std::fabs(A[p][c])) p = r;
    if (A[p][c] == 0.0) return 0.0;
    if (p != c) {
      std::swap(A[p], A[c]);
      std::swap(B[p], B[c]);
      det = -det;
    }
    det *= A[c][c];
    for (int r = c + 1; r < n; ++r) {
      const double f = A[r][c] / A[c][c];
      for (int k = c; k < n; ++k) A[r][k] -= f * A[c][k];
      for (int k = 0; k < nc; ++k) B[r][k] -= f * B[c][k];
    }
  }
  for (int c = n - 1; c >= 0; --c)
    for (int k = 0; k < nc; ++k) {
      double s = B[c][k];
      for (int j = c + 1; j < n; ++j) s -= A[c][j] * B[j][k];
      B[c][k] = s / A[c][c];
    }
  return det;
}

}  // namespace

namespace {

// One field of a fit: nc components of the per-particle array f; value and grad receive it.
struct FieldFit {
  const double* f;
  int nc;
  double* value;
  double* grad;
  FitResult* res;
};

// Tafuni et al. 2018 (Comput. Methods Appl. Mech. Eng. 342), ghost-node system after Liu & Liu
// 2006: sum_j V_j f_j {W, grad W}_gj = f_g sum_j V_j {W, grad W}_gj
//                                     + grad f_g . sum_j V_j (x_j - x_g) {W, grad W}_gj.
// Every field shares the neighbour pass and the matrix; each gets its own order decision, so
// the results are those of separate fits.
void fit_fields(const CellGrid& grid, const WendlandC2& kernel, const SoaPositions& pos,
                const double* mass, const double* density, BodyMask mask, const double* xg,
                FieldFit* fields, int nf, double det_min) {
  constexpr int kMaxColumns = 4;
  const double h = kernel.h;
  double A[4][4] = {}, B[4][kMaxColumns] = {};
  int col0[2] = {0, 0}, nct = 0;
  for (int k = 0; k < nf; ++k) {
    col0[k] = nct;
    nct += fields[k].nc;
    *fields[k].res = FitResult{};
  }
  // The neighbours gathered first (vectorised distance test); their weights next, in a loop
  // without dependences (vectorised square roots and divisions); then the sums, in their order.
  NeighbourList<double>& nl = thread_neighbour_list<double>();
  gather_at(grid, pos, mask, xg, kNoSelf, nl);
  const int neighbours = static_cast<int>(nl.n);
  static thread_local std::vector<double> scratch;
  if (scratch.size() < 7 * nl.n) scratch.resize(7 * nl.n);
  // vw[a]: V_j times the weights W and h grad_g W = h F (x_g - x_j); col[b]: (x_j - x_g)/h.
  double* vw[4] = {scratch.data(), scratch.data() + nl.n, scratch.data() + 2 * nl.n,
                   scratch.data() + 3 * nl.n};
  double* col[3] = {scratch.data() + 4 * nl.n, scratch.data() + 5 * nl.n,
                    scratch.data() + 6 * nl.n};
  {
    const WendlandC2 kr = kernel;  // locals: the stores below cannot alias them
    const size_t n = nl.n;
    const uint32_t* J = nl.j.data();
    const double *X = nl.dx.data(), *Y = nl.dy.data(), *Z = nl.dz.data(), *R2 = nl.r2.data();
    double *v0 = vw[0], *v1 = vw[1], *v2 = vw[2], *v3 = vw[3], *c0 = col[0], *c1 = col[1],
           *c2 = col[2];
#pragma GCC ivdep  // the stores do not alias the loads (separate arrays)
    for (size_t q = 0; q < n; ++q) {
      const uint32_t j = J[q];
      const double dx = X[q], dy = Y[q], dz = Z[q];
      const double r = std::sqrt(R2[q]);
      const double V = mass[j] / density[j];
      const double F = kr.grad_factor(r) * h;
      v0[q] = V * kr.w(r), v1[q] = V * (F * dx), v2[q] = V * (F * dy), v3[q] = V * (F * dz);
      c0[q] = -dx / h, c1[q] = -dy / h, c2[q] = -dz / h;
    }
  }
  for (int q = 0; q < neighbours; ++q) {
    const size_t j = nl.j[q];
    double fj[kMaxColumns];
    for (int k = 0; k < nf; ++k) {
      FitResult& res = *fields[k].res;
      for (int c = 0; c < fields[k].nc; ++c) {
        const double fc = fields[k].f[fields[k].nc * j + c];
        fj[col0[k] + c] = fc;
        res.lo[c] = q ? std::min(res.lo[c], fc) : fc;
        res.hi[c] = q ? std::max(res.hi[c], fc) : fc;
      }
    }
    const double cq[4] = {1.0, col[0][q], col[1][q], col[2][q]};
    for (int a = 0; a < 4; ++a) {
      const double v = vw[a][q];
      for (int b = 0; b < 4; ++b) A[a][b] += v * cq[b];
      for (int c = 0; c < nct; ++c) B[a][c] += v * fj[c];
    }
  }
  for (int k = 0; k < nf; ++k) fields[k].res->neighbours = neighbours;
  if (neighbours == 0 || !(A[0][0] > 0.0)) return;
  const double shepard = A[0][0];
  double shep[kMaxColumns];
  for (int c = 0; c < nct; ++c) shep[c] = B[0][c] / shepard;
  // Scale by the Shepard sum so that det ~ 1 for a full support whatever the volumes.
  for (auto& row : A)
    for (double& x : row) x /= shepard;
  for (auto& row : B)
    for (double& x : row) x /= shepard;
  const int dim = kernel.dim;  // 2: particles in a z = const plane, no z gradient
  const double det = solve(A, B, 1 + dim, nct);
  for (int k = 0; k < nf; ++k) {
    FieldFit& ff = fields[k];
    const FitResult& res = *ff.res;
    // A gradient the samples support: a linear field f = a + g.x sampled over at least a half
    // support (radius 2h) spans |g_c| 2h in component c, so a fitted |g_c| 2h above twice the
    // neighbours' range is a near-singular system's artefact (a one-sided wall-side support),
    // which extrapolated over 2 buffer depths gave 4.7 m/s from fluid below 0.7 m/s.
    bool supported = true;
    for (int c = 0; c < ff.nc; ++c) {
      double g2 = 0.0;
      for (int a = 0; a < dim; ++a) g2 += B[1 + a][col0[k] + c] * B[1 + a][col0[k] + c];
      const double range = res.hi[c] - res.lo[c];
      const double eps = 1e-9 * std::max(std::fabs(res.lo[c]), std::fabs(res.hi[c]));
      supported = supported && 2.0 * std::sqrt(g2) <= 2.0 * range + eps;
    }
    const bool linear = std::fabs(det) > det_min && std::isfinite(det) && supported;
    ff.res->order = linear ? 1 : 0;
    for (int c = 0; c < ff.nc; ++c) {
      ff.value[c] = linear ? B[0][col0[k] + c] : shep[col0[k] + c];
      for (int a = 0; a < 3; ++a)
        ff.grad[3 * c + a] = linear && a < dim ? B[1 + a][col0[k] + c] / h : 0.0;
    }
  }
}

}  // namespace

FitResult fit_linear(const CellGrid& grid, const WendlandC2& kernel, const SoaPositions& pos,
                     const double* mass, const double* density, BodyMask mask, const double* xg,
                     const double* f, int nc, double* value, double* grad, double det_min) {
  FitResult res;
  FieldFit ff{f, nc, value, grad, &res};
  fit_fields(grid, kernel, pos, mass, density, mask, xg, &ff, 1, det_min);
  return res;
}

std::array<FitResult, 2> fit_linear_pair(const CellGrid& grid, const WendlandC2& kernel,
                                         const SoaPositions& pos, const double* mass,
                                         const double* density, BodyMask mask, const double* xg,
                                         const double* f, double* value, double* grad,
                                         const double* g, double* g_value, double* g_grad,
                                         double det_min) {
  std::array<FitResult, 2> res;
  FieldFit ff[2] = {{f, 1, value, grad, &res[0]}, {g, 3, g_value, g_grad, &res[1]}};
  fit_fields(grid, kernel, pos, mass, density, mask, xg, ff, 2, det_min);
  return res;
}

void bound_to_neighbours(const FitResult& fit, int nc, double* out) {
  if (fit.neighbours == 0) return;
  for (int c = 0; c < nc; ++c) out[c] = std::clamp(out[c], fit.lo[c], fit.hi[c]);
}

void extrapolate(const double* xg, const double* x, int nc, const double* value, const double* grad,
                 double* out) {
  for (int c = 0; c < nc; ++c) {
    double v = value[c];
    for (int a = 0; a < 3; ++a) v += (x[a] - xg[a]) * grad[3 * c + a];
    out[c] = v;
  }
}

}  // namespace vsph::solver::boundary
