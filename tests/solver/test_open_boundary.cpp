// Open-boundary buffers (Tafuni et al. 2018): the ghost-node fit is exact for linear fields,
// buffers get the imposed and extrapolated state, particles move between fluid and buffers,
// and a uniform stream passes a duct (periodic across) unchanged.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <random>

#include "plane_and_one_above.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/solver/boundary/buffer_columns.hpp"
#include "valvesph/solver/boundary/ghost_extrapolation.hpp"
#include "valvesph/solver/boundary/open_boundary_model.hpp"
#include "valvesph/solver/fluid/fluid_model.hpp"
#include "valvesph/solver/integrator.hpp"

using namespace vsph::solver;
using namespace vsph::solver::boundary;
using vsph::json;

namespace {

constexpr double kDp = 1e-3;

// Lattice (k + 1/2) dp of body b in x in [x0, x1), y and z in [0, 9 dp) (2-D: z = 0),
// optionally jittered.
void fill(System& s, int b, double x0, double x1, double jitter = 0.0, unsigned seed = 1,
          int dim = 3) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  const long nx = std::lround((x1 - x0) / kDp), nz = dim == 3 ? 9 : 1;
  size_t k = s.store.append(b, static_cast<size_t>(nx * 9 * nz));
  double* x = s.store.real("position");
  for (long i = 0; i < nx; ++i)
    for (long j = 0; j < 9; ++j)
      for (long l = 0; l < nz; ++l, ++k) {
        x[3 * k] = x0 + (i + 0.5) * kDp + u(rng) * kDp;
        x[3 * k + 1] = (j + 0.5) * kDp + u(rng) * kDp;
        x[3 * k + 2] = dim == 3 ? (l + 0.5) * kDp + u(rng) * kDp : 0.0;
      }
}

// A duct along x, periodic in y and z (9 dp; 2-D: y only), of 20 dp: inlet buffer [0, 4 dp),
// fluid, outlet buffer [16 dp, 20 dp). Bodies: fluid 0, inlet_buffer 1, outlet_buffer 2.
struct Duct {
  System s;
  OpenBoundaryModel* ob = nullptr;
  fluid::FluidModel* fm = nullptr;
  Symplectic integ;
};

std::unique_ptr<Duct> duct(OpenBoundaryParams p, double jitter = 0.0, int dim = 3,
                           const std::function<void(System&)>& before_setup = {}) {
  auto d = std::make_unique<Duct>();
  System& s = d->s;
  s.store.add_body("fluid", "fluid");
  s.store.add_body("inlet_buffer", "fluid", {{"depth", 4 * kDp}});
  s.store.add_body("outlet_buffer", "fluid", {{"depth", 4 * kDp}});
  s.store.add_real("position", 3, "m");
  s.store.add_int("opening_id", 1, "1");
  fill(s, 0, 4 * kDp, 16 * kDp, jitter, 1, dim);
  fill(s, 1, 0, 4 * kDp, 0.0, 1, dim);
  fill(s, 2, 16 * kDp, 20 * kDp, 0.0, 1, dim);
  int32_t* oid = s.store.ints("opening_id");
  for (size_t i = 0; i < s.store.size(); ++i) oid[i] = 0;
  const double area = (dim == 3 ? 81 : 9) * kDp * kDp, c = dim == 3 ? 4.5 * kDp : 0.0;
  s.store.attributes["openings"] = {{{"name", "in"},
                                     {"kind", "inlet"},
                                     {"centre", {0, c, c}},
                                     {"normal", {-1, 0, 0}},
                                     {"area", area},
                                     {"diameter", 20 * kDp}},
                                    {{"name", "out"},
                                     {"kind", "outlet"},
                                     {"centre", {20 * kDp, c, c}},
                                     {"normal", {1, 0, 0}},
                                     {"area", area},
                                     {"diameter", 20 * kDp}}};
  // Outlet buffer particles carry opening 1 (the store groups bodies, so body 2 is last).
  const BodyRange& ob = s.store.body(2);
  for (size_t i = ob.begin; i < ob.end; ++i) oid[i] = 1;
  Domain dom;
  dom.lo = {-4 * kDp, 0, dim == 3 ? 0 : -kDp};
  dom.hi = {24 * kDp, 9 * kDp, dim == 3 ? 9 * kDp : kDp};
  dom.periodic = {false, true, dim == 3};
  s.spacing = kDp;
  s.configure(dom, 1.4 * kDp, dim);
  if (dim == 2) {  // mass per unit depth
    s.store.add_real("mass", 1, "kg");
    std::fill_n(s.store.real("mass"), s.store.size(), 1000 * kDp * kDp);
  }
  fluid::FluidParams fp;
  fp.terms.sps = false;  // laminar only (the case default adds SPS)
  fp.eos = p.eos;
  fp.viscosity = 1e-3;
  fp.terms.density_diffusion = "molteni2009";
  if (before_setup) before_setup(s);
  d->ob = static_cast<OpenBoundaryModel*>(&s.add(std::make_unique<OpenBoundaryModel>(p)));
  d->fm = static_cast<fluid::FluidModel*>(&s.add(std::make_unique<fluid::FluidModel>(fp)));
  StepControl sc;
  sc.dt_max = 1.0;
  d->integ = Symplectic(sc);
  d->integ.setup(s);
  return d;
}

OpenBoundaryParams params(double u_in, double p_out) {
  OpenBoundaryParams p;
  p.eos.rho0 = 1000;
  p.eos.c0 = 10;
  OpeningCondition in;
  in.type = OpeningCondition::Type::Velocity;
  in.velocity = [u_in](double) { return u_in; };
  OpeningCondition out;
  out.pressure = p_out;
  p.conditions = {{"in", in}, {"out", out}};
  return p;
}

}  // namespace

TEST(GhostFit, ExactForLinearFieldsWithAHalfSupport) {
  // Jittered particles in x < 0 only; ghost nodes inside and at the edge; f = a + b.x.
  System s;
  s.store.add_body("fluid", "fluid");
  s.store.add_real("position", 3, "m");
  fill(s, 0, -12 * kDp, 0, 0.2, 7);
  Domain dom;
  dom.lo = {-14 * kDp, 0, 0};
  dom.hi = {4 * kDp, 9 * kDp, 9 * kDp};
  dom.periodic = {false, true, true};
  s.configure(dom, 1.4 * kDp);
  s.grid.sort(s.store);
  const size_t n = s.store.size();
  const double* x = s.store.real("position");
  SoaPositions xs;
  xs.assign(x, n);
  std::vector<double> m(n, 1e-6), rho(n, 1000), f(n), v(3 * n);
  const double a = 2.0, b[3] = {300.0, -50.0, 20.0};
  for (size_t i = 0; i < n; ++i) {
    f[i] = a + b[0] * x[3 * i] + b[1] * x[3 * i + 1] + b[2] * x[3 * i + 2];
    for (int c = 0; c < 3; ++c) v[3 * i + c] = (c + 1) * f[i];
  }
  for (double gx : {-6 * kDp, -1.5 * kDp, -0.2 * kDp}) {
    const double xg[3] = {gx, 4.2 * kDp, 3.1 * kDp};
    double val[3], grad[9];
    FitResult r = fit_linear(s.grid, s.kernel, xs, m.data(), rho.data(), kAllBodies, xg, f.data(),
                             1, val, grad);
    ASSERT_EQ(r.order, 1) << "ghost at x = " << gx;
    const double exact = a + b[0] * xg[0] + b[1] * xg[1] + b[2] * xg[2];
    EXPECT_NEAR(val[0], exact, 1e-11);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(grad[k], b[k], 1e-8);
    // Extrapolated one buffer depth beyond the particles: still exact.
    const double xb[3] = {3 * kDp, 1.0 * kDp, 8.0 * kDp};
    double out;
    extrapolate(xg, xb, 1, val, grad, &out);
    EXPECT_NEAR(out, a + b[0] * xb[0] + b[1] * xb[1] + b[2] * xb[2], 1e-10);
    r = fit_linear(s.grid, s.kernel, xs, m.data(), rho.data(), kAllBodies, xg, v.data(), 3, val,
                   grad);
    ASSERT_EQ(r.order, 1);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(val[c], (c + 1) * exact, 1e-10);
      EXPECT_NEAR(grad[3 * c], (c + 1) * b[0], 1e-7);
    }
  }
}

TEST(GhostFit, ShepardWhenTooFewNeighboursAndNothingWhenNone) {
  System s;
  s.store.add_body("fluid", "fluid");
  s.store.add_real("position", 3, "m");
  s.store.append(0, 2);
  double* x = s.store.real("position");
  const double p[6] = {1e-3, 1e-3, 1e-3, 2e-3, 1e-3, 1e-3};  // two particles on a line
  std::copy(p, p + 6, x);
  Domain dom;
  dom.hi = {5e-3, 5e-3, 5e-3};
  s.configure(dom, 1.4e-3);
  s.grid.sort(s.store);
  x = s.store.real("position");
  SoaPositions xs;
  xs.assign(x, 2);
  std::vector<double> m(2, 1e-6), rho(2, 1000), f{1.0, 3.0};
  f[0] = x[0] < 1.5e-3 ? 1.0 : 3.0;
  f[1] = 4.0 - f[0];
  double val = -1, grad[3];
  const double xg[3] = {1.5e-3, 1.2e-3, 1e-3};
  FitResult r = fit_linear(s.grid, s.kernel, xs, m.data(), rho.data(), kAllBodies, xg, f.data(), 1,
                           &val, grad);
  EXPECT_EQ(r.order, 0);
  EXPECT_EQ(r.neighbours, 2);
  EXPECT_NEAR(val, 2.0, 1e-12);  // equidistant: the plain average
  const double far[3] = {4.5e-3, 4.5e-3, 4.5e-3};
  val = -1;
  r = fit_linear(s.grid, s.kernel, xs, m.data(), rho.data(), kAllBodies, far, f.data(), 1, &val,
                 grad);
  EXPECT_EQ(r.order, -1);
  EXPECT_EQ(val, -1);
}

TEST(GhostFit, GradientTheSamplesDoNotSupportFallsBackToShepard) {
  // A plane of particles (f = 0) and one just above it (f = 1): solvable, but its z gradient
  // (~1 / (0.02 dp)) is no linear trend of the samples, whose range is 1.
  System s;
  vsph::solver::testing::plane_and_one_above(s, kDp);
  const double* x = s.store.real("position");
  SoaPositions xs;
  xs.assign(x, 26);
  std::vector<double> m(26, 1e-6), rho(26, 1000), f(26);
  for (size_t i = 0; i < 26; ++i) f[i] = x[3 * i + 2] > 2e-3 + 1e-9 ? 1.0 : 0.0;
  const double xg[3] = {2e-3, 2e-3, 2e-3};
  double val = -1, grad[3];
  FitResult r = fit_linear(s.grid, s.kernel, xs, m.data(), rho.data(), kAllBodies, xg, f.data(), 1,
                           &val, grad, 0.0);
  EXPECT_EQ(r.order, 0);
  EXPECT_EQ(r.lo[0], 0.0);
  EXPECT_EQ(r.hi[0], 1.0);
  EXPECT_GT(val, 0.0);
  EXPECT_LT(val, 0.2);  // the Shepard average: one sample of 26 is 1
  EXPECT_EQ(grad[2], 0.0);
}

TEST(Openings, GeometryAndBadAttributes) {
  json a = {{"openings",
             {{{"name", "ao"},
               {"kind", "outlet"},
               {"centre", {0, 0, 1}},
               {"normal", {0, 0, 2}},
               {"area", 1e-4},
               {"diameter", 0.0113}}}}};
  auto ops = read_openings(a, "p.h5");
  ASSERT_EQ(ops.size(), 1u);
  EXPECT_DOUBLE_EQ(ops[0].normal[2], 1.0);
  ops[0].depth = 0.2, ops[0].reach = 0.5;
  const double x[3] = {0.3, 0.4, 0.9};
  EXPECT_NEAR(ops[0].depth_of(x), 0.1, 1e-12);
  EXPECT_NEAR(ops[0].lateral(x), 0.5, 1e-12);
  EXPECT_FALSE(ops[0].in_zone(x, 0.0));  // on the reach
  const double y[3] = {0.3, 0.3, 0.9};
  EXPECT_TRUE(ops[0].in_zone(y, 0.0));
  json bad = a;
  bad["openings"][0].erase("area");
  EXPECT_THROW(read_openings(bad, "p.h5"), vsph::Error);
  bad = a;
  bad["openings"][0]["kind"] = "side";
  EXPECT_THROW(read_openings(bad, "p.h5"), vsph::Error);
  bad = a;
  bad["openings"].push_back(a["openings"][0]);
  EXPECT_THROW(read_openings(bad, "p.h5"), vsph::Error);
}

TEST(OpenBoundaryModel, ImposesAndExtrapolatesLinearFieldsBoundedAtOutlets) {
  const double pout = 50.0;
  auto d = duct(params(0.02, pout), 0.1);
  System& s = d->s;
  // Linear density and velocity in the fluid (along the duct: y and z are periodic): the
  // buffers must see their continuation.
  auto set_linear = [&]() {
    const BodyRange& f = s.store.body("fluid");
    double* x = s.store.real("position");
    double* rho = s.store.real("density");
    double* v = s.store.real("velocity");
    for (size_t i = f.begin; i < f.end; ++i) {
      rho[i] = 1000 * (1 + 0.5 * x[3 * i]);
      v[3 * i] = 0.02 + 3 * x[3 * i];
      v[3 * i + 1] = -x[3 * i];
      v[3 * i + 2] = 0.0;
    }
  };
  set_linear();
  s.grid.sort(s.store);
  set_linear();
  for (auto& m : s.models) m->begin_step(s);
  d->ob->compute(s);
  const double* x = s.store.real("position");
  const double* rho = s.store.real("density");
  const double* v = s.store.real("velocity");
  const BodyRange& in = s.store.body("inlet_buffer");
  for (size_t i = in.begin; i < in.end; ++i) {
    // Extrapolated density plus rho0 (u - u_f) / c0, u_f the fluid's at the ghost node x_g =
    // 8 dp - x (the mirror across the interface at 4 dp): 0.02 + 3 x_g.
    const double xg = 8 * kDp - x[3 * i], uf = 0.02 + 3 * xg;
    EXPECT_NEAR(rho[i], 1000 * (1 + 0.5 * x[3 * i]) + 1000 * (0.02 - uf) / 10, 1e-9);
    EXPECT_DOUBLE_EQ(v[3 * i], 0.02);
    EXPECT_EQ(v[3 * i + 1], 0.0);
  }
  const BodyRange& out = s.store.body("outlet_buffer");
  fluid::TaitEos eos = params(0, 0).eos;
  // Outlet velocity: the linear continuation, bounded by the range of the fluid velocities
  // within the ghost node's support (the ghost: the particle mirrored across the interface);
  // the density (imposed pressure) is exact.
  const Opening& op = d->ob->openings()[1];
  ASSERT_EQ(op.kind, "outlet");
  const BodyRange& fl = s.store.body("fluid");
  const double support = s.kernel.support();
  int exact = 0, bounded = 0;
  for (size_t i = out.begin; i < out.end; ++i) {
    EXPECT_NEAR(rho[i], eos.density(pout), 1e-12);
    const double back = 2.0 * (op.depth - op.depth_of(x + 3 * i));
    double xg[3], lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
    for (int a = 0; a < 3; ++a) xg[a] = x[3 * i + a] - back * op.normal[static_cast<size_t>(a)];
    for (size_t j = fl.begin; j < fl.end; ++j) {
      double r2 = 0.0;
      for (int a = 0; a < 3; ++a) {
        const double dd = s.domain.separation(xg[a], x[3 * j + a], a);
        r2 += dd * dd;
      }
      if (r2 >= support * support) continue;
      for (int c = 0; c < 2; ++c)
        lo[c] = std::min(lo[c], v[3 * j + c]), hi[c] = std::max(hi[c], v[3 * j + c]);
    }
    const double lin[2] = {0.02 + 3 * x[3 * i], -x[3 * i]};
    for (int c = 0; c < 2; ++c) EXPECT_NEAR(v[3 * i + c], std::clamp(lin[c], lo[c], hi[c]), 1e-12);
    (lin[0] >= lo[0] && lin[0] <= hi[0] ? exact : bounded)++;
  }
  // The field grows along the duct, so past the interface every continuation exceeds the
  // fluid's largest value: the velocity is held there (zero-gradient outflow).
  EXPECT_EQ(exact, 0);
  EXPECT_EQ(bounded, static_cast<int>(out.size()));
  for (const OpeningState& os : d->ob->states()) {
    EXPECT_EQ(os.linear_fits, 4 * 81);
    EXPECT_EQ(os.shepard_fits + os.empty_fits, 0);
  }
}

namespace {

// The id of the particle with the largest id, and where a given id is.
int32_t newest_id(const ParticleStore& st) {
  int32_t newest = -1;
  for (size_t i = 0; i < st.size(); ++i) newest = std::max(newest, st.ints("id")[i]);
  return newest;
}
size_t index_of(const ParticleStore& st, int32_t id) {
  for (size_t i = 0; i < st.size(); ++i)
    if (st.ints("id")[i] == id) return i;
  return st.size();
}
// The particle of body b at lattice point (x, y, z) (within dp / 100), or the store's size.
size_t particle_at(const ParticleStore& st, int b, double x, double y, double z) {
  const double* p = st.real("position");
  for (size_t i = st.body(b).begin; i < st.body(b).end; ++i)
    if (std::fabs(p[3 * i] - x) + std::fabs(p[3 * i + 1] - y) + std::fabs(p[3 * i + 2] - z) <
        0.01 * kDp)
      return i;
  return st.size();
}

}  // namespace

TEST(OpenBoundaryModel, MovesParticlesBetweenFluidAndBuffers) {
  auto d = duct(params(0.0, 0.0));
  System& s = d->s;
  ParticleStore& st = s.store;
  const size_t n0 = st.size(), nf = st.body("fluid").size();
  double* x = st.real("position");
  double* v = st.real("velocity");
  const int32_t* id = st.ints("id");
  // One fluid particle into the outlet zone, one inlet buffer particle past the interface (its
  // column then has room at the outer end), one outlet buffer particle past the opening plane.
  // The inlet buffer moves into the lumen.
  const size_t f = st.body("fluid").end - 1, ib = st.body("inlet_buffer").begin,
               obp = st.body("outlet_buffer").begin;
  for (size_t i = st.body("inlet_buffer").begin; i < st.body("inlet_buffer").end; ++i)
    v[3 * i] = 0.01;
  x[3 * f] = 17 * kDp;
  const double ib_x = x[3 * ib], ib_y = x[3 * ib + 1], ib_z = x[3 * ib + 2];
  x[3 * ib] = 4.2 * kDp;
  // Room for it in the lumen: the fluid particle ahead in its column 0.6 dp away.
  const size_t ahead = particle_at(st, 0, 4.5 * kDp, ib_y, ib_z);
  ASSERT_LT(ahead, st.size());
  x[3 * ahead] = 4.8 * kDp;
  x[3 * obp] = 20.1 * kDp;
  const int32_t id_f = id[f], id_ib = id[ib], id_ob = id[obp];
  s.dt = 0.0;  // no motion
  d->ob->end_step(s);
  EXPECT_EQ(st.size(), n0);                // +1 created, -1 deleted
  EXPECT_EQ(st.body("fluid").size(), nf);  // -1 to the outlet buffer, +1 from the inlet
  auto where = [&](int32_t want) {
    const size_t i = index_of(st, want);
    return i < st.size() ? static_cast<int>(st.ints(ParticleStore::kBodyField)[i]) : -1;
  };
  EXPECT_EQ(where(id_f), st.body_index("outlet_buffer"));
  EXPECT_EQ(where(id_ib), st.body_index("fluid"));
  EXPECT_EQ(where(id_ob), -1);
  // The new inlet particle fills the emptied column's outer end: where the one that left was.
  const size_t k = index_of(st, newest_id(st));
  ASSERT_LT(k, st.size());
  EXPECT_EQ(st.ints(ParticleStore::kBodyField)[k], st.body_index("inlet_buffer"));
  EXPECT_NEAR(st.real("position")[3 * k], ib_x, 1e-15);
  EXPECT_NEAR(st.real("position")[3 * k + 1], ib_y, 1e-15);
  EXPECT_NEAR(st.real("position")[3 * k + 2], ib_z, 1e-15);
  EXPECT_EQ(st.ints("opening_id")[k], 0);
  EXPECT_DOUBLE_EQ(st.real("velocity")[3 * k], 0.01);
  const TransferTally& ti = d->ob->states()[0].tally;
  const TransferTally& to = d->ob->states()[1].tally;
  EXPECT_EQ(ti.n_to_fluid, 1);
  EXPECT_EQ(ti.n_created, 1);
  EXPECT_EQ(to.n_to_buffer, 1);
  EXPECT_EQ(to.n_deleted, 1);
  EXPECT_NEAR(to.deleted, 1000 * kDp * kDp * kDp, 1e-15);
}

TEST(OpenBoundaryModel, ReversedFlowThroughAVelocityZoneCreatesNothing) {
  // Backflow: the inlet buffer moves out of the lumen. A column with room at its outer end is
  // not refilled, the particle past the plane is deleted, and fluid reaching the zone, even
  // just inside its interface (no hysteresis), becomes buffer.
  auto d = duct(params(-0.01, 0.0));
  System& s = d->s;
  ParticleStore& st = s.store;
  double* x = st.real("position");
  double* v = st.real("velocity");
  const BodyRange in = st.body("inlet_buffer");
  for (size_t i = in.begin; i < in.end; ++i) v[3 * i] = -0.01;
  const size_t gone = in.begin, fl = st.body("fluid").begin;  // x = 0.5 dp; x = 4.5 dp
  x[3 * gone] = -0.1 * kDp;
  x[3 * fl] = 3.9 * kDp;
  const int32_t id_gone = st.ints("id")[gone], id_fl = st.ints("id")[fl];
  const size_t n0 = st.size(), nin = in.size();
  s.dt = 0.0;
  d->ob->end_step(s);
  EXPECT_EQ(st.size(), n0 - 1);
  EXPECT_EQ(st.body("inlet_buffer").size(), nin);  // -1 deleted, +1 from the fluid
  EXPECT_EQ(index_of(st, id_gone), st.size());
  EXPECT_EQ(st.ints(ParticleStore::kBodyField)[index_of(st, id_fl)], st.body_index("inlet_buffer"));
  const TransferTally& t = d->ob->states()[0].tally;
  EXPECT_EQ(t.n_created, 0);
  EXPECT_EQ(t.n_deleted, 1);
  EXPECT_EQ(t.n_to_buffer, 1);
}

TEST(OpenBoundaryModel, JitterAboutAnInterfaceOnlyChangesBody) {
  // A buffer particle just past the interface becomes fluid and back: no particle is created
  // while its column has no room at the outer end.
  auto d = duct(params(0.01, 0.0));
  System& s = d->s;
  ParticleStore& st = s.store;
  double* v = st.real("velocity");
  for (size_t i = 0; i < st.size(); ++i) v[3 * i] = 0.01;
  // The innermost particle of the first inlet column (x = 3.5 dp) to just past 4 dp.
  const BodyRange& in = st.body("inlet_buffer");
  size_t top = in.begin;
  for (size_t i = in.begin; i < in.end; ++i)
    if (st.real("position")[3 * i + 1] == st.real("position")[3 * in.begin + 1] &&
        st.real("position")[3 * i + 2] == st.real("position")[3 * in.begin + 2] &&
        st.real("position")[3 * i] > st.real("position")[3 * top])
      top = i;
  const int32_t id = st.ints("id")[top];
  st.real("position")[3 * top] = 4.05 * kDp;
  const double* xt = st.real("position") + 3 * top;
  st.real("position")[3 * particle_at(st, 0, 4.5 * kDp, xt[1], xt[2])] = 4.6 * kDp;  // room
  const size_t n0 = st.size();
  s.dt = 0.0;
  d->ob->end_step(s);
  EXPECT_EQ(st.ints(ParticleStore::kBodyField)[index_of(st, id)], st.body_index("fluid"));
  st.real("position")[3 * index_of(st, id)] = 3.95 * kDp;
  d->ob->end_step(s);
  EXPECT_EQ(st.ints(ParticleStore::kBodyField)[index_of(st, id)], st.body_index("inlet_buffer"));
  EXPECT_EQ(st.size(), n0);
  EXPECT_EQ(d->ob->states()[0].tally.n_created, 0);
}

TEST(OpenBoundaryModel, EmptyColumnSeededAtItsOuterEndUnderInflow) {
  // A whole inlet column gone (its particles moved into the fluid): under inflow it gets one
  // particle dp / 2 inside the plane, copied from a neighbour; under backflow none.
  for (const double u : {0.01, -0.01}) {
    auto d = duct(params(u, 0.0));
    System& s = d->s;
    ParticleStore& st = s.store;
    double* x = st.real("position");
    double* v = st.real("velocity");
    const BodyRange in = st.body("inlet_buffer");
    for (size_t i = in.begin; i < in.end; ++i) v[3 * i] = u;
    const double y0 = x[3 * in.begin + 1], z0 = x[3 * in.begin + 2];
    int moved = 0;
    for (size_t i = in.begin; i < in.end; ++i)
      if (x[3 * i + 1] == y0 && x[3 * i + 2] == z0) {
        x[3 * i] += 4 * kDp;  // 4.5 .. 7.5 dp: fluid now
        ++moved;
      }
    ASSERT_EQ(moved, 4);
    // Room for them: the fluid column ahead moved aside by 0.6 dp.
    for (const double xf : {4.5, 5.5, 6.5, 7.5}) {
      const size_t f = particle_at(st, 0, xf * kDp, y0, z0);
      ASSERT_LT(f, st.size());
      x[3 * f + 2] += 0.6 * kDp;
    }
    s.dt = 0.0;
    d->ob->end_step(s);
    const TransferTally& t = d->ob->states()[0].tally;
    EXPECT_EQ(t.n_to_fluid, 4);
    if (u < 0) {
      EXPECT_EQ(t.n_created, 0);
      continue;
    }
    ASSERT_EQ(t.n_created, 1);
    const size_t k = index_of(st, newest_id(st));
    EXPECT_NEAR(st.real("position")[3 * k], 0.5 * kDp, 1e-15);
    EXPECT_NEAR(st.real("position")[3 * k + 1], y0, 1e-15);
    EXPECT_NEAR(st.real("position")[3 * k + 2], z0, 1e-15);
    EXPECT_EQ(st.ints(ParticleStore::kBodyField)[k], st.body_index("inlet_buffer"));
  }
}

TEST(OpenBoundaryModel, BufferParticleWaitsForRoomInTheLumenAndIsDroppedOneSpacingPast) {
  // An inlet column's inner particle past the interface with a fluid particle 0.05 dp away
  // stays buffer; once that fluid particle has moved on (0.7 dp) it becomes fluid. One still
  // crowded a spacing past the interface is dropped and counted apart from the deletions.
  auto d = duct(params(0.01, 0.0));
  System& s = d->s;
  ParticleStore& st = s.store;
  double* x = st.real("position");
  const int fb = st.body_index("fluid"), ib = st.body_index("inlet_buffer");
  const double y = 0.5 * kDp, z = 0.5 * kDp, y2 = 2.5 * kDp;
  const size_t b1 = particle_at(st, ib, 3.5 * kDp, y, z), f1 = particle_at(st, fb, 4.5 * kDp, y, z);
  const size_t b2 = particle_at(st, ib, 3.5 * kDp, y2, z),
               f2 = particle_at(st, fb, 4.5 * kDp, y2, z);
  ASSERT_LT(std::max({b1, f1, b2, f2}), st.size());
  const int32_t id1 = st.ints("id")[b1], idf1 = st.ints("id")[f1], id2 = st.ints("id")[b2],
                idf2 = st.ints("id")[f2];
  x[3 * b1] = 4.05 * kDp, x[3 * f1] = 4.1 * kDp;
  x[3 * b2] = 4.95 * kDp, x[3 * f2] = 5.0 * kDp;
  s.dt = 0.0;
  d->ob->end_step(s);
  const TransferTally& t = d->ob->states()[0].tally;
  auto body_of = [&](int32_t id) { return st.ints(ParticleStore::kBodyField)[index_of(st, id)]; };
  EXPECT_EQ(body_of(id1), ib);  // waits
  EXPECT_EQ(body_of(id2), ib);
  EXPECT_EQ(t.n_to_fluid, 0);
  EXPECT_EQ(t.n_dropped, 0);
  // The first one's fluid neighbour moves on; the second one is carried a spacing past.
  x = st.real("position");
  x[3 * index_of(st, idf1)] = 4.75 * kDp;
  x[3 * index_of(st, id2)] = 5.05 * kDp, x[3 * index_of(st, idf2)] = 5.1 * kDp;
  const size_t n0 = st.size();
  d->ob->end_step(s);
  EXPECT_EQ(body_of(id1), fb);
  EXPECT_EQ(index_of(st, id2), st.size());  // dropped
  EXPECT_EQ(t.n_to_fluid, 1);
  EXPECT_EQ(t.n_dropped, 1);
  EXPECT_NEAR(t.dropped, 1000 * kDp * kDp * kDp, 1e-15);
  EXPECT_EQ(t.n_deleted, 0);
  EXPECT_EQ(st.size(), n0 - 1 + static_cast<size_t>(t.n_created));
}

TEST(OpenBoundaryModel, EachBufferColumnMovesAsOne) {
  // Outlet buffer particles with differing (extrapolated) velocities: every particle of a
  // column moves by the column's mean normal velocity, so the column keeps its spacing.
  auto d = duct(params(0.0, 0.0));
  System& s = d->s;
  ParticleStore& st = s.store;
  const BodyRange out = st.body("outlet_buffer");
  double* v = st.real("velocity");
  std::vector<double> x0(st.real("position"), st.real("position") + 3 * st.size());
  std::vector<int32_t> ids(st.ints("id"), st.ints("id") + st.size());
  for (size_t i = out.begin; i < out.end; ++i) v[3 * i] = 0.01 * static_cast<double>(i % 3);
  // Column means: each column has 4 particles along x; the velocities of each column's.
  std::map<std::pair<double, double>, std::pair<double, int>> mean;
  for (size_t i = out.begin; i < out.end; ++i) {
    auto& m = mean[{x0[3 * i + 1], x0[3 * i + 2]}];
    m.first += v[3 * i], m.second++;
  }
  s.dt = 1e-3;  // at most 0.02 dp: nobody crosses
  d->ob->end_step(s);
  for (size_t i = out.begin; i < out.end; ++i) {
    const size_t k = index_of(st, ids[i]);
    ASSERT_LT(k, st.size());
    const auto& m = mean[{x0[3 * i + 1], x0[3 * i + 2]}];
    EXPECT_EQ(m.second, 4);
    EXPECT_NEAR(st.real("position")[3 * k] - x0[3 * i], 1e-3 * m.first / m.second, 1e-15);
  }
}

TEST(ZoneColumns, ObliqueZoneHasOneColumnPerLatticeLineAndNeedsNoRefill) {
  // A zone filled along an oblique normal (a lattice in the rotated frame): one column per
  // lattice line; full, it gets no refill; a line's outermost particle removed, that one back.
  Opening op;
  op.normal = {1 / std::sqrt(2.0), 1 / std::sqrt(2.0), 0};
  op.centre = {0.01, 0.01, 0.0};
  op.depth = 4 * kDp;
  const std::array<double, 3> t1{-op.normal[1], op.normal[0], 0}, t2{0, 0, 1};
  std::vector<double> x;
  for (int a = -3; a <= 3; ++a)
    for (int b = -2; b <= 2; ++b)
      for (int k = 0; k < 4; ++k)
        for (int c = 0; c < 3; ++c)
          x.push_back(op.centre[static_cast<size_t>(c)] +
                      kDp * (a * t1[static_cast<size_t>(c)] + b * t2[static_cast<size_t>(c)]) -
                      (k + 0.5) * kDp * op.normal[static_cast<size_t>(c)]);
  const size_t n = x.size() / 3;
  std::vector<size_t> zone(n);
  for (size_t i = 0; i < n; ++i) zone[i] = i;
  ZoneColumns cols(op, x.data(), zone, kDp);
  EXPECT_EQ(cols.size(), 35u);
  for (size_t c = 0; c < cols.size(); ++c) EXPECT_NEAR(cols.outer(c), 0.0, 1e-12);
  std::vector<double> v(3 * n);
  for (size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) v[3 * i + c] = -0.01 * op.normal[static_cast<size_t>(c)];
  EXPECT_TRUE(cols.refills(op, x.data(), v.data(), zone).empty());
  std::vector<size_t> less(zone.begin() + 1, zone.end());  // particle 0: k = 0, outermost
  const auto r = cols.refills(op, x.data(), v.data(), less);
  ASSERT_EQ(r.size(), 1u);
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(r[0].x[static_cast<size_t>(c)], x[static_cast<size_t>(c)], 1e-15);
  EXPECT_EQ(cols.column_of(x.data()), cols.column_of(x.data() + 3 * 3));  // same line
}

TEST(OpenBoundaryModel, WindkesselOutletDrivenByMeasuredFlow) {
  OpenBoundaryParams p = params(0.0, 0.0);
  OpeningCondition wk;
  wk.type = OpeningCondition::Type::Windkessel;
  wk.windkessel.Rp = 2e6, wk.windkessel.Rd = 2e7, wk.windkessel.C = 1e-9;
  wk.windkessel.pc = 100.0;
  p.conditions["out"] = wk;
  auto d = duct(p);
  System& s = d->s;
  double* v = s.store.real("velocity");
  for (size_t i = 0; i < s.store.size(); ++i) v[3 * i] = 0.03;
  for (auto& m : s.models) m->begin_step(s);
  d->ob->compute(s);
  EXPECT_DOUBLE_EQ(d->ob->imposed_pressure(1), 100.0);  // no flow measured yet
  s.dt = 1e-4;
  d->ob->end_step(s);
  // Uniform velocity through the 9 x 9 dp duct (mass flux / rho0).
  const double Q = 0.03 * 81 * kDp * kDp;
  EXPECT_NEAR(d->ob->states()[1].flow, Q, 1e-9 * Q);
  inflow::WindkesselRcr ref = wk.windkessel;
  ref.advance(Q, 1e-4);
  EXPECT_NEAR(d->ob->imposed_pressure(1), ref.pressure(Q), 1e-9);
  json sc = json::object();
  d->ob->step_scalars(s, sc);
  EXPECT_NEAR(sc["flow_out"].get<double>(), Q, 1e-6 * Q);
  EXPECT_NEAR(sc["flow_in"].get<double>(), 0.0, 1e-15);  // the inlet imposes zero
  // Checkpoint state round trip.
  json st = d->ob->state();
  auto e = duct(p);
  e->ob->restore(st);
  EXPECT_DOUBLE_EQ(e->ob->imposed_pressure(1), d->ob->imposed_pressure(1));
  EXPECT_THROW(e->ob->restore(json{{"openings", json::array()}}), vsph::Error);
}

TEST(OpenBoundaryModel, PressureBelowTheEquationOfStateIsABlowUpNamingTheOpening) {
  // B = c0^2 rho0 / 7 = 14.3 kPa here: an outlet at -1 MPa has no density.
  auto d = duct(params(0.02, -1e6));
  System& s = d->s;
  for (auto& m : s.models) m->begin_step(s);
  try {
    d->ob->compute(s);
    FAIL() << "no blow-up";
  } catch (const BlowUp& e) {
    EXPECT_NE(std::string(e.what()).find("opening 'out'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("equation of state"), std::string::npos) << e.what();
  }
}

TEST(OpenBoundaryModel, UniformStreamPassesATwoDimensionalDuct) {
  const double U = 0.5;
  auto d = duct(params(U, 0.0), 0.0, 2);
  System& s = d->s;
  double* v = s.store.real("velocity");
  for (size_t i = 0; i < s.store.size(); ++i) v[3 * i] = U;
  const double m0 = d->ob->lumen_mass(s);
  const size_t nin = s.store.body("inlet_buffer").size();
  while (s.time < 8 * kDp / U) d->integ.step(s);  // twice the buffer depth through
  const BodyRange& f = s.store.body("fluid");
  v = s.store.real("velocity");
  double worst = 0;
  for (size_t i = f.begin; i < f.end; ++i) {
    worst = std::max(worst, std::fabs(v[3 * i] / U - 1));
    worst = std::max(worst, std::hypot(v[3 * i + 1], v[3 * i + 2]) / U);
  }
  EXPECT_LT(worst, 0.02);
  EXPECT_EQ(s.store.body("inlet_buffer").size(), nin);
  const TransferTally& ti = d->ob->states()[0].tally;
  const TransferTally& to = d->ob->states()[1].tally;
  EXPECT_EQ(ti.n_to_fluid, 8 * 9);  // eight layers in, as many created behind
  EXPECT_EQ(ti.n_created, ti.n_to_fluid);
  EXPECT_NEAR(static_cast<double>(to.n_deleted), 8 * 9, 9);
  EXPECT_NEAR(d->ob->lumen_mass(s) / m0, 1.0, 2e-3);
  // Flow per unit depth (2-D volumes dp^2).
  EXPECT_NEAR(d->ob->states()[1].flow, U * 9 * kDp, 0.02 * U * 9 * kDp);
  EXPECT_EQ(d->ob->states()[0].shepard_fits + d->ob->states()[1].shepard_fits, 0);
}

TEST(OpenBoundaryModel, ZoneReachingPastItsPlaneKeepsThoseParticles) {
  // An outlet buffer particle 0.3 dp past the plane (an off-plane cap): kept, and counted out of
  // the flux slab; deleted once past that reach.
  auto d = duct(params(0.0, 0.0), 0.0, 3, [](System& s) {
    const BodyRange& ob = s.store.body(2);
    s.store.real("position")[3 * ob.begin] = 20.3 * kDp;
  });
  System& s = d->s;
  EXPECT_NEAR(d->ob->openings()[1].beyond, 0.3 * kDp, 1e-15);
  const size_t n0 = s.store.size();
  s.dt = 0.0;
  d->ob->end_step(s);
  EXPECT_EQ(s.store.size(), n0);
  const BodyRange& ob = s.store.body("outlet_buffer");
  double* x = s.store.real("position");
  size_t far = ob.begin;
  for (size_t i = ob.begin; i < ob.end; ++i)
    if (x[3 * i] > x[3 * far]) far = i;
  x[3 * far] = 20.35 * kDp;
  d->ob->end_step(s);
  EXPECT_EQ(s.store.size(), n0 - 1);
  EXPECT_EQ(d->ob->states()[1].tally.n_deleted, 1);
}
