// Unit tests of the report library: metrics.json and curves.csv reading, guideline
// grading, SVG helpers, principal stress, base64.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "fixture_tree.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/core/stress.hpp"
#include "valvesph/reports/html.hpp"
#include "valvesph/reports/metrics_data.hpp"
#include "valvesph/reports/pictures.hpp"
#include "valvesph/reports/reference_ranges.hpp"
#include "valvesph/reports/solver_data.hpp"
#include "valvesph/reports/svg_plot.hpp"

using namespace vsph::reports;
namespace fs = std::filesystem;

TEST(ReportMetrics, ReadsFixture) {
  auto mf = read_metrics_file(vsph::test::fixtures_dir() / "metrics_aortic.json");
  EXPECT_EQ(mf.case_id, "p01_native");
  EXPECT_EQ(mf.find("geometric_orifice_area")->status, "not_computed");
  EXPECT_FALSE(mf.find("geometric_orifice_area")->reason.empty());
  ASSERT_TRUE(mf.find("eoa_continuity")->time_s);
  ASSERT_TRUE(mf.find("tawss_mean")->window_s);
  auto mm = read_metrics_file(vsph::test::fixtures_dir() / "metrics_mitral_missing.json");
  ASSERT_NE(mm.find("max_principal_stress_max_location"), nullptr);
  EXPECT_TRUE(mm.find("max_principal_stress_max_location")->value.is_array());
  EXPECT_EQ(mm.find("max_principal_stress_max_location")->region, "P3");
}

TEST(ReportMetrics, RejectsBadEntriesNamingThem) {
  fs::path d = vsph::test::fresh_dir("badmetrics");
  auto write = [&](const std::string& text) {
    std::ofstream(d / "m.json") << text;
    return d / "m.json";
  };
  try {
    read_metrics_file(write(R"({"case_id":"a","scenario":"aortic_fsi","metrics":[{"name":"x",)"
                            R"("value":1,"status":"ok"}]})"));
    FAIL() << "missing unit accepted";
  } catch (const vsph::Error& e) {
    EXPECT_NE(std::string(e.what()).find("metrics[0] (x): unit"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_metrics_file(write(R"({"case_id":"a","scenario":"s","metrics":[{"name":"x",)"
                                       R"("unit":"1","value":null,"status":"ok"}]})")),
               vsph::Error);
  EXPECT_THROW(read_metrics_file(write(R"({"case_id":"a","scenario":"s","metrics":[{"name":"x",)"
                                       R"("unit":"1","value":"big","status":"ok"}]})")),
               vsph::Error);
  // Issue 32: a wrong type in an optional text, or a number beyond double, names the file.
  const std::string f = (d / "m.json").string();
  auto error = [&](const std::string& text) {
    try {
      read_metrics_file(write(text));
    } catch (const vsph::Error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(error(R"({"case_id":"a","scenario":"s","metrics":[{"name":"x","unit":"1",)"
                  R"("value":1,"status":"ok","definition":5}]})"),
            f + ": metrics[0] (x): definition: expected a string");
  EXPECT_EQ(error(R"({"case_id":"a","scenario":"s","metrics":[{"name":"x","unit":"1",)"
                  R"("value":1e400,"status":"ok"}]})"),
            f + ": invalid JSON: number overflow parsing '1e400'");
  vsph::test::remove_output(d);
}

TEST(ReportCurves, ReadsHeaderUnitsAndValues) {
  auto c = read_curves_file(vsph::test::fixtures_dir() / "curves_aortic.csv");
  ASSERT_EQ(c.series.size(), 5u);
  EXPECT_EQ(c.series[0].name, "flow_inlet");
  EXPECT_EQ(c.series[0].unit, "mL/s");
  EXPECT_EQ(c.time_s.size(), c.series[3].values.size());
  EXPECT_DOUBLE_EQ(c.time_s[1], 0.01);
  EXPECT_EQ(split_header("opening [1]").second, "1");
  EXPECT_EQ(split_header("plain").first, "plain");
}

Metric scalar(const std::string& name, double v, const std::string& unit) {
  Metric m;
  m.name = name, m.value = v, m.unit = unit, m.status = "ok";
  return m;
}

TEST(ReportGrades, AorticAreaGradientAndJet) {
  auto g = grade_metric(scalar("eoa_continuity", 3.43, "cm^2"), "aortic_fsi", "primary");
  ASSERT_TRUE(g);
  EXPECT_FALSE(g->flagged);
  g = grade_metric(scalar("eoa_gorlin", 80, "mm^2"), "aortic_fsi", "primary");  // 0.8 cm^2
  ASSERT_TRUE(g);
  EXPECT_TRUE(g->flagged);
  EXPECT_NE(g->band.find("severe"), std::string::npos);
  g = grade_metric(scalar("pressure_drop_mean", 45, "mmHg"), "aortic_fsi", "primary");
  ASSERT_TRUE(g && g->flagged);
  EXPECT_NE(g->band.find("severe"), std::string::npos);
  g = grade_metric(scalar("pressure_drop_mean", 4, "mmHg"), "aortic_fsi", "primary");
  ASSERT_TRUE(g);
  EXPECT_FALSE(g->flagged);
  g = grade_metric(scalar("peak_jet_velocity", 4.2, "m/s"), "aortic_fsi", "primary");
  ASSERT_TRUE(g && g->flagged);
  // A peak gradient has no guideline range here; a mitral metric is not graded as aortic.
  EXPECT_FALSE(grade_metric(scalar("pressure_drop_peak", 30, "mmHg"), "aortic_fsi", "primary"));
  EXPECT_FALSE(grade_metric(scalar("eoa_continuity", 3, "cm^2"), "mitral_structural", "primary"));
  // A unit of another dimension is never compared.
  EXPECT_FALSE(grade_metric(scalar("eoa_continuity", 3, "mmHg"), "aortic_fsi", "primary"));
}

// A mechanical aortic valve is graded by the prosthetic valve criteria (Zoghbi et al. 2009),
// not by the native stenosis grades; DVI and acceleration time grade a prosthesis only.
TEST(ReportGrades, MechanicalAorticValveByProstheticCriteria) {
  Applicability mech;
  mech.valve_kind = "mechanical";
  auto g = grade_metric(scalar("eoa_continuity", 2.7, "cm^2"), "aortic_fsi", "primary", mech);
  ASSERT_TRUE(g);
  EXPECT_FALSE(g->flagged);
  EXPECT_EQ(g->range->quantity, "prosthetic aortic valve EOA");
  // The same EOA of a native valve is a mild reduction (1.5-3.0 cm^2).
  EXPECT_TRUE(
      grade_metric(scalar("eoa_continuity", 2.7, "cm^2"), "aortic_fsi", "primary")->flagged);
  g = grade_metric(scalar("eoa_gorlin", 100, "mm^2"), "aortic_fsi", "primary", mech);  // 1 cm^2
  ASSERT_TRUE(g && g->flagged);
  EXPECT_NE(g->band.find("possible stenosis"), std::string::npos);
  // Mean gradient 17.64 mmHg: normal for a prosthesis (< 20), elevated for a native valve.
  EXPECT_FALSE(
      grade_metric(scalar("pressure_drop_mean", 17.64, "mmHg"), "aortic_fsi", "primary", mech)
          ->flagged);
  g = grade_metric(scalar("pressure_drop_mean", 36, "mmHg"), "aortic_fsi", "primary", mech);
  ASSERT_TRUE(g && g->flagged);
  EXPECT_NE(g->band.find("significant stenosis"), std::string::npos);
  g = grade_metric(scalar("peak_jet_velocity", 3.5, "m/s"), "aortic_fsi", "primary", mech);
  ASSERT_TRUE(g && g->flagged);
  EXPECT_NE(g->band.find("possible"), std::string::npos);
  EXPECT_FALSE(grade_metric(scalar("peak_jet_velocity", 2.5, "m/s"), "aortic_fsi", "primary", mech)
                   ->flagged);
  // DVI: >= 0.30 normal, 0.25-0.29 possible, < 0.25 significant.
  EXPECT_FALSE(
      grade_metric(scalar("doppler_velocity_index", 0.30, "1"), "aortic_fsi", "primary", mech)
          ->flagged);
  g = grade_metric(scalar("doppler_velocity_index", 0.27, "1"), "aortic_fsi", "primary", mech);
  ASSERT_TRUE(g && g->flagged);
  EXPECT_NE(g->band.find("possible"), std::string::npos);
  g = grade_metric(scalar("doppler_velocity_index", 0.2, "1"), "aortic_fsi", "primary", mech);
  EXPECT_NE(g->band.find("significant"), std::string::npos);
  // Acceleration time in s converts to the range's ms: 0.095 s = 95 ms, possible stenosis.
  g = grade_metric(scalar("acceleration_time", 0.095, "s"), "aortic_fsi", "primary", mech);
  ASSERT_TRUE(g && g->flagged);
  EXPECT_NE(g->band.find("80-100 ms"), std::string::npos);
  EXPECT_FALSE(
      grade_metric(scalar("acceleration_time", 70, "ms"), "aortic_fsi", "primary", mech)->flagged);
  // Regurgitant fraction: < 30 % mild (a mechanical valve's built-in backflow), > 50 % severe.
  EXPECT_FALSE(
      grade_metric(scalar("regurgitant_fraction", 8, "%"), "aortic_fsi", "primary", mech)->flagged);
  g = grade_metric(scalar("regurgitant_fraction", 55, "%"), "aortic_fsi", "primary", mech);
  ASSERT_TRUE(g && g->flagged);
  EXPECT_EQ(g->range->quantity, "prosthetic aortic regurgitant fraction");
  // A native valve: no DVI or acceleration-time grade; its regurgitant fraction by ACC/AHA.
  EXPECT_FALSE(grade_metric(scalar("doppler_velocity_index", 0.2, "1"), "aortic_fsi", "primary"));
  EXPECT_FALSE(grade_metric(scalar("acceleration_time", 120, "ms"), "aortic_fsi", "primary"));
  EXPECT_EQ(grade_metric(scalar("regurgitant_fraction", 55, "%"), "aortic_fsi", "primary")
                ->range->quantity,
            "aortic regurgitant fraction");
  // Without a valve nothing of a valve is graded, whatever its kind.
  mech.valve = false;
  EXPECT_FALSE(grade_metric(scalar("eoa_continuity", 2.7, "cm^2"), "aortic_fsi", "primary", mech));
}

TEST(ReportGrades, MitralEroaDependsOnEtiology) {
  auto m = scalar("regurgitant_orifice_area", 35, "mm^2");  // 0.35 cm^2
  auto p = grade_metric(m, "mitral_structural", "primary");
  auto s = grade_metric(m, "mitral_structural", "secondary");
  ASSERT_TRUE(p && s);
  EXPECT_NE(p->band.find("moderate"), std::string::npos);
  EXPECT_NE(s->band.find("severe"), std::string::npos);
  EXPECT_FALSE(
      grade_metric(scalar("regurgitant_orifice_area", 10, "mm^2"), "mitral_structural", "primary")
          ->flagged);
}

TEST(ReportGrades, WallShearRanges) {
  EXPECT_TRUE(grade_metric(scalar("tawss_mean", 0.3, "Pa"), "aortic_fsi", "primary")->flagged);
  EXPECT_FALSE(grade_metric(scalar("tawss_mean", 1.0, "Pa"), "aortic_fsi", "primary")->flagged);
  EXPECT_FALSE(grade_metric(scalar("pswss_max", 9.0, "Pa"), "aortic_fsi", "primary"));
  EXPECT_TRUE(grade_metric(scalar("osi_mean", 0.34, "1"), "aortic_fsi", "primary")->flagged);
  EXPECT_FALSE(grade_metric(scalar("osi_mean", 0.2, "1"), "aortic_fsi", "primary")->flagged);
  EXPECT_TRUE(grade_metric(scalar("ecap_mean", 2.0, "1/Pa"), "aortic_fsi", "primary")->flagged);
  Metric nc = scalar("tawss_mean", 0, "Pa");
  nc.status = "not_computed", nc.value = nullptr;
  EXPECT_FALSE(grade_metric(nc, "aortic_fsi", "primary"));
}

TEST(ReportSvg, TicksAndQuartiles) {
  auto t = nice_ticks(0.0, 0.8);
  ASSERT_GE(t.size(), 3u);
  EXPECT_LE(t.front(), 0.0 + 1e-12);
  EXPECT_GE(t.back(), 0.8 - 1e-12);
  Box b = summarise("x", {4, 1, 3, 2, 5, std::nan("")});
  EXPECT_EQ(b.n, 5u);
  EXPECT_DOUBLE_EQ(b.median, 3);
  EXPECT_DOUBLE_EQ(b.q1, 2);
  EXPECT_DOUBLE_EQ(b.q3, 4);
  std::string svg =
      svg_line_plot({"T<1>", "t", "y", {{"a&b", {0, 1, 2}, {1, std::nan(""), 3}, 0}}, {}});
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("a&amp;b"), std::string::npos);
  EXPECT_NE(svg.find("T&lt;1&gt;"), std::string::npos);
  EXPECT_EQ(svg.find("NaN"), std::string::npos);
}

TEST(ReportStress, MaxPrincipalOfRotatedTensor) {
  // sigma = R diag(3, 1, -2) R^T with R a rotation about z by 30 degrees.
  double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  double R[3][3] = {{c, -s, 0}, {s, c, 0}, {0, 0, 1}}, d[3] = {3, 1, -2}, sig[9];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      sig[3 * i + j] = 0;
      for (int k = 0; k < 3; ++k) sig[3 * i + j] += R[i][k] * d[k] * R[j][k];
    }
  EXPECT_NEAR(vsph::max_principal_stress(vsph::mat3_row_major(sig)), 3.0, 1e-12);
  double uniaxial[9] = {0, 0, 0, 0, 0, 0, 0, 0, -5};
  EXPECT_NEAR(vsph::max_principal_stress(vsph::mat3_row_major(uniaxial)), 0.0, 1e-12);
}

TEST(ReportHtml, Base64AndRedaction) {
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
  vsph::json j{{"inputs", {{"label_map", "/data/Jane_Doe/ct.nii.gz"}}}, {"n", 3}, {"mode", "open"}};
  auto r = redact_paths(j);
  EXPECT_EQ(r["inputs"]["label_map"], "[path withheld]");
  EXPECT_EQ(r["mode"], "open");
  EXPECT_EQ(r["n"], 3);
}

TEST(ReportHtml, WithholdsAbsolutePaths) {
  std::vector<std::pair<fs::path, std::string>> names{{"/data/out/p01/solver", "solver"},
                                                      {"/data/out/p01", "[case folder]"}};
  EXPECT_EQ(withhold_paths("(/data/out/p01/solver/results.h5: no step).", names),
            "(solver/results.h5: no step).");
  EXPECT_EQ(withhold_paths("in /data/out/p01/x.json and /home/jane/ct.nii.gz.", names),
            "in [case folder]/x.json and [path withheld].");
  // Not paths: units, fractions, closing tags, URLs, base64 data.
  const std::string keep =
      "<td>mL/s</td> 1/Pa a / b <br/> http://x.org/a data:image/png;base64,iVB/+9w=\"";
  EXPECT_EQ(withhold_paths(keep, names), keep);
}

TEST(ReportViews, MitralViewsFollowTheValveAxis) {
  auto v = anatomical_views("mitral_structural", std::array<double, 3>{0, 0, -2});
  ASSERT_EQ(v.size(), 3u);
  EXPECT_NEAR(v[2].direction[2], -1.0, 1e-12);  // ventricular view: camera on the apex side
  EXPECT_NEAR(v[0].direction[2], 1.0, 1e-12);   // camera on the atrial side
  EXPECT_NEAR(v[0].up[1], -1.0, 1e-12);         // anterior (LPS -y) up
  EXPECT_NE(v[0].name.find("atrial"), std::string::npos);
  auto f = anatomical_views("mitral_structural", std::nullopt);
  EXPECT_NE(f[0].name.find("no valve axis"), std::string::npos);
}
