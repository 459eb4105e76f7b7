// Wall-leak check (fluid/wall_leak.hpp) and the wall collision that prevents leaks
// (fluid/wall_collision.hpp): a lattice box and a periodic annular pipe (walls
// concave and convex towards the fluid, normals perturbed) with wall normals and layers as the
// particles stage writes them; inside particles never fire, particles past the wall and
// escapees are found and named; the model stops the run or only counts; a free-surface tank
// without wall normals is not checked; valvesph-solve stops on a leak (one line) or, with
// wall_leak warn, writes leaked_particles to the step scalars and the summary.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include "particles_stage_dir.hpp"
#include "valvesph/core/h5.hpp"
#include "valvesph/core/manifest.hpp"
#include "valvesph/core/particles.hpp"
#include "valvesph/core/results.hpp"
#include "valvesph/solver/fluid/fluid_model.hpp"
#include "valvesph/solver/fluid/wall_collision.hpp"
#include "valvesph/solver/fluid/wall_leak.hpp"
#include "valvesph/solver/integrator.hpp"

using namespace vsph;
using namespace vsph::solver;

namespace {

constexpr double kDp = 1e-3;
constexpr int kN = 8;  // fluid cube kN^3 (ids 0 .. kN^3 - 1), three wall layers around

struct Points {
  std::vector<double> x, normal;
  std::vector<int32_t> layer;
  void add(const double* p, const double* n = nullptr, int32_t l = 0) {
    x.insert(x.end(), p, p + 3);
    if (n) normal.insert(normal.end(), n, n + 3), layer.push_back(l);
  }
  size_t size() const { return x.size() / 3; }
};

// Fluid body first (so particle ids are the fluid's lattice order), then the wall.
ParticleSet make_set(const Points& fluid, const Points& wall, bool wall_normals) {
  ParticleSet set;
  set.attributes["spacing"] = kDp;
  set.attributes["smoothing_length"] = 1.4 * kDp;
  auto& f = set.add_body("fluid", "fluid", fluid.size());
  f.add("position", 3, "m").real = fluid.x;
  auto& w = set.add_body("wall", "boundary", wall.size());
  w.add("position", 3, "m").real = wall.x;
  if (wall_normals) {
    w.add("normal", 3, "1").real = wall.normal;
    w.add("layer", 1, "1", true).ints = wall.layer;
    w.add("region", 1, "1", true).ints.assign(wall.size(), 4);
  }
  return set;
}

// A closed box: fluid cell (i, j, k) in [0, kN)^3 at (idx + 1/2) dp; wall particles up to three
// cells outside, layer = Chebyshev distance - 1, normal = the sum of the outward face normals.
void box(Points& fluid, Points& wall) {
  for (int k = -3; k < kN + 3; ++k)
    for (int j = -3; j < kN + 3; ++j)
      for (int i = -3; i < kN + 3; ++i) {
        const int c[3] = {i, j, k};
        const double p[3] = {(i + 0.5) * kDp, (j + 0.5) * kDp, (k + 0.5) * kDp};
        double n[3] = {0, 0, 0}, len = 0;
        int out = 0;
        for (int a = 0; a < 3; ++a) {
          const int o = c[a] < 0 ? -c[a] : c[a] >= kN ? c[a] - kN + 1 : 0;
          if (o > 0) n[a] = c[a] < 0 ? -1.0 : 1.0;
          out = std::max(out, o);
          len += n[a] * n[a];
        }
        if (out == 0) {
          fluid.add(p);
          continue;
        }
        for (double& v : n) v /= std::sqrt(len);
        wall.add(p, n, out - 1);
      }
}

// Builds a system (fluid model + the check), sorted and ready; the domain leaves 12 dp around.
struct Sim {
  System s;
  Symplectic integ;
  fluid::WallLeakCheck* check = nullptr;
  Sim(const ParticleSet& set, fluid::WallLeakCheckParams lp = {},
      std::array<bool, 3> periodic = {false, false, false}, double period = 0) {
    s.store = ParticleStore::from_set(set);
    s.spacing = kDp;
    Domain d;
    d.lo = {-12 * kDp, -12 * kDp, -12 * kDp};
    d.hi = {(kN + 12) * kDp, (kN + 12) * kDp, (kN + 12) * kDp};
    d.periodic = periodic;
    if (periodic[2]) d.lo[2] = 0.0, d.hi[2] = period;
    s.configure(d, 1.4 * kDp);
    fluid::FluidParams fp;
    fp.terms.sps = false;  // laminar only (the case default adds SPS)
    fp.eos.rho0 = 1000;
    fp.eos.c0 = 10;
    fp.viscosity = 1e-3;
    s.add(std::make_unique<fluid::FluidModel>(fp));
    check = static_cast<fluid::WallLeakCheck*>(&s.add(std::make_unique<fluid::WallLeakCheck>(lp)));
    integ.setup(s);
  }
  size_t index_of(int32_t id) const {
    const int32_t* ids = s.store.ints("id");
    for (size_t i = 0; i < s.store.size(); ++i)
      if (ids[i] == id) return i;
    return fluid::kNoWall;
  }
  void move(int32_t id, double x, double y, double z) {
    double* p = s.store.real("position") + 3 * index_of(id);
    p[0] = x, p[1] = y, p[2] = z;
    integ.evaluate(s);  // re-sorts into the grid (the check uses the grid as last sorted)
  }
  fluid::WallLeakReport find(fluid::WallLeakParams p = {}) const {
    return fluid::find_wall_leaks(s, body_bit(s.body("fluid")), fluid::leak_check_walls(s.store),
                                  p);
  }
};

constexpr fluid::WallLeakCheckParams warn_every(long n) {
  fluid::WallLeakCheckParams p;
  p.interval = n;
  p.stop = false;
  return p;
}

}  // namespace

TEST(WallLeak, WallBodiesNeedNormalAndLayer) {
  Points f, w;
  box(f, w);
  ParticleStore with = ParticleStore::from_set(make_set(f, w, true));
  ParticleStore without = ParticleStore::from_set(make_set(f, w, false));
  EXPECT_EQ(fluid::leak_check_walls(with), body_bit(with.body_index("wall")));
  EXPECT_EQ(fluid::leak_check_walls(without), 0u);
}

TEST(WallLeak, LatticeBoxInsideDoesNotLeak) {
  Points f, w;
  box(f, w);
  Sim sim(make_set(f, w, true));
  const fluid::WallLeakReport r = sim.find();
  EXPECT_EQ(r.checked, f.size());
  EXPECT_EQ(r.leaked, 0u);
  // The fluid next to a face lies dp from its layer-0 wall particle: d = -dp + dp / 2.
  EXPECT_NEAR(r.max_distance, -0.5 * kDp, 1e-12);
}

TEST(WallLeak, ParticlePastTheWallIsFoundAndNamed) {
  Points f, w;
  box(f, w);
  Sim sim(make_set(f, w, true));
  // Particle 9 (i = 1, j = 1, k = 0) pushed through the z = 0 face, 0.9 dp past the surface:
  // inside the first layer's shell, under the 1 dp tolerance.
  sim.move(9, 1.5 * kDp, 1.5 * kDp, -0.9 * kDp);
  fluid::WallLeakReport r = sim.find();
  EXPECT_EQ(r.leaked, 0u);
  EXPECT_NEAR(r.max_distance, 0.9 * kDp, 1e-12);
  // 1.6 dp past the surface: nearest wall particle is layer 1 (1.5 dp out), d = 0.1 + 1.5 dp.
  sim.move(9, 1.5 * kDp, 1.5 * kDp, -1.6 * kDp);
  r = sim.find();
  ASSERT_EQ(r.leaked, 1u);
  EXPECT_EQ(r.isolated, 0u);
  EXPECT_EQ(sim.s.store.ints("id")[r.worst.index], 9);
  EXPECT_NEAR(r.worst.distance, 1.6 * kDp, 1e-12);
  EXPECT_EQ(sim.s.store.ints("layer")[r.worst.wall], 1);
  const std::string msg = fluid::describe_leak(sim.s, r, {});
  EXPECT_NE(msg.find("particle 9 of body fluid"), std::string::npos) << msg;
  EXPECT_NE(msg.find("1.6 mm (1.6 dp) past the lumen surface"), std::string::npos) << msg;
  EXPECT_NE(msg.find("of body wall (layer 1, region 4)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("1 fluid particle leaked"), std::string::npos) << msg;
  // A looser tolerance lets it pass.
  fluid::WallLeakParams loose;
  loose.tolerance = 2.0;
  EXPECT_EQ(sim.find(loose).leaked, 0u);
}

TEST(WallLeak, IsolatedParticleFarOutsideIsAnEscapee) {
  Points f, w;
  box(f, w);
  Sim sim(make_set(f, w, true));
  // Beyond the three wall layers by more than the support (2.8 dp): no neighbour at all.
  sim.move(0, 0.5 * kDp, 0.5 * kDp, -8.0 * kDp);
  const fluid::WallLeakReport r = sim.find();
  ASSERT_EQ(r.leaked, 1u);
  EXPECT_EQ(r.isolated, 1u);
  EXPECT_EQ(r.worst.wall, fluid::kNoWall);
  EXPECT_EQ(sim.s.store.ints("id")[r.worst.index], 0);
  const std::string msg = fluid::describe_leak(sim.s, r, {});
  EXPECT_NE(msg.find("particle 0 of body fluid"), std::string::npos) << msg;
  EXPECT_NE(msg.find("escaped the lumen"), std::string::npos) << msg;
  fluid::WallLeakParams free_surface;
  free_surface.isolated_is_leak = false;
  EXPECT_EQ(sim.find(free_surface).leaked, 0u);
}

// Fluid between an inner rod (radius 3 dp, wall convex towards the fluid, normals pointing at
// the axis) and an outer pipe (radius 8 dp, concave), periodic along z, particles on the
// lattice (so the surface cuts the lattice anywhere: layer-0 particles lie 0 to 1 dp out, not
// exactly dp / 2) and wall normals tilted at random by up to 25 degrees.
TEST(WallLeak, CurvedWallsWithNoisyNormalsDoNotFireButCatchALeak) {
  const double ri = 3 * kDp, ro = 8 * kDp, period = 9 * kDp;  // 3 cells of the support
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Points f, w;
  for (int k = 0; k < 9; ++k)
    for (int j = -12; j < 12; ++j)
      for (int i = -12; i < 12; ++i) {
        const double p[3] = {(i + 0.5) * kDp, (j + 0.5) * kDp, (k + 0.5) * kDp};
        const double r = std::hypot(p[0], p[1]);
        const double er[3] = {p[0] / r, p[1] / r, 0};
        double out;  // distance outside the lumen surface and the outward normal's sign
        double sgn;
        if (r >= ro)
          out = r - ro, sgn = 1;
        else if (r < ri)
          out = ri - r, sgn = -1;
        else {
          f.add(p);
          continue;
        }
        if (out >= 3 * kDp) continue;
        // Tilt: add a random vector of length tan(25 deg) x its fraction, renormalise.
        double n[3] = {sgn * er[0], sgn * er[1], 0}, t[3] = {u(rng), u(rng), u(rng)};
        const double tn = t[0] * n[0] + t[1] * n[1];
        for (int a = 0; a < 3; ++a) t[a] -= tn * n[a];
        const double tl = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
        const double tilt = std::tan(25.0 * M_PI / 180.0) * std::abs(u(rng));
        double len = 0;
        for (int a = 0; a < 3; ++a) n[a] += tilt * t[a] / tl, len += n[a] * n[a];
        for (double& v : n) v /= std::sqrt(len);
        w.add(p, n, static_cast<int32_t>(std::floor(out / kDp)));
      }
  Sim sim(make_set(f, w, true), {}, {false, false, true}, period);
  fluid::WallLeakReport r = sim.find();
  EXPECT_EQ(r.checked, f.size());
  EXPECT_EQ(r.leaked, 0u) << "max d = " << r.max_distance / kDp << " dp";
  EXPECT_LT(r.max_distance, 0.75 * kDp);  // the margin to the 1 dp tolerance
  std::printf("curved lattice walls, normals tilted <= 25 deg: max d = %.3f dp\n",
              r.max_distance / kDp);
  // A fluid particle pushed 2 dp radially out of the outer pipe, one into the rod's centre.
  sim.move(0, 0.0, -(ro + 2.0 * kDp), 0.5 * kDp);
  r = sim.find();
  EXPECT_EQ(r.leaked, 1u);
  EXPECT_GT(r.worst.distance, 1.5 * kDp);
  EXPECT_LT(r.worst.distance, 2.5 * kDp);
  sim.move(1, 0.3 * kDp, 0.2 * kDp, 2.5 * kDp);
  r = sim.find();
  EXPECT_EQ(r.leaked, 2u);
}

TEST(WallLeakCheck, StopsTheRunAtItsIntervalWithABlowUp) {
  Points f, w;
  box(f, w);
  fluid::WallLeakCheckParams p;
  p.interval = 2;
  Sim sim(make_set(f, w, true), p);
  EXPECT_TRUE(sim.check->active());
  sim.move(9, 1.5 * kDp, 1.5 * kDp, -1.6 * kDp);
  ASSERT_NO_THROW(sim.integ.step(sim.s));  // step 1: no check
  try {
    sim.integ.step(sim.s);
    FAIL() << "no blow-up at step 2";
  } catch (const BlowUp& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("step 2, t = "), std::string::npos) << msg;
    EXPECT_NE(msg.find("particle 9 of body fluid"), std::string::npos) << msg;
    EXPECT_NE(msg.find("past the lumen surface"), std::string::npos) << msg;
  }
  EXPECT_EQ(sim.check->totals().first_leak_step, 2);
}

TEST(WallLeakCheck, WarnModeCountsAndKeepsRunning) {
  Points f, w;
  box(f, w);
  Sim sim(make_set(f, w, true), warn_every(3));
  sim.move(9, 1.5 * kDp, 1.5 * kDp, -1.6 * kDp);
  sim.move(0, 0.5 * kDp, 0.5 * kDp, -8.0 * kDp);
  for (int k = 0; k < 6; ++k) ASSERT_NO_THROW(sim.integ.step(sim.s));
  EXPECT_EQ(sim.check->totals().checks, 2);  // steps 3 and 6
  EXPECT_EQ(sim.check->last().leaked, 2u);
  EXPECT_EQ(sim.check->last().isolated, 1u);
  EXPECT_EQ(sim.check->totals().max_leaked, 2u);
  EXPECT_EQ(sim.check->totals().first_leak_step, 3);
  // On demand in the same step: the same report, not counted twice.
  sim.check->check(sim.s);
  EXPECT_EQ(sim.check->totals().checks, 2);
  // Checkpoint state round trip.
  fluid::WallLeakCheck other(warn_every(3));
  other.restore(sim.check->state());
  EXPECT_EQ(other.totals().checks, 2);
  EXPECT_EQ(other.totals().max_leaked, 2u);
  EXPECT_EQ(other.totals().first_leak_step, 3);
  EXPECT_DOUBLE_EQ(other.totals().max_distance, sim.check->totals().max_distance);
}

namespace {

void set_vec(System& s, const char* field, size_t i, std::array<double, 3> u) {
  std::copy(u.begin(), u.end(), s.store.real(field) + 3 * i);
}

std::array<double, 3> get_vec(const System& s, const char* field, size_t i) {
  const double* p = s.store.real(field) + 3 * i;
  return {p[0], p[1], p[2]};
}

}  // namespace

// Particle 9 pushed 0.9 dp through the z = 0 face, moving into the wall: back on the surface,
// its normal velocity into the wall gone (also Verlet's v^{n-1}), the tangential one kept;
// nothing else moves.
TEST(WallCollision, PutsAParticlePastTheSurfaceBackWithoutItsVelocityIntoTheWall) {
  Points f, w;
  box(f, w);
  Sim sim(make_set(f, w, true));
  sim.move(9, 1.5 * kDp, 1.5 * kDp, -0.9 * kDp);
  const size_t i = sim.index_of(9);
  set_vec(sim.s, "velocity", i, {0.3, 0.0, -1.0});
  set_vec(sim.s, "velocity_n", i, {-0.2, 0.1, -0.5});
  const std::vector<double> before(sim.s.store.real("position"),
                                   sim.s.store.real("position") + 3 * sim.s.store.size());
  fluid::WallCollision wc({}, body_bit(sim.s.body("fluid")));
  wc.setup(sim.s);
  ASSERT_TRUE(wc.active());
  EXPECT_EQ(wc.collide(sim.s), 1);
  const auto x = get_vec(sim.s, "position", i);
  EXPECT_DOUBLE_EQ(x[0], 1.5 * kDp);
  EXPECT_DOUBLE_EQ(x[1], 1.5 * kDp);
  EXPECT_NEAR(x[2], 0.0, 1e-15);
  const auto v = get_vec(sim.s, "velocity", i), vp = get_vec(sim.s, "velocity_n", i);
  EXPECT_DOUBLE_EQ(v[0], 0.3);
  EXPECT_DOUBLE_EQ(v[2], 0.0);
  EXPECT_DOUBLE_EQ(vp[0], -0.2);
  EXPECT_DOUBLE_EQ(vp[1], 0.1);
  EXPECT_DOUBLE_EQ(vp[2], 0.0);
  EXPECT_NEAR(wc.totals().max_depth, 0.9 * kDp, 1e-15);
  const double* after = sim.s.store.real("position");
  for (size_t k = 0; k < sim.s.store.size(); ++k)
    if (k != i) {
      for (int a = 0; a < 3; ++a) ASSERT_EQ(after[3 * k + a], before[3 * k + a]) << k;
    }
  // Now inside: a second pass does nothing.
  sim.integ.evaluate(sim.s);
  EXPECT_EQ(wc.collide(sim.s), 0);
}

TEST(WallCollision, LeavesAParticleLeavingTheWallItsVelocityAndHonoursTheLimit) {
  Points f, w;
  box(f, w);
  Sim sim(make_set(f, w, true));
  fluid::WallCollisionParams p;
  p.limit = 0.5;  // at the first wall layer's plane
  fluid::WallCollision wc(p, body_bit(sim.s.body("fluid")));
  wc.setup(sim.s);
  sim.move(9, 1.5 * kDp, 1.5 * kDp, -0.3 * kDp);  // 0.3 dp past: under the limit
  EXPECT_EQ(wc.collide(sim.s), 0);
  sim.move(9, 1.5 * kDp, 1.5 * kDp, -0.9 * kDp);
  const size_t i = sim.index_of(9);
  set_vec(sim.s, "velocity", i, {0.0, 0.2, 0.7});  // already moving back in
  EXPECT_EQ(wc.collide(sim.s), 1);
  EXPECT_NEAR(get_vec(sim.s, "position", i)[2], -0.5 * kDp, 1e-15);
  EXPECT_DOUBLE_EQ(get_vec(sim.s, "velocity", i)[2], 0.7);
  EXPECT_DOUBLE_EQ(get_vec(sim.s, "velocity", i)[1], 0.2);
}

TEST(WallCollision, AsAModelCountsEachStepAndRestoresItsTotals) {
  Points f, w;
  box(f, w);
  Sim sim(make_set(f, w, true), warn_every(1));
  auto* wc = static_cast<fluid::WallCollision*>(&sim.s.add(std::make_unique<fluid::WallCollision>(
      fluid::WallCollisionParams{}, body_bit(sim.s.body("fluid")))));
  wc->setup(sim.s);
  sim.move(9, 1.5 * kDp, 1.5 * kDp, -1.6 * kDp);  // a leak, as the check would see it
  ASSERT_NO_THROW(sim.integ.step(sim.s));
  EXPECT_EQ(wc->totals().corrections, 1);
  EXPECT_EQ(wc->totals().steps_with, 1);
  EXPECT_EQ(wc->totals().last_step_count, 1);
  ASSERT_NO_THROW(sim.integ.step(sim.s));
  EXPECT_EQ(wc->totals().last_step_count, 0);
  fluid::WallCollision other({}, 0);
  other.restore(wc->state());
  EXPECT_EQ(other.totals().corrections, 1);
  EXPECT_DOUBLE_EQ(other.totals().max_depth, wc->totals().max_depth);
}

// Dam-break style: a water column in an open tank without wall normals, one splash particle
// flying alone above it. The check does not apply and never fires.
TEST(WallLeakCheck, FreeSurfaceTankWithoutNormalsIsNotChecked) {
  Points f, w;
  box(f, w);
  Points column;  // the lower half of the box, plus one particle 4 dp above the surface
  for (size_t i = 0; i < f.size(); ++i)
    if (f.x[3 * i + 2] < 0.5 * kN * kDp) column.add(&f.x[3 * i]);
  const double splash[3] = {4.5 * kDp, 4.5 * kDp, (0.5 * kN + 4.5) * kDp};
  column.add(splash);
  Points open;  // the tank: no lid
  for (size_t i = 0; i < w.size(); ++i)
    if (w.x[3 * i + 2] < kN * kDp) open.add(&w.x[3 * i]);
  Sim sim(make_set(column, open, false), warn_every(1));
  EXPECT_FALSE(sim.check->active());
  sim.s.gravity = {0, 0, -9.81};
  for (int k = 0; k < 3; ++k) ASSERT_NO_THROW(sim.integ.step(sim.s));
  EXPECT_EQ(sim.check->totals().checks, 0);
  EXPECT_EQ(sim.find().checked, 0u);
}

// The stage: the box with particle 9 pushed 1.6 dp through the floor, at rest, no gravity.
TEST(WallLeakStage, StopsWithOneLineOrWarnsAndCounts) {
  namespace fs = std::filesystem;
  const fs::path root = fs::temp_directory_path() / ("vsph_leak_" + std::to_string(getpid()));
  fs::remove_all(root);
  Points f, w;
  box(f, w);
  f.x[3 * 9 + 2] = -1.6 * kDp;
  const fs::path in = root / "particles";
  vsph::testing::write_particles_stage(in, make_set(f, w, true));
  auto solve = [&](const std::string& name, const std::string& mode, std::string& out,
                   const std::string& collide = "off", const std::string& extra = "") {
    const fs::path c = root / (name + ".json");
    std::ofstream(c) << R"({"id": "box", "scenario": "aortic_fsi", "solver": {
      "time": {"duration": 0.0002, "output_interval": 0.1, "checkpoint_interval": 0.001},
      "fluid": {"density": 1000, "max_speed": 1.0, "turbulence": "none", "wall_leak": ")"
                     << mode << R"(", "wall_collision": ")" << collide << R"(")" << extra << "}}}";
    const fs::path log = root / (name + ".log");
    const std::string cmd = std::string(VALVESPH_BIN_DIR) + "/valvesph-solve --threads 1 --case " +
                            c.string() + " --in " + in.string() + " --out " +
                            (root / name).string() + " > " + log.string() + " 2>&1";
    const int rc = std::system(cmd.c_str());
    std::ifstream is(log);
    out.assign(std::istreambuf_iterator<char>(is), {});
    return rc;
  };
  std::string out;
  EXPECT_NE(solve("stop", "stop", out), 0);
  EXPECT_NE(out.find("wall leak in the initial particles: step 0, t = 0 s: particle 9 of body "
                     "fluid"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("1.6 mm (1.6 dp) past the lumen surface"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(root / "stop"));
  ASSERT_EQ(solve("warn", "warn", out), 0) << out;
  EXPECT_NE(out.find("[warn] wall leak: step 0"), std::string::npos) << out;
  // Scalars of every output (t = 0 and the end) carry the count.
  ResultsReader r(root / "warn/results.h5");
  ASSERT_GE(r.steps(), 2u);
  for (size_t k = 0; k < r.steps(); ++k) {
    h5::Handle file = h5::open_file(root / "warn/results.h5");
    h5::Handle g = h5::open_group(file.id(), step_group(k));
    const json sc = json::parse(h5::attr_string(g.id(), "scalars"));
    ASSERT_TRUE(sc.contains("leaked_particles")) << sc.dump();
    EXPECT_EQ(sc["leaked_particles"].get<int>(), 1) << "output " << k;
  }
  const auto m = Manifest::read(root / "warn");
  ASSERT_TRUE(m.has_value());
  const json sum = m->summary["wall_leak"];
  EXPECT_EQ(sum["mode"], "warn");
  EXPECT_EQ(sum["max_leaked"].get<int>(), 1);
  EXPECT_EQ(sum["first_leak_step"].get<int>(), 0);
  EXPECT_GT(sum["checks"].get<int>(), 1);
  EXPECT_GT(sum["max_distance_past_surface_dp"].get<double>(), 1.0);
  EXPECT_FALSE(m->summary.contains("wall_collision"));
  // With the wall collision (the default) the first step puts it back: leaked at t = 0 only.
  // (with particle shifting on: the fluid at rest is not shifted)
  ASSERT_EQ(solve("collide", "warn", out, "plastic", R"(, "shifting": "fickian")"), 0) << out;
  const auto mc = Manifest::read(root / "collide");
  ASSERT_TRUE(mc.has_value());
  EXPECT_EQ(mc->summary["wall_leak"]["max_leaked"].get<int>(), 1);
  EXPECT_EQ(mc->summary["wall_leak"]["leaked_at_end"].get<int>(), 0);
  const json wcs = mc->summary["wall_collision"];
  EXPECT_EQ(wcs["corrections"].get<int>(), 1) << wcs.dump();
  EXPECT_NEAR(wcs["max_depth_dp"].get<double>(), 1.6, 1e-9);
  const json sh = mc->summary["particle_shifting"];
  EXPECT_DOUBLE_EQ(sh["coefficient"].get<double>(), 2.0) << mc->summary.dump();
  EXPECT_LT(sh["max_shift_dp"].get<double>(), 1e-3);
  EXPECT_FALSE(m->summary.contains("particle_shifting"));
  fs::remove_all(root);
}
