// DualSPHysics 3-D dam-break example (CaseDambreak), for speed: tank 1.6 x 0.67 x 0.4 m, water
// column 0.4 x 0.67 x 0.3 m, obstacle 0.12 x 0.12 x 0.45 m at (0.9, 0.24, 0), dp = 0.0085 m,
// Wendland, h = sqrt(3) dp, c0 = 33.7 m/s, gamma 7, artificial viscosity 0.1, density
// diffusion 0.1 (Fourtakas), positions in double, pair arithmetic in float. Boundary particles
// on the tank faces and the obstacle (one layer, as DualSPHysics' boxfill). Prints steps/s,
// particle-steps/s, bytes/particle, pair and candidate counts on 1 and 2 threads.
// Steps: VALVESPH_BENCH_STEPS (default 20); VALVESPH_BENCH_DUMP=<file> writes, after the timed
// steps, id, position, velocity and density of every particle by id (to compare two builds),
// and the surge front (largest fluid x). Reference (issue 5): DualSPHysics 5.4 CPU, 2.73
// steps/s on 2 threads, 1.54 on 1; 21.2 M pairs/step, 128,310 fluid particles.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "valvesph/solver/fluid/fluid_model.hpp"
#include "valvesph/solver/integrator.hpp"
#include "valvesph/solver/parallel.hpp"

using namespace vsph::solver;

namespace {

long rss_kb() {
  std::ifstream f("/proc/self/status");
  std::string k;
  while (f >> k)
    if (k == "VmRSS:") {
      long v;
      f >> v;
      return v;
    }
  return -1;
}

// CPU seconds of this process (all threads): on a machine shared with other jobs the wall
// time depends on the load, the CPU time much less.
double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

void add_points(System& s, int b, const std::vector<double>& p) {
  size_t first = s.store.append(b, p.size() / 3);
  std::copy(p.begin(), p.end(), s.store.real("position") + 3 * first);
}

System build() {
  const double dp = 0.0085, L = 1.6, W = 0.67, H = 0.4;
  System s;
  s.store.add_body("fluid", "fluid");
  s.store.add_body("wall", "boundary");
  s.store.add_real("position", 3, "m");
  const long nx = std::lround(std::floor(L / dp)), ny = std::lround(std::floor(W / dp)),
             nz = std::lround(std::floor(H / dp));
  std::vector<double> fl, wl;
  // Fluid: lattice points strictly inside the tank, x <= 0.4, z <= 0.3.
  for (long k = 1; k * dp <= 0.3 + 1e-9; ++k)
    for (long j = 1; j < ny + (ny * dp < W - 1e-9 ? 1 : 0) && j * dp < W - 1e-9; ++j)
      for (long i = 1; i * dp <= 0.4 + 1e-9; ++i) fl.insert(fl.end(), {i * dp, j * dp, k * dp});
  // Tank faces: bottom, the four sides (open top).
  for (long k = 0; k <= nz; ++k)
    for (long j = 0; j <= ny; ++j)
      for (long i = 0; i <= nx; ++i) {
        bool face = k == 0 || i == 0 || i == nx || j == 0 || j == ny;
        if (face) wl.insert(wl.end(), {i * dp, j * dp, k * dp});
      }
  // Obstacle surfaces (not its base).
  const double ox = 0.9, oy = 0.24, os = 0.12, oh = 0.45;
  const long mx = std::lround(os / dp), mz = std::lround(std::floor(oh / dp));
  for (long k = 1; k <= mz; ++k)
    for (long j = 0; j <= mx; ++j)
      for (long i = 0; i <= mx; ++i) {
        bool face = i == 0 || i == mx || j == 0 || j == mx || k == mz;
        if (face)
          wl.insert(wl.end(), {ox + i * dp * os / (mx * dp), oy + j * dp * os / (mx * dp), k * dp});
      }
  add_points(s, 0, fl);
  add_points(s, 1, wl);
  Domain d;
  d.lo = {-0.05, -0.05, -0.05};
  d.hi = {L + 0.05, W + 0.05, 1.0};
  s.spacing = dp;
  s.configure(d, std::sqrt(3.0) * dp);
  // VALVESPH_BENCH_CELLS_PER_SUPPORT=2 or 3: finer neighbour cells (default 1).
  if (const char* c = std::getenv("VALVESPH_BENCH_CELLS_PER_SUPPORT"))
    s.grid = CellGrid(d, s.kernel.support(), std::atoi(c));
  s.gravity = {0, 0, -9.81};
  return s;
}

// One line per particle in id order: id x y z u v w rho (%.17g), then the surge front.
void write_state(const System& s, const std::string& file, int threads) {
  const size_t n = s.store.size();
  const int32_t* id = s.store.ints("id");
  const double *x = s.store.real("position"), *v = s.store.real("velocity"),
               *rho = s.store.real("density");
  std::vector<size_t> by_id(n);
  for (size_t i = 0; i < n; ++i) by_id[static_cast<size_t>(id[i])] = i;
  std::FILE* f = std::fopen((file + "." + std::to_string(threads)).c_str(), "w");
  ASSERT_NE(f, nullptr) << file;
  double front = -1e300;
  const BodyRange& fl = s.store.body("fluid");
  for (size_t i = fl.begin; i < fl.end; ++i) front = std::max(front, x[3 * i]);
  std::fprintf(f, "# step %ld t %.17g surge_front_x %.17g\n", s.step, s.time, front);
  for (size_t i : by_id)
    std::fprintf(f, "%d %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", id[i], x[3 * i], x[3 * i + 1],
                 x[3 * i + 2], v[3 * i], v[3 * i + 1], v[3 * i + 2], rho[i]);
  std::fclose(f);
}

}  // namespace

TEST(Bench, DualSphysicsDamBreak) {
  const int steps =
      std::getenv("VALVESPH_BENCH_STEPS") ? std::atoi(std::getenv("VALVESPH_BENCH_STEPS")) : 20;
  // VALVESPH_BENCH_THREADS=n runs only n threads (default: 1 and 2).
  std::vector<int> thread_counts{1, 2};
  if (std::getenv("VALVESPH_BENCH_THREADS"))
    thread_counts = {std::atoi(std::getenv("VALVESPH_BENCH_THREADS"))};
  // VALVESPH_BENCH_SCHEME=symplectic|verlet (default verlet, DualSPHysics's own setting for
  // this example: StepAlgorithm 1, VerletSteps 40, one force evaluation a step).
  const std::string scheme_name =
      std::getenv("VALVESPH_BENCH_SCHEME") ? std::getenv("VALVESPH_BENCH_SCHEME") : "verlet";
  StepControl control;
  control.scheme = scheme_from_string(scheme_name);
  const int evals_per_step = control.scheme == Scheme::Verlet ? 1 : 2;
  for (int threads : thread_counts) {
#ifdef _OPENMP
    omp_set_num_threads(threads);
#endif
    System s = build();
    fluid::FluidParams p;
    p.terms.sps = false;  // laminar only (the case default adds SPS)
    p.eos.rho0 = 1000;
    p.eos.c0 = 33.7;
    p.viscosity = 0.0;
    p.terms.laminar = false;
    p.terms.alpha = 0.1;
    p.terms.delta = 0.1;
    p.terms.density_diffusion = "fourtakas2019";
    // VALVESPH_BENCH_PRECISION=double: pair arithmetic in double (valvesph-solve's default).
    const char* prec = std::getenv("VALVESPH_BENCH_PRECISION");
    p.single_precision = !(prec && std::string(prec) == "double");
    auto* fm = static_cast<fluid::FluidModel*>(&s.add(std::make_unique<fluid::FluidModel>(p)));
    TimeIntegrator integ(control);
    integ.setup(s);
    const BodyRange& f = s.store.body("fluid");
    // Candidates and pairs per evaluation, counted once.
    size_t cand = 0;
    const double* x = s.store.real("position");
    for (size_t i = f.begin; i < f.end; ++i) cand += s.grid.candidates(x + 3 * i, kAllBodies);
    fm->count_pairs(true);
    integ.evaluate(s);
    const long long pairs = fm->stats().pairs;
    fm->count_pairs(false);
    integ.step(s);  // warm-up
    auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_seconds();
    for (int k = 0; k < steps; ++k) integ.step(s);
    double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = cpu_seconds() - c0;
    if (const char* dump = std::getenv("VALVESPH_BENCH_DUMP")) write_state(s, dump, threads);
    // Where the time goes: the sort (cell keys + permutation of every field) against whole
    // evaluations (sort + pressure + the fused force loop).
    auto t1 = std::chrono::steady_clock::now();
    for (int k = 0; k < 3; ++k) s.grid.sort(s.store);
    auto t2 = std::chrono::steady_clock::now();
    for (int k = 0; k < 3; ++k) integ.evaluate(s);
    auto t3 = std::chrono::steady_clock::now();
    const double t_sort = std::chrono::duration<double>(t2 - t1).count() / 3,
                 t_eval = std::chrono::duration<double>(t3 - t2).count() / 3;
    std::printf(
        "  per evaluation: %.3f s, of which sort %.3f s (%.0f %%), forces %.3f s "
        "(%.0f %%; %.1f M pairs/s); per step %.0f %% in the evaluations\n",
        t_eval, t_sort, 100 * t_sort / t_eval, t_eval - t_sort, 100 * (t_eval - t_sort) / t_eval,
        pairs / (t_eval - t_sort) / 1e6, 100 * evals_per_step * t_eval / (wall / steps));
    size_t bytes = 0;
    for (const FieldInfo& fi : s.store.fields())
      bytes += static_cast<size_t>(fi.components) * (fi.integer ? 4 : 8);
    const size_t n = s.store.size(), nf = f.size();
    std::printf(
        "dam break, %d thread(s): %zu particles (%zu fluid), %d %s steps (%d force "
        "evaluation(s) each) in %.2f s: %.2f steps/s, %.3g particle-steps/s; pairs per "
        "evaluation %lld (%.1f per fluid particle), candidates %.1f M; store %zu bytes/"
        "particle; resident %.1f MB; dt %.3g s; CPU %.2f s (%.2f steps/s with a free core per "
        "thread)\n",
        threads, n, nf, steps, scheme_name.c_str(), evals_per_step, wall, steps / wall,
        steps * double(n) / wall, pairs, double(pairs) / nf, cand / 1e6, bytes, rss_kb() / 1024.0,
        s.dt, cpu, steps / cpu * threads);
    EXPECT_GT(pairs, 0);
  }
}
