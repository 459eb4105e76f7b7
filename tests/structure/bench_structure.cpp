// Leaflet-model speed (issue 6): particle-steps/s of the mitral model on 1 and 2 threads (wall
// clock and per CPU-second, which tells a loaded machine from a slow code), the share of the
// step each phase takes, and the wall time one 0.8 s cycle of patient 008's valve would take.
// The synthetic valve always runs; VALVESPH_BENCH_PARTICLES=<particles.h5> (e.g. patient 008's
// particle stage output) measures that valve too, in its segmented phase; with it,
// VALVESPH_BENCH_SYNTHETIC=0 skips the synthetic valve and VALVESPH_BENCH_STEPS=<n> sets that
// valve's step count (default 60). Run on demand (label bench); prints figures, asserts nothing
// about speed.
#include <gtest/gtest.h>
#include <omp.h>
#include <time.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <utility>

#include "synthetic_valve.hpp"
#include "valvesph/core/hash.hpp"
#include "valvesph/structure/hourglass_ganzenmueller.hpp"
#include "valvesph/structure/pressure_load.hpp"
#include "valvesph/structure/scenario.hpp"
#include "valvesph/structure/tlsph_deformation.hpp"
#include "valvesph/structure/tlsph_stress_force.hpp"

using namespace vsph;
using namespace vsph::structure;

namespace {

// Patient 008 at the default resolution (issue 6): 25,839 leaflet particles, dt ~1.2e-5 s at
// mass scaling 100 (the solver's step limit on that valve), one 0.8 s cycle.
constexpr double k008Particles = 25839, k008Dt = 1.2e-5, kCycle = 0.8;

const std::pair<const char*, double PhaseTimes::*> kPhases[] = {
    {"deformation", &PhaseTimes::deformation},
    {"stress+viscosity", &PhaseTimes::internal},
    {"hourglass", &PhaseTimes::hourglass},
    {"pressure+chords", &PhaseTimes::external},
    {"integrate", &PhaseTimes::integrate},
    {"contact search", &PhaseTimes::contact_search},
    {"contact impulses", &PhaseTimes::contact_impulses},
    {"chord obstacles", &PhaseTimes::obstacles}};

struct Rate {
  double wall = 0.0, cpu = 0.0;  // particle-steps per second of wall clock / of CPU time
  PhaseTimes phases;             // this measurement's share of the model's phase clock
  size_t contact_pairs = 0;      // most pairs within the contact distance in one step
};

Rate measure(MitralModel& m, int steps) {
  const PhaseTimes before = m.step_state().times;
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  Rate r;
  for (int k = 0; k < steps; ++k) {
    m.advance();
    r.contact_pairs = std::max(r.contact_pairs, m.step_state().stats.pairs);
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
  const double work = double(steps) * double(m.leaflets().size());
  r.wall = work / s;
  r.cpu = work / cpu;
  r.phases = m.step_state().times;
  for (const auto& [name, field] : kPhases) r.phases.*field -= before.*field;
  return r;
}

// CPU seconds of this thread per call of f, best of `reps` (CPU time: a share of 2 cores among
// other engineers' jobs preempts long calls, which wall-clock time would count).
template <class F>
double best_seconds(int reps, F&& f) {
  auto now = [] {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
  };
  double best = 1e30;
  for (int k = 0; k < reps; ++k) {
    const double t0 = now();
    f();
    best = std::min(best, now() - t0);
  }
  return best;
}

// The pair-loop terms and external loads alone on a copy of the model's state (1 thread): the
// viscosity is the difference of the internal loop with and without it; pressure and chords
// share the model's external hook, timed here apart.
void print_term_costs(const MitralModel& m) {
  omp_set_num_threads(1);
  SolidBody b = m.leaflets();
  const SolidModel& sm = m.solid();
  const std::vector<Vec3> tips = m.papillary_tips(m.time());
  std::vector<double> tension;
  const int reps = 20;
  const double def = best_seconds(reps, [&] { update_deformation(b, sm.material); });
  const double stress = best_seconds(reps, [&] { add_stress_force(b); });
  const double both = best_seconds(reps, [&] { add_internal_forces(b, sm.viscosity); });
  const double hg =
      best_seconds(reps, [&] { add_hourglass_control(b, 1.0, sm.material.youngs_modulus); });
  const double pressure = best_seconds(reps, [&] { add_pressure_load(b, 1000.0); });
  const double chords =
      best_seconds(reps, [&] { add_chordae_forces(b, m.chords(), tips, tension); });
  const double n = double(b.size());
  std::printf(
      "bench structure:   terms alone, ns per particle (1 thread): deformation %.0f, stress %.0f, "
      "viscosity %.0f, hourglass (if on) %.0f, pressure %.1f, chords %.2f (%zu pairs, %.1f per "
      "particle)\n",
      1e9 * def / n, 1e9 * stress / n, 1e9 * (both - stress) / n, 1e9 * hg / n, 1e9 * pressure / n,
      1e9 * chords / n, b.pair_j.size(), double(b.pair_j.size()) / n);
}

// Rates and step phases on 1 and 2 threads, the terms alone, and the 008 cycle estimate.
void bench_valve(const std::string& name, const ParticleSet& set, const std::string& phase,
                 json options, int steps, bool own_dt = false) {
  double rate1 = 0.0, rate2 = 0.0, dt = 0.0, n = 0.0;
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    options.update({{"mass_scaling", 100.0}});
    MitralModel m(set,
                  options_from_config(schema()->load(options, "solver.structure"), 0.8, phase));
    m.advance();  // first touch
    const Rate r = measure(m, steps);
    (threads == 1 ? rate1 : rate2) = r.wall;
    dt = m.dt_limit();
    n = double(m.leaflets().size());
    std::printf(
        "bench structure: %s, %zu particles, %d thread(s): %.3g particle-steps/s wall, %.3g per "
        "CPU-s; dt %.3g s (mass scaling 100), up to %zu contact pairs\n",
        name.c_str(), m.leaflets().size(), threads, r.wall, r.cpu, m.dt_limit(), r.contact_pairs);
    std::printf("bench structure:   step phases:");
    const double total = r.phases.total();
    for (const auto& [label, field] : kPhases)
      std::printf(" %s %.1f%%", label, 100.0 * (r.phases.*field) / total);
    std::printf(" (%.0f us/step)\n", 1e6 * total / double(steps));
    // the same steps from the same state: equal on 1 and 2 threads, and between builds whose
    // arithmetic is the same (e.g. with and without VALVESPH_X86_64_V3)
    const std::vector<Vec3>& x = m.leaflets().x;
    const std::string bytes(reinterpret_cast<const char*>(x.data()), x.size() * sizeof(Vec3));
    double moved = 0.0;
    for (size_t i = 0; i < x.size(); ++i) moved += (x[i] - m.leaflets().X[i]).norm();
    std::printf("bench structure:   positions after %d steps: sha256 %.16s, mean |x - X| %.15e m\n",
                steps + 1, sha256_string(bytes).c_str(), moved / double(x.size()));
    if (threads == 1) print_term_costs(m);
  }
  // one cycle of patient 008 at these per-particle rates (the per-particle cost of a valve
  // grows with its size a little: larger arrays fall out of the caches)
  const double work = k008Particles * kCycle / k008Dt;
  std::printf(
      "bench structure: %s rate -> one 0.8 s cycle of patient 008 (%.0f particles, dt %.2g s, "
      "%.0f steps): %.1f min on 1 thread, %.1f min on 2 (target 10 min on 2 cores)\n",
      name.c_str(), k008Particles, k008Dt, kCycle / k008Dt, work / rate1 / 60.0,
      work / rate2 / 60.0);
  if (own_dt) {
    const double steps_own = kCycle / dt;
    std::printf(
        "bench structure: %s at its own dt %.3g s (%.0f steps per cycle): %.1f min on 1 thread, "
        "%.1f min on 2\n",
        name.c_str(), dt, steps_own, steps_own * n / rate1 / 60.0, steps_own * n / rate2 / 60.0);
  }
}

}  // namespace

TEST(BenchStructure, ParticleStepsPerSecond) {
  const char* wait = std::getenv("OMP_WAIT_POLICY");
  std::printf(
      "bench structure: OMP_WAIT_POLICY=%s (on cores shared with other jobs, passive keeps a "
      "waiting thread from spinning while the other one is preempted)\n",
      wait ? wait : "(unset: spin, then sleep)");
  const char* path = std::getenv("VALVESPH_BENCH_PARTICLES");
  const char* synthetic = std::getenv("VALVESPH_BENCH_SYNTHETIC");
  const bool file_only = path && *path && synthetic && std::string(synthetic) == "0";
  // the synthetic valve's estimate of patient 008 rests on the same per-particle cost
  if (!file_only) {
    bench_valve("synthetic valve", structure::testing::make_synthetic_valve({}), "open",
                {{"start_fraction", 0.3}}, 200);
    bench_valve("synthetic valve, contact off", structure::testing::make_synthetic_valve({}),
                "open",
                {{"start_fraction", 0.3},
                 {"leaflet_contact", false},
                 {"self_contact", false},
                 {"chordae_contact", false}},
                200);
  }
  if (path && *path) {
    const char* steps = std::getenv("VALVESPH_BENCH_STEPS");
    const int n = steps && *steps ? std::atoi(steps) : 60;
    ASSERT_GT(n, 0) << "VALVESPH_BENCH_STEPS must be a positive integer, got " << steps;
    const ParticleSet set = read_particles_file(path);
    bench_valve(path, set, set.attributes.value("phase", std::string("open")), json::object(), n,
                true);
  } else {
    std::printf(
        "bench structure: VALVESPH_BENCH_PARTICLES not set: patient 008's cycle time above is "
        "estimated from the synthetic valve's per-particle rate\n");
  }
}
