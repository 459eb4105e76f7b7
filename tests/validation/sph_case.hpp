// Small helpers that build validation cases: lattices of particles in boxes.
#pragma once
#include <array>
#include <functional>
#include <memory>

#include "valvesph/solver/fluid/fluid_model.hpp"
#include "valvesph/solver/integrator.hpp"

namespace vsph::solver::testcase {

/// Adds lattice particles (lo + (k + 1/2) dp) of body b in [lo, hi) where keep(x) is true.
inline size_t add_lattice(System& s, int b, std::array<double, 3> lo, std::array<double, 3> hi,
                          double dp, const std::function<bool(const double*)>& keep = {}) {
  std::array<long, 3> n;
  for (int a = 0; a < 3; ++a) n[a] = std::lround((hi[a] - lo[a]) / dp);
  std::vector<double> pts;
  for (long k = 0; k < n[2]; ++k)
    for (long j = 0; j < n[1]; ++j)
      for (long i = 0; i < n[0]; ++i) {
        double p[3] = {lo[0] + (i + 0.5) * dp, lo[1] + (j + 0.5) * dp, lo[2] + (k + 0.5) * dp};
        if (keep && !keep(p)) continue;
        pts.insert(pts.end(), p, p + 3);
      }
  size_t first = s.store.append(b, pts.size() / 3);
  double* x = s.store.real("position");
  std::copy(pts.begin(), pts.end(), x + 3 * first);
  return pts.size() / 3;
}

/// A store with bodies "fluid" (0) and "wall" (1) and a position field.
inline void init_store(System& s) {
  s.store.add_body("fluid", "fluid");
  s.store.add_body("wall", "boundary");
  s.store.add_real("position", 3, "m");
}

/// A water column (body 0, fluid_w x fluid_h) in a tank open at the top (body 1: three wall
/// layers below and beside, tank_w wide, walls up to wall_top), periodic across a 9 dp slab
/// in y, under gravity g along -z; the domain reaches domain_top.
inline void add_tank_slab(System& s, double fluid_w, double fluid_h, double tank_w,
                          double wall_top, double domain_top, double dp, double g) {
  init_store(s);
  const double depth = 9 * dp;  // periodic y: three cells of 2h
  add_lattice(s, 0, {0, 0, 0}, {fluid_w, depth, fluid_h}, dp);
  add_lattice(s, 1, {-3 * dp, 0, -3 * dp}, {tank_w + 3 * dp, depth, wall_top}, dp,
              [&](const double* p) { return p[0] < 0 || p[0] > tank_w || p[2] < 0; });
  Domain d;
  d.lo = {-3 * dp, 0, -3 * dp};
  d.hi = {tank_w + 3 * dp, depth, domain_top};
  d.periodic = {false, true, false};
  s.spacing = dp;
  s.configure(d, 1.4 * dp);
  s.gravity = {0, 0, -g};
}

/// A channel 0 < y < L (body 0) between two walls of three layers (body 1), periodic in x and z
/// across a 9 dp slab (three cells of 2h), h = 1.4 dp, no gravity.
inline void add_channel_slab(System& s, double L, double dp) {
  init_store(s);
  const double w = 9 * dp;
  add_lattice(s, 0, {0, 0, 0}, {w, L, w}, dp);
  add_lattice(s, 1, {0, -3 * dp, 0}, {w, 0, w}, dp);
  add_lattice(s, 1, {0, L, 0}, {w, L + 3 * dp, w}, dp);
  Domain d;
  d.lo = {0, -3 * dp, 0};
  d.hi = {w, L + 3 * dp, w};
  d.periodic = {true, false, true};
  s.spacing = dp;
  s.configure(d, 1.4 * dp);
}

/// Sets the fluid's density to the hydrostatic state p = rho0 g (surface_z - z) through the EOS,
/// so a column at rest does not fall first.
inline void start_hydrostatic(System& s, const fluid::TaitEos& eos, double g, double surface_z) {
  double* rho = s.store.real("density");
  const double* x = s.store.real("position");
  const BodyRange& f = s.store.body("fluid");
  for (size_t i = f.begin; i < f.end; ++i)
    rho[i] = eos.density(eos.rho0 * g * (surface_z - x[3 * i + 2]));
}

/// A straight pipe (r_in = 0) or annulus r_in < r < r_out along z, periodic over 9 dp: fluid
/// (body 0) on the cell-centred lattice of the cross-section, as the particles stage fills a
/// lumen before relaxing the fluid next to the wall; walls (body 1) of three layers of rings
/// laid as the stage lays them (docs/contracts.md: layer k at (k + 1/2) dp outside the lumen
/// surface, normal out of the lumen, volume the layer's shell per particle, mass rho0 volume).
/// No gravity; h = 1.4 dp.
inline void add_annular_pipe(System& s, double r_in, double r_out, double dp, double rho0) {
  init_store(s);
  const double depth = 9 * dp, two_pi = 2 * 3.14159265358979323846;
  const double half = r_out + 3 * dp;
  add_lattice(s, 0, {-half, -half, 0}, {half, half, depth}, dp, [&](const double* p) {
    const double r = std::hypot(p[0], p[1]);
    return r < r_out && r > r_in;
  });
  std::vector<double> wl, nl, vol;
  std::vector<int32_t> layer;
  // Outer wall: rings outside r_out, normal +r; inner wall: inside r_in, normal -r (to the axis).
  for (int side : {1, -1}) {
    if (side < 0 && r_in <= 0.0) continue;
    for (int k = 0; k < 3; ++k) {
      const double rk = (side > 0 ? r_out : r_in) + side * (k + 0.5) * dp;
      if (rk <= 0.0) continue;
      const long n = std::max(1L, std::lround(two_pi * rk / dp));
      for (long kz = 0; kz < 9; ++kz)
        for (long j = 0; j < n; ++j) {
          const double a = two_pi * (j + 0.5 * (kz % 2)) / n;
          wl.insert(wl.end(), {rk * std::cos(a), rk * std::sin(a), (kz + 0.5) * dp});
          nl.insert(nl.end(), {side * std::cos(a), side * std::sin(a), 0.0});
          vol.push_back(two_pi * rk * dp * dp / n);
          layer.push_back(k);
        }
    }
  }
  ParticleStore& st = s.store;
  st.add_real("normal", 3, "1", {"wall"});
  st.add_int("layer", 1, "1", {"wall"});
  st.add_real("volume", 1, "m^3", {"wall"});
  st.add_real("mass", 1, "kg");
  const size_t w0 = st.append(1, vol.size());
  std::copy(wl.begin(), wl.end(), st.real("position") + 3 * w0);
  std::copy(nl.begin(), nl.end(), st.real("normal") + 3 * w0);
  std::copy(layer.begin(), layer.end(), st.ints("layer") + w0);
  std::copy(vol.begin(), vol.end(), st.real("volume") + w0);
  for (size_t i = 0; i < vol.size(); ++i) st.real("mass")[w0 + i] = rho0 * vol[i];
  Domain d;
  d.lo = {-half, -half, 0};
  d.hi = {half, half, depth};
  d.periodic = {false, false, true};
  s.spacing = dp;
  s.configure(d, 1.4 * dp);
}

/// Sets component `axis` of the fluid's (body "fluid") velocity to u(position).
inline void set_fluid_velocity(System& s, int axis, const std::function<double(const double*)>& u) {
  double* v = s.store.real("velocity");
  const double* x = s.store.real("position");
  const BodyRange& f = s.store.body("fluid");
  for (size_t i = f.begin; i < f.end; ++i) v[3 * i + axis] = u(x + 3 * i);
}

}  // namespace vsph::solver::testcase

namespace vsph::solver::testcase {

/// A tank open at the top, vertical axis y (the caller sets gravity): the lumen 0 < x < W, y > 0,
/// water 0 < y < H on the lattice, three wall layers below and beside up to wall_top carrying
/// normal and layer as the particles stage writes them (docs/contracts.md: layer k lies
/// (k + 1/2) dp outside the lumen surface, normal out of the lumen; corners: the Chebyshev layer
/// and the normalised sum of the face normals). 2-D in x-y (mass rho0 dp^2 per unit depth) or,
/// with slab, a 3-D slab periodic in z across 9 dp (three cells of 2h; mass rho0 dp^3).
inline void add_tank_xy(System& s, double W, double H, double wall_top, double dp, double rho0,
                        bool slab) {
  init_store(s);
  std::vector<double> fl, wl, nl;
  std::vector<int32_t> layer;
  const long nx = std::lround(W / dp), ny = std::lround(wall_top / dp), nh = std::lround(H / dp);
  const long nz = slab ? 9 : 1;
  for (long k = 0; k < nz; ++k)
    for (long j = -3; j < ny; ++j)
      for (long i = -3; i < nx + 3; ++i) {
        const double p[3] = {(i + 0.5) * dp, (j + 0.5) * dp, slab ? (k + 0.5) * dp : 0.0};
        const long ox = i < 0 ? -i : i >= nx ? i - nx + 1 : 0, oy = j < 0 ? -j : 0;
        if (ox == 0 && oy == 0) {
          if (j < nh) fl.insert(fl.end(), p, p + 3);
          continue;
        }
        const double n[3] = {ox ? (i < 0 ? -1.0 : 1.0) : 0.0, oy ? -1.0 : 0.0, 0.0};
        const double len = std::hypot(n[0], n[1]);
        wl.insert(wl.end(), p, p + 3);
        nl.insert(nl.end(), {n[0] / len, n[1] / len, 0.0});
        layer.push_back(static_cast<int32_t>(std::max(ox, oy) - 1));
      }
  ParticleStore& st = s.store;
  const size_t f0 = st.append(0, fl.size() / 3);
  std::copy(fl.begin(), fl.end(), st.real("position") + 3 * f0);
  st.add_real("normal", 3, "1", {"wall"});
  st.add_int("layer", 1, "1", {"wall"});
  const size_t w0 = st.append(1, wl.size() / 3);
  std::copy(wl.begin(), wl.end(), st.real("position") + 3 * w0);
  std::copy(nl.begin(), nl.end(), st.real("normal") + 3 * w0);
  std::copy(layer.begin(), layer.end(), st.ints("layer") + w0);
  st.add_real("mass", 1, "kg");
  std::fill_n(st.real("mass"), st.size(), rho0 * dp * dp * (slab ? dp : 1.0));
  Domain d;
  d.lo = {-3 * dp, -3 * dp, slab ? 0.0 : -dp};
  d.hi = {W + 3 * dp, wall_top + 2 * dp, slab ? 9 * dp : dp};
  d.periodic = {false, false, slab};
  s.spacing = dp;
  s.configure(d, 1.4 * dp, slab ? 3 : 2);
}

}  // namespace vsph::solver::testcase
