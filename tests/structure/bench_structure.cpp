// Leaflet-model speed: particle-steps/s of the mitral model (synthetic valve, contact on) on
// 1 and 2 threads, and the share of the step spent in the contact search. Run on demand
// (label bench); prints figures, asserts nothing about speed.
#include <gtest/gtest.h>
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <utility>

#include "synthetic_valve.hpp"
#include "valvesph/structure/scenario.hpp"

using namespace vsph;
using namespace vsph::structure;

namespace {

// wall-clock rate, and the rate per CPU-second (tells a loaded machine from a slow code)
std::pair<double, double> rate(MitralModel& m, int steps) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  for (int k = 0; k < steps; ++k) m.advance();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
  const double work = double(steps) * double(m.leaflets().size());
  return {work / s, work / cpu};
}

}  // namespace

TEST(BenchStructure, ParticleStepsPerSecond) {
  const ParticleSet set = structure::testing::make_synthetic_valve({});
  const int steps = 200;
  for (bool contact : {true, false}) {
    for (int threads : {1, 2}) {
      omp_set_num_threads(threads);
      json j = {{"start_fraction", 0.3}, {"mass_scaling", 100.0}};
      if (!contact)
        j.update({{"leaflet_contact", false}, {"self_contact", false}, {"chordae_contact", false}});
      MitralModel m(set, options_from_config(schema()->load(j, "solver.structure"), "open"));
      m.advance();  // first touch
      const auto [r, per_cpu] = rate(m, steps);
      std::printf(
          "bench structure: %zu particles, contact %s, %d thread(s): %.3g particle-steps/s "
          "wall, %.3g per CPU-s (dt %.3g s at mass scaling 100; %.3g s unscaled)\n",
          m.leaflets().size(), contact ? "on " : "off", threads, r, per_cpu, m.dt_limit(),
          m.dt_limit() / 10.0);
    }
  }
}
