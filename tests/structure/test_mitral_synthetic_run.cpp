// mitral_structural run() end to end on the synthetic valve (the particle stage's output is not
// needed): early systole with the default waveforms, mass scaling 400 to keep it short on CI
// (results.h5 layout per docs/contracts.md; leaflets move towards closure, never come closer
// than 0.8 delta_c to each other, chords pre-tensioned by slack 0.85 pull).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "synthetic_valve.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/core/h5.hpp"
#include "valvesph/core/results.hpp"
#include "valvesph/solver/run/scenario.hpp"
#include "valvesph/structure/scenario.hpp"

using namespace vsph;
using namespace vsph::structure;

namespace {

struct RunOut {
  fs::path dir;
  json summary;
};

// One run of the solver section `solver` (structure, time) into <dir>/<out>; `fresh` clears dir
// first; checkpoints every `ck` s into <dir>/<out>.scratch; `resume` continues from there.
RunOut run_case(const std::string& name, json solver, const std::string& out = "solver",
                bool fresh = true, double ck = 0.05, bool resume = false) {
  // per process: two test runs at once (engineers, CI) must not share a folder
  const fs::path dir =
      fs::temp_directory_path() / ("vsph_struct_" + name + "_" + std::to_string(::getpid()));
  if (fresh) {
    fs::remove_all(dir);
    fs::create_directories(dir / "particles");
    write_particles_file(dir / "particles" / "particles.h5",
                         structure::testing::make_synthetic_valve({}));
  }
  fs::remove_all(dir / out);
  fs::create_directories(dir / out);
  Case kase;
  kase.id = name;
  kase.scenario = "mitral_structural";
  kase.file = dir / "case.json";
  solver["time"]["checkpoint_interval"] = ck;
  const auto schema = solver::solver_schema({{"mitral_structural", declare, run_scenario}});
  const Config cfg = schema->load(solver, "solver");
  StageContext ctx{kase, {},    {dir / "particles"}, dir / out, dir / out, dir / (out + ".scratch"),
                   1,    resume};
  run(ctx, cfg);
  return {dir, ctx.summary};
}

// Every real and integer field of every step of two results files, bit for bit.
void expect_identical_results(const fs::path& a, const fs::path& b) {
  ResultsReader ra(a), rb(b);
  ASSERT_EQ(ra.times(), rb.times());
  for (size_t k = 0; k < ra.steps(); ++k) {
    const ParticleSet sa = ra.step(k), sb = rb.step(k);
    for (const Body& ba : sa.bodies)
      for (const Field& fa : ba.fields) {
        const Field& fb = sb.body(ba.name).at(fa.name);
        EXPECT_TRUE(fa.real == fb.real && fa.ints == fb.ints)
            << "step " << k << " " << ba.name << "." << fa.name << " differs";
      }
  }
}

double leaflet_gap(const ParticleSet& s) {
  const Body& L = s.body("leaflets");
  const auto& x = L.at("position").real;
  const auto& id = L.at("leaflet_id").ints;
  double d = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < L.count; ++i)
    for (size_t k = i + 1; k < L.count; ++k)
      if (id[i] != id[k])
        d = std::min(d, std::hypot(x[3 * i] - x[3 * k], x[3 * i + 1] - x[3 * k + 1],
                                   x[3 * i + 2] - x[3 * k + 2]));
  return d;
}

double mean_edge_radius(const ParticleSet& s) {
  const Body& L = s.body("leaflets");
  const auto& x = L.at("position").real;
  const auto& f = L.at("flags").ints;
  double r = 0;
  int n = 0;
  for (size_t i = 0; i < L.count; ++i)
    if (f[i] & kFlagFreeEdge) {
      r += std::hypot(x[3 * i], x[3 * i + 1]);
      ++n;
    }
  return r / n;
}

}  // namespace

TEST(MitralSyntheticRun, EarlySystoleClosesWithoutPenetration) {
  const json section = {
      {"structure", {{"start_fraction", 0.24}, {"mass_scaling", 400.0}, {"chord_slack", 0.85}}},
      {"time", {{"duration", 0.03}, {"output_interval", 5.0}}}};
  const RunOut r = run_case("healthy", section);
  ResultsReader rr(r.dir / "solver" / "results.h5");
  ASSERT_GE(rr.steps(), 6u);
  EXPECT_TRUE(fs::exists(r.dir / "solver" / "results.xdmf"));
  const ParticleSet first = rr.step(0), last = rr.step(rr.steps() - 1);
  for (const char* f : {"position", "velocity", "deformation_gradient", "first_piola",
                        "cauchy_stress", "contact", "contact_pressure"})
    EXPECT_TRUE(last.body("leaflets").has(f)) << f;
  ASSERT_TRUE(last.body("chordae").has("force"));
  const double dp = 0.5e-3;
  double closest = 1e9;
  for (size_t k = 0; k < rr.steps(); ++k) closest = std::min(closest, leaflet_gap(rr.step(k)));
  const double r0 = mean_edge_radius(first), r1 = mean_edge_radius(last);
  double fmax = 0;
  for (double f : last.body("chordae").at("force").real) {
    EXPECT_GE(f, 0.0);
    fmax = std::max(fmax, f);
  }
  h5::Handle file = h5::open_file(r.dir / "solver" / "results.h5");
  h5::Handle g = h5::open_group(file.id(), step_group(rr.steps() - 1));
  const json sc = json::parse(h5::attr_string(g.id(), "scalars"));
  std::printf(
      "synthetic valve: %s steps, dt %.3e s, free-edge radius %.2f -> %.2f mm, "
      "closest leaflets %.2f dp, max chord force %.3f N, dp %.1f mmHg, %.3g "
      "particle-steps/s\n",
      r.summary["structure"]["steps"].dump().c_str(), r.summary["dt_max_s"].get<double>(), r0 * 1e3,
      r1 * 1e3, closest / dp, fmax, sc["transvalvular_pressure"].get<double>() / 133.322,
      r.summary["structure"]["particle_steps_per_s"].get<double>());
  EXPECT_LT(r1, 0.95 * r0) << "leaflets did not move towards closure";
  EXPECT_GT(closest, 0.8 * dp) << "leaflets interpenetrated";
  EXPECT_GT(fmax, 0.0) << "no chord in tension";
  EXPECT_TRUE(sc.contains("papillary_tips"));
  // the contact candidates are searched at the start and then only after enough motion
  const long searches = r.summary["structure"]["contact_searches"].get<long>();
  EXPECT_GE(searches, 1);
  EXPECT_LT(searches, r.summary["structure"]["steps"].get<long>() / 4);
  fs::remove_all(r.dir);
}

TEST(MitralSyntheticRun, ResumedRunIsBitIdentical) {
  // Uninterrupted 0.02 s with a checkpoint every 0.01 s, against a run that stops at its
  // 0.01 s checkpoint (the state a killed run leaves) and resumes to 0.02 s.
  json section = {
      {"structure", {{"start_fraction", 0.24}, {"mass_scaling", 400.0}, {"chord_slack", 0.85}}},
      {"time", {{"duration", 0.02}, {"output_interval", 4.0}}}};
  const RunOut whole = run_case("resume", section, "whole", true, 0.01);
  section["time"]["duration"] = 0.01;
  run_case("resume", section, "part", false, 0.01);
  const fs::path dir = whole.dir, scratch = dir / "part.scratch";
  ASSERT_TRUE(fs::exists(scratch / "checkpoint.h5"));
  fs::copy_file(dir / "part" / "results.h5", scratch / "results.h5");
  section["time"]["duration"] = 0.02;
  const RunOut resumed = run_case("resume", section, "part", false, 0.01, true);
  EXPECT_EQ(resumed.summary["structure"]["steps"], whole.summary["structure"]["steps"]);
  expect_identical_results(dir / "whole" / "results.h5", dir / "part" / "results.h5");
  // the checkpoint of another pathology is refused
  fs::create_directories(dir / "other.scratch");
  fs::copy_file(scratch / "checkpoint.h5", dir / "other.scratch" / "checkpoint.h5");
  fs::copy_file(dir / "part" / "results.h5", dir / "other.scratch" / "results.h5");
  section["structure"]["pathology"] = "traumatic_mr";
  EXPECT_THROW(run_case("resume", section, "other", false, 0.01, true), vsph::Error);
  fs::remove_all(dir);
}

TEST(MitralSyntheticRun, ABlowUpNamesTheStepAndTime) {
  // A leaflet 1000 x too soft for 300 mmHg, without artificial viscosity, at the largest CFL:
  // a particle inverts within a few milliseconds. The error says where in the run.
  const json section = {{"structure",
                         {{"start_fraction", 0.3},
                          {"youngs_modulus", 0.001},
                          {"peak_pressure", 300.0},
                          {"cfl", 1.0},
                          {"viscosity_alpha", 0.0},
                          {"pressure_ramp", 0.0}}},
                        {"time", {{"duration", 0.05}, {"output_interval", 50.0}}}};
  std::string message;
  try {
    run_case("blowup", section);
  } catch (const Error& e) {
    message = e.what();
  }
  ASSERT_FALSE(message.empty()) << "the run did not blow up";
  EXPECT_NE(message.find("blow-up: step "), std::string::npos) << message;  // both scenarios
  EXPECT_NE(message.find(", t = "), std::string::npos) << message;
  EXPECT_NE(message.find("inverted"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}
