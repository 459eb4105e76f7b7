// The mitral phantom at the resolution the project ships (examples/mitral_phantom: 1 mm
// spacing, 3 layers through 1 mm, 156 chordae), one whole healthy cycle through the driver to
// the metrics stage: the production outputs people read, each against a reference.
// - Published (mitral SPH paper; ../shared/reference/README.md): healthy valve open 0-20 % of
//   the cycle, closing from 25 %, reopening at 70 %; mean peak-systolic maximum principal
//   stress 127.7 kPa. The phantom is an idealised valve, not the paper's patient, so these
//   are bands of ours around the paper's numbers: closed (orifice < 5 % of its maximum) between
//   25 and 35 % of the cycle, reopened between 60 and 75 %, mean stress within 25 % of 127.7.
// - The guideline (ASE 2017 native valve regurgitation): a healthy valve's regurgitant orifice
//   below 20 mm^2 (EROA of mild MR); the leaflets meet (coaptation length > 0) and no leaflet
//   particle is inside another leaflet.
// - Repeatability (tracked bounds): the same cycle measured 13 and 21 Dec 2026 and 22 Dec
//   2026 (examples/mitral_phantom/RESULTS.md): closes at 30.2 / 30.2 / 30.2 %, reopens at
//   64.9 / 65.0 / 65.1 %, mean stress at 0.32 s 103.6 / 105.2 / 107.3 kPa. Bounds: +-1 % of
//   the cycle for the timings, +-6 % around 105.4 kPa for the stress (the spread of the three
//   builds plus a margin), so a change of the physics shows.
// Shortcut: mass scaling 100 (the shipped demo setting; all inertia x 100), whose effect on
// these numbers is not measured here (issue 31). One solver thread: about 70 s of CPU.
#include <gtest/gtest.h>

#include "integration_util.hpp"

using namespace vsph;
using namespace vsph::pipe;
using namespace vsph::pipe::test;

namespace {

double metric(const json& metrics, const std::string& name) {
  for (const auto& m : metrics["metrics"])
    if (m["name"] == name) {
      EXPECT_EQ(m["status"], "ok") << name << ": " << m.dump();
      return m["status"] == "ok" ? m["value"].get<double>() : std::nan("");
    }
  ADD_FAILURE() << name << " is not in metrics.json";
  return std::nan("");
}

}  // namespace

TEST(MitralPhantomCycle, ShippedResolutionClosesReopensAndCarriesThePapersStress) {
  fs::path d = fresh_dir("mitral_cycle");
  fs::path c = copy_examples(d) / "mitral_phantom/case.json";
  edit_json(c, [](json& j) {
    json& s = j["solver"]["structure"];
    s["start_fraction"] = 0.0;  // the whole cycle from the open valve
    j["solver"]["time"].erase("duration");  // one cycle
    j["report"]["pictures"] = false;
  });
  Shell r = sh(q(driver()) + " run " + q(c) + " --out " + q(d / "out") +
               " --to metrics --threads 1 --quiet");
  ASSERT_EQ(r.rc, 0) << r.out;
  const json m = json::parse(read_text(d / "out/mitral_phantom/metrics/metrics.json"));
  const double closes = metric(m, "valve_closing_time"), opens = metric(m, "valve_opening_time");
  const double s1 = metric(m, "max_principal_stress_mean_all");
  std::cout << "[ note ] mitral phantom: closes at " << 100 * closes << " %, reopens at "
            << 100 * opens << " % of the cycle, mean s1 at peak systole " << s1 << " kPa, ROA "
            << metric(m, "regurgitant_orifice_area") << " mm^2, coaptation length "
            << metric(m, "coaptation_length") << " mm\n";
  // The paper's healthy valve (bands of ours: an idealised valve, not the paper's patient).
  EXPECT_GT(closes, 0.25);
  EXPECT_LT(closes, 0.35);
  EXPECT_GT(opens, 0.60);
  EXPECT_LT(opens, 0.75);
  EXPECT_NEAR(s1 / 127.7, 1.0, 0.25);
  // The guideline and the contact.
  EXPECT_LT(metric(m, "regurgitant_orifice_area"), 20.0);
  EXPECT_GT(metric(m, "coaptation_length"), 0.0);
  EXPECT_EQ(metric(m, "leaflet_penetration_particles_max"), 0.0);
  // Repeatability: tracked bounds from three builds' runs of this cycle.
  EXPECT_NEAR(closes, 0.302, 0.01);
  EXPECT_NEAR(opens, 0.650, 0.01);
  EXPECT_NEAR(s1 / 105.4, 1.0, 0.06);
  fs::remove_all(d);
}
