// Speed of valvesph-metrics on larger synthetic results (run on demand: ctest -L bench).
// Prints the wall time of the stage and the particle counts.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <iostream>

#include "synthetic_results.hpp"
#include "valvesph/core/config.hpp"
#include "valvesph/core/stage.hpp"
#include "valvesph/metrics/metrics_stage.hpp"
#include "valvesph/metrics/separation.hpp"

namespace fs = std::filesystem;

namespace {

double run_seconds(const fs::path& solver, const std::string& case_json, const std::string& name) {
  fs::path d = synth::fresh_dir(name);
  std::ofstream(d / "case.json") << case_json;
  std::vector<std::string> args{"valvesph-metrics",
                                "--case",
                                (d / "case.json").string(),
                                "--in",
                                solver.string(),
                                "--out",
                                (d / "metrics").string(),
                                "--log-level",
                                "error"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  auto t0 = std::chrono::steady_clock::now();
  int rc = vsph::run_stage(static_cast<int>(argv.size()), argv.data(),
                           vsph::metrics::metrics_stage_spec());
  double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(rc, 0);
  fs::remove_all(d);
  return s;
}

}  // namespace

TEST(MetricsBench, AorticCycle) {
  fs::path solver = synth::fresh_dir("bench_aortic_solver");
  synth::Aortic a;
  a.s = 0.4e-3;
  a.R = 6e-3;
  a.L = 30e-3;
  synth::write_aortic(solver, a);
  double t = run_seconds(solver, R"({"id": "b", "scenario": "aortic_fsi", "metrics": {"planes": [
    {"name": "up", "role": "upstream", "centre": [0, 0, 4], "normal": [0, 0, 1], "radius": 6.6},
    {"name": "down", "role": "downstream", "centre": [0, 0, 20], "normal": [0, 0, 1], "radius": 6.6}]}})",
                         "bench_aortic");
  std::cout << "metrics bench: aortic, ~" << static_cast<int>(M_PI * 36 / 0.16 * 75 / 1000)
            << "k fluid particles x 15 steps: " << t << " s\n";
  fs::remove_all(solver);
}

TEST(MetricsBench, MitralCycle) {
  fs::path solver = synth::fresh_dir("bench_mitral_solver");
  synth::Mitral m;
  m.s = 0.25e-3;
  m.Ra = 15e-3;
  synth::write_mitral(solver, m);
  double t = run_seconds(solver, R"({"id": "b", "scenario": "mitral_structural"})", "bench_mitral");
  std::cout << "metrics bench: mitral, ~" << static_cast<int>(M_PI * 225 / 0.0625 / 1000)
            << "k leaflet particles x 11 steps: " << t << " s\n";
  fs::remove_all(solver);
}

// The penetration check at one saved step of a patient-008-sized valve: two 3-layer sheets
// of ~13 k particles each, 0.73 mm apart (inside the 1 mm search), and 156 chords.
TEST(MetricsBench, LeafletSeparationStep) {
  using vsph::metrics::Vec3;
  const double s = 0.5e-3;
  vsph::metrics::SeparationInput in;
  for (int leaflet = 0; leaflet < 2; ++leaflet)
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 60; ++j)
        for (int i = 0; i < 72; ++i) {
          Vec3 p(i * s, j * s, leaflet * 1.4e-3 + k * s / 1.5);
          in.x.push_back(p);
          in.x_ref.push_back(p + Vec3(0, 0, 0.1 * leaflet));
          in.leaflet.push_back(leaflet);
        }
  for (int c = 0; c < 156; ++c) {
    in.chord_anchor.push_back(c * 83);
    in.chord_tip.push_back(in.x[c * 83] + Vec3(2e-3, 1e-3, -20e-3));
  }
  const vsph::metrics::SeparationParams p{s, 3 * s, 2 * s, 0.5};
  auto t0 = std::chrono::steady_clock::now();
  const int reps = 5;
  vsph::metrics::Separation r;
  for (int k = 0; k < reps; ++k) r = vsph::metrics::separation(in, p);
  double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / reps;
  EXPECT_NEAR(r.leaflets, 1.4e-3 - 2 * s / 1.5, 1e-12);
  std::cout << "metrics bench: penetration check, " << in.x.size() << " leaflet particles, "
            << in.chord_tip.size() << " chords: " << t * 1e3 << " ms per saved step\n";
}
