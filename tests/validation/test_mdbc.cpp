// mDBC walls (fluid/wall_mdbc.hpp, English et al. 2022) against DBC in the same 2-D cases
// (x-y plane; walls with normals and layers as the particles stage writes them):
// - a fluid block thrown onto the tank bottom at 0.1 and 0.2 c0 (no gravity): at 0.2 c0 DBC
//   blows up (over-compression in the corners) where mDBC runs through without a leak;
// - checkpoint/resume with mDBC walls bit-identical, both integrators.
// The hydrostatic tank with mDBC (bottom pressure against rho0 g (H - dp/2), from rest and from
// the hydrostatic density, 2-D and 3-D, the bottom layer's gap) is in test_hydrostatic.cpp.
// The file runs in about 1 s of CPU.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <vector>

#include "sph_case.hpp"
#include "valvesph/solver/fluid/wall_leak.hpp"
#include "valvesph/solver/run/checkpoint.hpp"

using namespace vsph::solver;

namespace {

constexpr double kRho0 = 1000.0;

struct Outcome {
  double max_past_dp = -1e9;  // furthest past the lumen surface over the run, dp
  size_t max_leaked = 0;
  long steps = 0;
};

fluid::FluidParams water(double c0, const std::string& walls) {
  fluid::FluidParams p;
  p.terms.sps = false;  // laminar only (the case default adds SPS)
  p.eos.rho0 = kRho0;
  p.eos.c0 = c0;
  p.viscosity = 0.0;
  p.terms.laminar = false;
  p.terms.alpha = 0.05;  // artificial viscosity damps the start-up waves
  p.terms.density_diffusion = "fourtakas2019";
  p.wall_boundary = walls;
  return p;
}

void track_leaks(const System& s, Outcome& o) {
  const fluid::WallLeakReport r = fluid::find_wall_leaks(s, body_bit(s.store.body_index("fluid")),
                                                         fluid::leak_check_walls(s.store), {});
  o.max_past_dp = std::max(o.max_past_dp, r.max_distance / s.spacing);
  o.max_leaked = std::max(o.max_leaked, r.leaked);
}

// Water column H deep in a tank W wide under gravity, at rest at rho0.
constexpr double kH = 0.1, kW = 0.06, kG = 9.81;

// The column's system (fluid model set up, nothing run).
void hydrostatic_tank(System& s, TimeIntegrator& integ, const std::string& walls) {
  testcase::add_tank_xy(s, kW, kH, 1.3 * kH, kH / 15, kRho0, false);
  s.gravity = {0, -kG, 0};
  s.add(std::make_unique<fluid::FluidModel>(water(10 * std::sqrt(2 * kG * kH), walls)));
  integ.setup(s);
}

StepControl scheme_control(Scheme scheme) {
  StepControl c;
  c.dt_max = 1.0;
  c.scheme = scheme;
  return c;
}

// A fluid block (W_b x H_b, lattice) at speed U towards the tank bottom, gap 2 dp, no gravity;
// the tank is 2 W_b wide so the block spreads sideways; run until t_end.
Outcome impact(const std::string& walls, Scheme scheme, double U, double c0, double t_end) {
  const double dp = 0.002, Wt = 0.08, Wb = 0.04, Hb = 0.03, y0 = 2 * dp;
  System s;
  testcase::add_tank_xy(s, Wt, 0.0, y0 + Hb + 20 * dp, dp, kRho0, false);
  // The block: lattice cells of the lumen between y0 and y0 + Hb, centred in x.
  {
    ParticleStore& st = s.store;
    std::vector<double> pts;
    const long i0 = std::lround((0.5 * Wt - 0.5 * Wb) / dp), ni = std::lround(Wb / dp);
    const long j0 = std::lround(y0 / dp), nj = std::lround(Hb / dp);
    for (long j = j0; j < j0 + nj; ++j)
      for (long i = i0; i < i0 + ni; ++i)
        pts.insert(pts.end(), {(i + 0.5) * dp, (j + 0.5) * dp, 0.0});
    const size_t q = st.append(0, pts.size() / 3);
    std::copy(pts.begin(), pts.end(), st.real("position") + 3 * q);
    std::fill_n(st.real("mass") + q, pts.size() / 3, kRho0 * dp * dp);
  }
  fluid::FluidParams p = water(c0, walls);
  p.terms.alpha = 0.1;
  s.add(std::make_unique<fluid::FluidModel>(p));
  StepControl c;
  c.dt_max = 1.0;
  c.scheme = scheme;
  Symplectic integ(c);
  integ.setup(s);
  {
    double* v = s.store.real("velocity");
    const BodyRange& f = s.store.body("fluid");
    for (size_t i = f.begin; i < f.end; ++i) v[3 * i + 1] = -U;
  }
  Outcome o;
  while (s.time < t_end) {
    integ.step(s);
    track_leaks(s, o);
  }
  o.steps = s.step;
  return o;
}

}  // namespace

// A block 20 x 15 particles thrown onto the bottom of a tank twice as wide (no gravity), 12 ms.
// At U = 0.2 c0 the fluid spreading along the bottom slams into the tank's corners: with DBC it
// is compressed there beyond the density band (a blow-up at 8 ms, measured, both schemes);
// mDBC's walls take the fluid's density at once and the run goes through, no particle centre
// more than 0.11 dp past the wall surface. At U = 0.1 c0 both run: DBC keeps the fluid 0.73 dp
// inside the surface, mDBC lets it 0.19-0.21 dp past (printed; mDBC does not repel fluid off
// the wall, its walls continue the fluid's pressure field).
TEST(MdbcValidation, ImpactOnTheBottom) {
  const double c0 = 10.0;
  for (double U : {1.0, 2.0})
    for (const char* w : {"dbc", "mdbc"})
      for (Scheme sc : {Scheme::Symplectic, Scheme::Verlet}) {
        const char* scheme = sc == Scheme::Verlet ? "verlet" : "symplectic";
        Outcome o;
        try {
          o = impact(w, sc, U, c0, 0.012);
        } catch (const BlowUp& e) {
          std::printf("Impact %s %s U %.1f m/s: %s\n", w, scheme, U, e.what());
          EXPECT_EQ(std::string(w), "dbc") << e.what();
          continue;
        }
        std::printf(
            "Impact %s %s U %.1f m/s: max %.3f dp past the wall surface, %zu leaked, "
            "%ld steps\n",
            w, scheme, U, o.max_past_dp, o.max_leaked, o.steps);
        EXPECT_EQ(o.max_leaked, 0u);
        EXPECT_LT(o.max_past_dp, 0.5);  // within the first wall layer's half shell
      }
}

// Checkpoint/resume with mDBC walls: 150 steps, checkpoint, 150 more, against the same 300
// steps from the checkpoint in a fresh system: bit-identical (the wall density is recomputed
// from the fluid at every evaluation, so it carries no history).
TEST(MdbcValidation, ResumeIsBitIdentical) {
  const std::filesystem::path ck =
      std::filesystem::temp_directory_path() / ("mdbc_resume_" + std::to_string(getpid()) + ".h5");
  for (Scheme sc : {Scheme::Symplectic, Scheme::Verlet}) {
    System a, b;
    Symplectic ia(scheme_control(sc)), ib(scheme_control(sc));
    hydrostatic_tank(a, ia, "mdbc");
    hydrostatic_tank(b, ib, "mdbc");
    while (a.step < 150) ia.step(a);
    write_checkpoint(ck, a);
    while (a.step < 300) ia.step(a);
    read_checkpoint(ck, b);
    while (b.step < 300) ib.step(b);
    ASSERT_EQ(a.store.size(), b.store.size());
    EXPECT_EQ(a.time, b.time);
    for (const char* f : {"position", "velocity", "density", "pressure"}) {
      const int nc = a.store.info(f).components;
      const double *x = a.store.real(f), *y = b.store.real(f);
      size_t differ = 0;
      for (size_t i = 0; i < nc * a.store.size(); ++i) differ += x[i] != y[i];
      EXPECT_EQ(differ, 0u) << f << (sc == Scheme::Verlet ? " (verlet)" : " (symplectic)");
    }
  }
  std::filesystem::remove(ck);
}
