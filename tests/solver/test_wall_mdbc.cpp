// mDBC wall density (fluid/wall_mdbc.hpp): a wall under a fluid lattice carrying a linear
// density field takes the field's value at its own position exactly (any layer, a tilted
// normal, values below rho0 not clamped); Shepard fallback with too few fluid neighbours; rho0
// with none; walls without normal/layer refused; the fluid model with wall_boundary mdbc sets
// wall densities at each evaluation and does not integrate them.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "valvesph/core/check.hpp"
#include "valvesph/solver/fluid/fluid_model.hpp"
#include "valvesph/solver/fluid/wall_mdbc.hpp"
#include "valvesph/solver/integrator.hpp"

using namespace vsph::solver;

namespace {

constexpr double kDp = 1e-3, kRho0 = 1000.0;

// rho = rho0 (1 + g . x / dp): decreasing downwards, so the walls below lie under rho0.
double linear_rho(const double* x) {
  return kRho0 * (1.0 + (0.003 * x[0] - 0.002 * x[1] + 0.004 * x[2]) / kDp);
}

struct Lattice {
  System s;
  int fluid = 0, wall = 1;
  // Fluid 14 x 14 x 8 cells above z = 0 (centred on x = y = 0), mass rho0 dp^3, density linear.
  explicit Lattice(bool with_normals = true) {
    s.store.add_body("fluid", "fluid");
    s.store.add_body("wall", "boundary");
    s.store.add_real("position", 3, "m");
    s.store.add_real("mass", 1, "kg");
    s.store.add_real("density", 1, "kg/m^3");
    if (with_normals) {
      s.store.add_real("normal", 3, "1");
      s.store.add_int("layer", 1, "1");
    }
    for (int k = 0; k < 8; ++k)
      for (int j = -7; j < 7; ++j)
        for (int i = -7; i < 7; ++i) {
          const double p[3] = {(i + 0.5) * kDp, (j + 0.5) * kDp, (k + 0.5) * kDp};
          const size_t q = s.store.append(fluid, 1);
          for (int a = 0; a < 3; ++a) s.store.real("position")[3 * q + a] = p[a];
          s.store.real("mass")[q] = kRho0 * kDp * kDp * kDp;
          s.store.real("density")[q] = linear_rho(p);
        }
    Domain d;
    d.lo = {-12 * kDp, -12 * kDp, -12 * kDp};
    d.hi = {12 * kDp, 12 * kDp, 12 * kDp};
    s.spacing = kDp;
    s.configure(d, 1.4 * kDp);
  }
  size_t add_wall(double x, double y, double z, const double* n = nullptr, int layer = 0) {
    const size_t q = s.store.append(wall, 1);
    const double p[3] = {x, y, z};
    for (int a = 0; a < 3; ++a) s.store.real("position")[3 * q + a] = p[a];
    s.store.real("mass")[q] = kRho0 * kDp * kDp * kDp;
    s.store.real("density")[q] = kRho0;
    if (n) {
      for (int a = 0; a < 3; ++a) s.store.real("normal")[3 * q + a] = n[a];
      s.store.ints("layer")[q] = layer;
    }
    return q;
  }
  fluid::MdbcStats update() {
    s.grid.sort(s.store);
    return fluid::mdbc_wall_density(s, body_bit(fluid), body_bit(wall), kRho0);
  }
  // The wall particles in store order after the sort (fluid first, then the wall body).
  const double* wall_x(size_t k) const {
    return s.store.real("position") + 3 * (s.store.body(wall).begin + k);
  }
  double wall_rho(size_t k) const { return s.store.real("density")[s.store.body(wall).begin + k]; }
};

}  // namespace

TEST(WallMdbc, GhostNodeIsTheMirrorThroughTheSurface) {
  const double x[3] = {0, 0, -2.5e-3}, n[3] = {0, 0, -1};
  double g[3];
  fluid::mdbc_ghost_node(x, n, 2, kDp, g);  // layer 2: surface 2.5 dp above, ghost 2.5 dp above it
  EXPECT_DOUBLE_EQ(g[0], 0.0);
  EXPECT_DOUBLE_EQ(g[2], 2.5e-3);
}

TEST(WallMdbc, LinearDensityIsExtrapolatedExactly) {
  Lattice L;
  const double down[3] = {0, 0, -1};
  double tilted[3] = {0.2, -0.1, -1.0};
  const double len = std::sqrt(0.05 + 1.0);
  for (double& v : tilted) v /= len;
  for (int k = 0; k < 3; ++k) L.add_wall(0.5 * kDp, 0.5 * kDp, -(k + 0.5) * kDp, down, k);
  L.add_wall(-1.5 * kDp, 1.5 * kDp, -1.5 * kDp, tilted, 1);
  const fluid::MdbcStats st = L.update();
  EXPECT_EQ(st.linear, 4u);
  EXPECT_EQ(st.shepard + st.dry, 0u);
  bool below_rho0 = false;
  for (size_t k = 0; k < 4; ++k) {
    const double want = linear_rho(L.wall_x(k));
    EXPECT_NEAR(L.wall_rho(k), want, 1e-9 * kRho0) << "wall particle " << k;
    below_rho0 = below_rho0 || L.wall_rho(k) < kRho0;
  }
  EXPECT_TRUE(below_rho0) << "the test field should put some walls under rho0 (not clamped)";
}

TEST(WallMdbc, ShepardWithOneFluidNeighbourAndRho0WithNone) {
  Lattice L;
  // A lone fluid particle far below the lattice, density 1010.
  const size_t q = L.s.store.append(L.fluid, 1);
  double* x = L.s.store.real("position") + 3 * q;
  x[0] = x[1] = x[2] = -10 * kDp;
  L.s.store.real("mass")[q] = kRho0 * kDp * kDp * kDp;
  L.s.store.real("density")[q] = 1010.0;
  // Its only neighbour: a wall 2 dp above it, normal up (out of the lumen), layer 0: the ghost
  // lies 1 dp below the wall, 1 dp from the lone particle (support 2.8 dp).
  const double up[3] = {0, 0, 1}, down[3] = {0, 0, -1};
  L.add_wall(-10 * kDp, -10 * kDp, -8 * kDp, up, 0);
  // No fluid near: a wall at the bottom of the box whose ghost lies 11 dp below the lattice.
  L.add_wall(6 * kDp, 6 * kDp, -11.5 * kDp, down, 0);
  const fluid::MdbcStats st = L.update();
  EXPECT_EQ(st.linear, 0u);
  EXPECT_EQ(st.shepard, 1u);
  EXPECT_EQ(st.dry, 1u);
  for (size_t k = 0; k < 2; ++k) {
    if (L.wall_x(k)[2] < -10 * kDp)
      EXPECT_DOUBLE_EQ(L.wall_rho(k), kRho0);  // dry: the reference density
    else
      EXPECT_DOUBLE_EQ(L.wall_rho(k), 1010.0);  // Shepard value, no gradient
  }
}

TEST(WallMdbc, WallsWithoutNormalsAreRefused) {
  Lattice L(false);
  L.add_wall(0.0, 0.0, -0.5 * kDp);
  L.s.grid.sort(L.s.store);
  try {
    fluid::mdbc_walls(L.s.store, body_bit(L.wall));
    FAIL() << "expected an error";
  } catch (const vsph::Error& e) {
    EXPECT_NE(std::string(e.what()).find("body wall"), std::string::npos) << e.what();
  }
}

TEST(WallMdbc, FluidModelSetsWallDensityEachEvaluation) {
  Lattice L;
  const double down[3] = {0, 0, -1};
  for (int k = 0; k < 3; ++k) L.add_wall(0.5 * kDp, 0.5 * kDp, -(k + 0.5) * kDp, down, k);
  fluid::FluidParams p;
  p.terms.sps = false;  // laminar only (the case default adds SPS)
  p.eos.rho0 = kRho0;
  p.eos.c0 = 10;
  p.wall_boundary = "mdbc";
  auto* fm = static_cast<fluid::FluidModel*>(&L.s.add(std::make_unique<fluid::FluidModel>(p)));
  Symplectic integ(StepControl{});
  integ.setup(L.s);
  EXPECT_FALSE(L.s.body_dynamics(L.wall).integrate_density);
  EXPECT_EQ(fm->mdbc_mask(), body_bit(L.wall));
  integ.evaluate(L.s);
  EXPECT_EQ(fm->mdbc_stats().linear, 3u);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(L.wall_rho(k), linear_rho(L.wall_x(k)), 1e-9 * kRho0);
    // The wall's pressure follows from the equation of state, as for DBC.
    EXPECT_DOUBLE_EQ(L.s.store.real("pressure")[L.s.store.body(L.wall).begin + k],
                     p.eos.pressure(L.wall_rho(k)));
  }
  fluid::FluidParams bad = p;
  bad.wall_boundary = "ghost";
  System s2;
  s2.store.add_body("fluid", "fluid");
  s2.store.add_real("position", 3, "m");
  s2.store.append(0, 1);
  s2.spacing = kDp;
  Domain d2;
  d2.hi = {0.01, 0.01, 0.01};
  s2.configure(d2, 1.4 * kDp);
  s2.add(std::make_unique<fluid::FluidModel>(bad));
  Symplectic integ2(StepControl{});
  EXPECT_THROW(integ2.setup(s2), vsph::Error);
}
