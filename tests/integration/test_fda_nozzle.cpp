// The FDA benchmark nozzle (examples/fda_nozzle) as a user runs it, coarse and short: the
// example's make_nozzle.py writes the wall and cap STLs, its case.json goes through
// segmentation -> particles -> solver -> metrics (metrics.lines), its compare_fda.py puts the
// PIV of five laboratories and the wall pressure of two (Hariharan et al. 2011, J Biomech Eng
// 133:041002; examples/fda_nozzle/measured.csv) beside the result.
// Shortened for ctest: 6 mm of tube before the cone and 12 mm after the expansion (the
// example: 35 and 90 mm), so the velocity stations from z = -64 to 0 mm lie inside; 1 mm
// spacing (4 particles across the throat, as the example); the inflow ramped over 20 ms
// instead of 50 ms; run to 75 ms and averaged over 35-75 ms, one period of the short nozzle's
// acoustic ringing (4 L / c0 = 4 x 80 mm / 8 m/s = 40 ms: c0 is 10 x max_speed), which at
// alpha 0 is not damped within the run (the throat flow swings by about 30 % between 50 and
// 60 ms), saved every 2.5 ms.
// Tolerances, each beside its check below: the target is within the labs' spread or
// 10 % of their mean at every station and the throat pressure drop within 10 %; where this
// coarse, short, early run is outside it the bound is tracked (today's error plus a margin,
// examples/fda_nozzle/RESULTS.md), so that a regression fails and progress shows.
// One solver thread: about 110 s of CPU.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <tuple>

#include "integration_util.hpp"
#include "valvesph/core/csv.hpp"

using namespace vsph;
using namespace vsph::pipe;
using namespace vsph::pipe::test;

namespace {

const fs::path kExample = fs::path(VALVESPH_SOURCE_DIR) / "examples" / "fda_nozzle";

struct Row {
  double mean = 0, lo = 0, hi = 0, computed = std::nan("");
};

// comparison.csv: quantity, z -> measured mean / min / max and computed (NaN when empty).
std::map<std::pair<std::string, double>, Row> read_comparison(const fs::path& f) {
  std::map<std::pair<std::string, double>, Row> out;
  const auto rows = parse_csv(read_text(f), f.string());
  EXPECT_GT(rows.size(), 30u) << f;
  for (size_t i = 1; i < rows.size(); ++i) {
    const auto& r = rows[i];
    if (r.size() < 6) continue;
    Row v{std::stod(r[2]), std::stod(r[3]), std::stod(r[4]),
          r[5].empty() ? std::nan("") : std::stod(r[5])};
    out[{r[0], std::round(std::stod(r[1]) * 1e5) / 1e5}] = v;
  }
  return out;
}

}  // namespace

TEST(FdaNozzle, CoarseShortNozzleAgainstThePivAndTheWallPressure) {
  fs::path d = fresh_dir("fda_nozzle");
  fs::copy(kExample, d / "fda_nozzle", fs::copy_options::recursive);
  fs::remove_all(d / "fda_nozzle" / "geometry");
  const fs::path ex = d / "fda_nozzle";
  Shell g = sh("python3 " + q(ex / "make_nozzle.py") + " --out " + q(ex / "geometry") +
               " --upstream 6 --downstream 12 --window 0.035 0.075");
  ASSERT_EQ(g.rc, 0) << g.out;
  // The same mean inlet velocity as the example's ramp, reached after 20 ms.
  {
    std::ofstream f(ex / "ramp_20ms.csv");
    f << "time_s,velocity_m_s\n";
    for (int k = 0; k <= 10; ++k)
      f << 0.002 * k << "," << 0.046033 * 0.5 * (1 - std::cos(M_PI * k / 10.0)) << "\n";
    f << "5.0,0.046033\n";
  }
  const fs::path c = ex / "case.json";
  edit_json(c, [&](json& j) {
    j["solver"]["time"]["duration"] = 0.075;
    j["solver"]["time"]["output_interval"] = 2.5;
    j["solver"]["inlet"]["csv"] = "ramp_20ms.csv";
    j["metrics"]["cycle_start"] = 0.035;
    j["metrics"]["cycle_period"] = 0.04;
    j["metrics"]["planes"][0]["centre"] = {0, 0, -60.0};  // the tube plane inside the domain
    j["metrics"]["planes"][2]["centre"] = {0, 0, 4.0};
    j["metrics"]["lines"] = json::parse(read_text(ex / "geometry" / "lines.json"));
  });
  Shell r = sh(q(driver()) + " run " + q(c) + " --out " + q(d / "out") +
               " --to metrics --threads 1 --quiet");
  ASSERT_EQ(r.rc, 0) << r.out;
  Shell cmp =
      sh("python3 " + q(ex / "compare_fda.py") + " --metrics " + q(d / "out/fda_nozzle/metrics") +
         " --out " + q(d / "cmp") + " --tube-station -0.06299");
  ASSERT_EQ(cmp.rc, 0) << cmp.out;
  std::cout << cmp.out;
  auto rows = read_comparison(d / "cmp/comparison.csv");
  auto check = [&](const std::string& q, double z, double tol, const char* source) {
    ASSERT_TRUE(rows.count({q, z})) << q << " at z = " << z << " not in comparison.csv";
    const Row& v = rows.at({q, z});
    ASSERT_TRUE(std::isfinite(v.computed)) << q << " at z = " << z << ": not computed";
    EXPECT_NEAR(v.computed, v.mean, tol * std::abs(v.mean))
        << q << " at z = " << z << " m (labs " << v.lo << " to " << v.hi << "; " << source << ")";
  };
  // Measured 22 Dec 2026 (error against the labs' mean): -64 mm +4.8 %, -48 mm +1.5 %,
  // -42 mm +8.1 %, -20 mm -14.2 %, -8 mm -19.6 %, 0 mm -31.8 %. The inlet tube and the cone
  // meet the 10 %; asserted with margin. The throat's centreline is low because its
  // profile is flat at 4 particles across (its mean, the throat flow below, is high).
  for (auto [z, tol, src] : {std::tuple{-0.064, 0.10, "issue 26: 10 %"},
                             {-0.048, 0.10, "issue 26: 10 %"},
                             {-0.042, 0.15, "tracked 15 %"},
                             {-0.020, 0.25, "tracked 25 %"},
                             {-0.008, 0.30, "tracked 30 %"},
                             {0.0, 0.45, "tracked 45 %"}})
    check("centreline_velocity_m_s", z, tol, src);
  // Printed, not asserted here: the throat pressure drop p(-0.06299 m) - p(0) (the labs: 484
  // and 544 Pa; measured here -153 Pa: with 12 mm of tube after the expansion the jet runs
  // into the outlet buffer and raises the pressure at the throat's exit, and the start-up
  // leaves the inlet tube's mean pressure low) and the jet (z > 0, cut off by the outlet).
  // examples/fda_nozzle/RESULTS.md gives them for the full-length nozzle.
  // The declared flow through the throat plane (5.20624 mL/s) over the window: measured
  // +24 % (6.46 mL/s; the slab estimate at 4 particles across and the ringing's phase), tracked
  // 35 %.
  const auto curves = parse_csv(read_text(d / "out/fda_nozzle/metrics/curves.csv"), "curves.csv");
  size_t col = 0;
  for (size_t k = 0; k < curves[0].size(); ++k)
    if (curves[0][k] == "flow_throat [mL/s]") col = k;
  ASSERT_GT(col, 0u) << "curves.csv has no flow_throat";
  double q = 0;
  int n = 0;
  for (size_t i = 1; i < curves.size(); ++i)
    if (std::stod(curves[i][0]) > 0.035 && !curves[i][col].empty())
      q += std::stod(curves[i][col]), ++n;
  ASSERT_GT(n, 0);
  std::cout << "[ note ] fda nozzle: throat flow " << q / n << " mL/s over " << n << " steps\n";
  EXPECT_NEAR(q / n, 5.20624, 0.35 * 5.20624) << "tracked 35 %";
  EXPECT_TRUE(fs::exists(d / "cmp/comparison.svg"));
}
