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
