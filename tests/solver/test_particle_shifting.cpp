// Particle shifting (fluid/particle_shifting.hpp) on a fully periodic lattice of fluid: a
// regular lattice has no concentration gradient and is not moved; a particle displaced towards
// a neighbour is moved back towards its site, along the displacement only (the lattice's
// symmetry), by -A h |u| dt grad C; at rest nothing moves; the totals survive a checkpoint.
#include <gtest/gtest.h>

#include <cmath>

#include "valvesph/core/particles.hpp"
#include "valvesph/solver/fluid/fluid_model.hpp"
#include "valvesph/solver/fluid/particle_shifting.hpp"
#include "valvesph/solver/integrator.hpp"

using namespace vsph;
using namespace vsph::solver;

namespace {

constexpr double kDp = 1e-3;
constexpr int kN = 10;  // kN^3 particles at (idx + 1/2) dp in a periodic box kN dp wide

struct Lattice {
  System s;
  Symplectic integ;
  fluid::ParticleShifting* shift = nullptr;
  explicit Lattice(double coefficient = 2.0) {
    ParticleSet set;
    set.attributes["spacing"] = kDp;
    set.attributes["smoothing_length"] = 1.4 * kDp;
    std::vector<double> x;
    for (int k = 0; k < kN; ++k)
      for (int j = 0; j < kN; ++j)
        for (int i = 0; i < kN; ++i)
          x.insert(x.end(), {(i + 0.5) * kDp, (j + 0.5) * kDp, (k + 0.5) * kDp});
    set.add_body("fluid", "fluid", x.size() / 3).add("position", 3, "m").real = x;
    s.store = ParticleStore::from_set(set);
    s.spacing = kDp;
    Domain d;
    d.lo = {0, 0, 0};
    d.hi = {kN * kDp, kN * kDp, kN * kDp};
    d.periodic = {true, true, true};
    s.configure(d, 1.4 * kDp);
    fluid::FluidParams fp;
    fp.terms.sps = false;  // laminar only (the case default adds SPS)
    fp.eos.rho0 = 1000;
    fp.eos.c0 = 10;
    fp.viscosity = 1e-3;
    s.add(std::make_unique<fluid::FluidModel>(fp));
    shift = static_cast<fluid::ParticleShifting*>(
        &s.add(std::make_unique<fluid::ParticleShifting>(fluid::ShiftingParams{coefficient})));
    integ.setup(s);
  }
  size_t index_of(int32_t id) const {
    const int32_t* ids = s.store.ints("id");
    for (size_t i = 0; i < s.store.size(); ++i)
      if (ids[i] == id) return i;
    return s.store.size();
  }
  double* x(int32_t id) { return s.store.real("position") + 3 * index_of(id); }
  void set_velocity(double u) {
    double* v = s.store.real("velocity");
    for (size_t i = 0; i < s.store.size(); ++i) v[3 * i] = u, v[3 * i + 1] = v[3 * i + 2] = 0;
  }
};

// The particle in the middle of the lattice (id of cell (5, 5, 5)) and its site.
constexpr int32_t kMid = 5 + kN * (5 + kN * 5);
constexpr double kSite = 5.5 * kDp;

}  // namespace

TEST(ParticleShifting, RegularLatticeHasNoConcentrationGradientAndStays) {
  Lattice l;
  const std::vector<double> g = l.shift->concentration_gradient(l.s);
  double worst = 0.0;
  for (double c : g) worst = std::max(worst, std::abs(c));
  // |grad C| ~ 1/h where the lattice is disturbed (below); here round-off only.
  EXPECT_LT(worst * l.s.kernel.h, 1e-10);
  l.set_velocity(1.0);
  EXPECT_LT(l.shift->shift(l.s, 1e-4), 1e-12 * kDp);
}

TEST(ParticleShifting, MovesADisplacedParticleBackAlongItsDisplacement) {
  Lattice l;
  double* p = l.x(kMid);
  p[0] += 0.2 * kDp;  // towards its +x neighbour
  l.integ.evaluate(l.s);  // re-sorts into the grid
  l.set_velocity(1.0);
  const double dt = 1e-4, before = l.x(kMid)[0] - kSite;
  const double largest = l.shift->shift(l.s, dt);
  const double* q = l.x(kMid);
  // Back towards the site, not past it, and along x only (the lattice is symmetric in y, z).
  EXPECT_LT(q[0] - kSite, before);
  EXPECT_GT(q[0] - kSite, 0.0);
  EXPECT_NEAR(q[1], kSite, 1e-15);
  EXPECT_NEAR(q[2], kSite, 1e-15);
  // Its shift is the largest and matches A h |u| dt |grad C| (grad C along +x here).
  const double moved = before - (q[0] - kSite);
  EXPECT_NEAR(largest, moved, 1e-12 * kDp);
  EXPECT_GT(moved, 1e-4 * kDp);
}

TEST(ParticleShifting, RepeatedShiftsRegulariseTheLattice) {
  Lattice l;
  l.x(kMid)[0] += 0.2 * kDp;
  l.integ.evaluate(l.s);
  l.set_velocity(1.0);
  for (int k = 0; k < 40; ++k) l.shift->shift(l.s, 5e-4);
  // The displaced particle and the neighbour it crowded share the gap again within 20 %.
  const double gap_left = l.x(kMid)[0] - l.x(kMid - 1)[0];
  const double gap_right = l.x(kMid + 1)[0] - l.x(kMid)[0];
  EXPECT_NEAR(gap_right / gap_left, 1.0, 0.2) << gap_left / kDp << " " << gap_right / kDp;
  EXPECT_NEAR(gap_left / kDp, 1.0, 0.1);  // started at 1.2 dp (and 0.8 dp on the right)
}

TEST(ParticleShifting, AtRestNothingMovesAndTotalsAreCheckpointed) {
  Lattice l;
  l.x(kMid)[0] += 0.2 * kDp;
  l.integ.evaluate(l.s);
  l.set_velocity(0.0);
  EXPECT_EQ(l.shift->shift(l.s, 1e-3), 0.0);
  l.set_velocity(1.0);
  l.s.dt = 1e-4;
  l.shift->end_step(l.s);
  EXPECT_GT(l.shift->totals().max_shift, 0.0);
  fluid::ParticleShifting other({});
  other.restore(l.shift->state());
  EXPECT_DOUBLE_EQ(other.totals().max_shift, l.shift->totals().max_shift);
  EXPECT_DOUBLE_EQ(other.totals().last_max, l.shift->totals().last_max);
}
