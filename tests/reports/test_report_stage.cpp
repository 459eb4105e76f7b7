// Integration tests of valvesph-report on small fixture trees: structure of the report
// (every metric of metrics.json with its unit, nothing else), missing metrics explained,
// pictures or an explicit reason, scenario comparison, cohort CSV round trip, bad inputs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <set>

#include "fixture_tree.hpp"
#include "valvesph/core/config.hpp"
#include "valvesph/core/csv.hpp"
#include "valvesph/core/manifest.hpp"
#include "valvesph/core/process.hpp"
#include "valvesph/reports/html.hpp"

using namespace vsph::test;
using vsph::json;

namespace {

const std::string kReport = std::string(VALVESPH_BIN_DIR) + "/valvesph-report";

// data-metric/data-unit pairs of the metric tables.
std::map<std::string, std::string> shown_metrics(const std::string& html) {
  std::map<std::string, std::string> out;
  std::regex row("<tr class=\"metric[^\"]*\" data-metric=\"([^\"]*)\" data-unit=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), row); it != std::sregex_iterator();
       ++it)
    out[(*it)[1]] = (*it)[2];
  return out;
}

// Page one: the findings block comes before every other section.
void expect_findings_first(const std::string& html) {
  const size_t f = html.find("<h2>Findings</h2>");
  ASSERT_NE(f, std::string::npos) << "no findings block";
  EXPECT_EQ(html.find("<h2"), f) << "a section comes before the findings";
}

// Each finding of the scenario's set is a row of the findings table or named, with its reason
// in the appendix, as not available.
void expect_findings_complete(const std::string& html,
                              const std::vector<std::pair<std::string, std::string>>& set) {
  const size_t end = html.find("</section>", html.find("id=\"findings\""));
  const std::string block = html.substr(0, end);
  const size_t absent = block.find("id=\"findings-absent\"");
  for (const auto& [id, title] : set) {
    const bool row = block.find("data-finding=\"" + id + "\"") != std::string::npos;
    const bool named =
        absent != std::string::npos && block.find(title, absent) != std::string::npos;
    EXPECT_TRUE(row || named) << id << " (" << title << ") is neither a finding nor named absent";
    if (named)
      EXPECT_NE(html.find("<li class=\"not-computed\">finding: " + title), std::string::npos)
          << title << ": no reason in the appendix";
  }
}

// Main tables hold computed values only; no absolute path of the machine anywhere.
void expect_clean(const std::string& html, const fs::path& out) {
  EXPECT_EQ(html.find("data-status=\"not_computed\""), std::string::npos);
  for (size_t t = html.find("<table"); t != std::string::npos; t = html.find("<table", t + 1)) {
    const std::string table = html.substr(t, html.find("</table>", t) - t);
    EXPECT_EQ(table.find("not computed"), std::string::npos) << table.substr(0, 300);
  }
  EXPECT_EQ(html.find(out.string()), std::string::npos) << "the output folder's path is shown";
  std::smatch m;
  EXPECT_FALSE(std::regex_search(html, m, std::regex("[\\s\"'(>=:]/(tmp|home|root|work|usr)/")))
      << "absolute path: " << m.str();
}

// Quantile by linear interpolation between order statistics (Hyndman & Fan type 7).
double quantile7(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double h = (v.size() - 1) * q;
  const size_t i = static_cast<size_t>(h);
  return i + 1 < v.size() ? v[i] + (h - i) * (v[i + 1] - v[i]) : v[i];
}

// A picture's colour range (figures/pictures.json) is the 2nd-98th percentile of its field,
// inside the field's extremes, with the outliers counted.
void expect_colour_range(const fs::path& c, const std::string& picture,
                         const std::vector<double>& field) {
  json r = vsph::read_json_file((c / "report" / "figures" / "pictures.json").string())[picture];
  const double lo = quantile7(field, 0.02), hi = quantile7(field, 0.98);
  EXPECT_NEAR(r["lo"].get<double>(), lo, 1e-9 * std::abs(hi)) << picture;
  EXPECT_NEAR(r["hi"].get<double>(), hi, 1e-9 * std::abs(hi)) << picture;
  const auto [mn, mx] = std::minmax_element(field.begin(), field.end());
  EXPECT_GE(r["lo"].get<double>(), *mn) << picture;
  EXPECT_LE(r["hi"].get<double>(), *mx) << picture;
  EXPECT_LT(r["lo"].get<double>(), r["hi"].get<double>()) << picture;
  EXPECT_EQ(r["below"].get<size_t>(),
            std::count_if(field.begin(), field.end(), [&](double v) { return v < lo; }));
  EXPECT_EQ(r["above"].get<size_t>(),
            std::count_if(field.begin(), field.end(), [&](double v) { return v > hi; }));
}

// Runs the report on the case folder's stage folders `ins`; returns report.html.
std::string report_html(const fs::path& out, const fs::path& c, const fs::path& cf,
                        const std::vector<std::string>& ins) {
  std::string cmd = kReport + " --case " + cf.string();
  for (const auto& i : ins) cmd += " --in " + (c / i).string();
  const int rc = run(cmd + " --out " + (c / "report").string(), out / "log.txt");
  EXPECT_EQ(rc, 0) << read_text(out / "log.txt");
  return read_text(c / "report" / "report.html");
}

bool rendering_possible() {
  const char* d = std::getenv("DISPLAY");
  return (d && *d) || !vsph::find_in_path("xvfb-run").empty();
}

}  // namespace

TEST(ReportStage, EveryMetricWithItsUnitAndNothingElse) {
  fs::path out = fresh_dir("structure");
  TreeOptions o{"metrics_aortic.json", "curves_aortic.csv", true, true};
  o.lumen = true;
  o.fluid = true;
  fs::path c = make_case_tree(out, o);
  fs::path cf =
      write_case_file(c, R"({"pictures": true, "picture_width": 400, "picture_height": 300})");
  int rc = run(kReport + " --case " + cf.string() + " --in " + (c / "metrics").string() + " --in " +
                   (c / "solver").string() + " --in " + (c / "segmentation").string() + " --out " +
                   (c / "report").string(),
               out / "log.txt");
  ASSERT_EQ(rc, 0) << read_text(out / "log.txt");
  std::string html = read_text(c / "report" / "report.html");
  json mj = vsph::read_json_file((c / "metrics" / "metrics.json").string());
  auto shown = shown_metrics(html);
  size_t computed = 0;
  for (const auto& m : mj["metrics"]) {
    const std::string name = m["name"];
    auto it = shown.find(name);
    if (m["status"] != "ok") {
      // Not in the tables: one line of the appendix with the metrics stage's reason.
      EXPECT_EQ(it, shown.end()) << name;
      EXPECT_NE(html.find("<li class=\"not-computed\">metric <code>" + name +
                          "</code>: " + m["reason"].get<std::string>()),
                std::string::npos)
          << name;
      continue;
    }
    ++computed;
    ASSERT_NE(it, shown.end()) << name << " missing from the report";
    EXPECT_EQ(it->second, vsph::reports::html_escape(m["unit"].get<std::string>()));
  }
  EXPECT_EQ(shown.size(), computed);
  expect_findings_first(html);
  expect_clean(html, out);
  // A valve (the leaflets of results.h5) and a whole cycle: the aortic valve set, graded.
  expect_findings_complete(html, {{"eoa", "Effective orifice area"},
                                  {"mean_gradient", "Mean transvalvular gradient"},
                                  {"peak_gradient", "Peak transvalvular gradient"},
                                  {"peak_velocity", "Peak jet velocity"},
                                  {"dvi", "Doppler velocity index"},
                                  {"regurgitant_fraction", "Regurgitant fraction"},
                                  {"timing", "Valve closing and opening"},
                                  {"outflow", "Outflow split"},
                                  {"tawss_low_area", "Wall area at risk: low TAWSS"},
                                  {"ecap_area", "Wall area at risk: high ECAP"}});
  EXPECT_NE(html.find("data-finding=\"mean_gradient\"><td><b>Mean transvalvular gradient</b></td>"
                      "<td>mean 9.27 mmHg (5-20 mmHg)</td><td><span class=\"flagmark\">&#9873; "
                      "elevated, mild stenosis range</span>"),
            std::string::npos);
  EXPECT_NE(html.find("<td>EOA 3.43 cm^2 (3-4 cm^2)</td><td><span>normal</span>"),
            std::string::npos);
  EXPECT_EQ(html.find("id=\"window-note\""), std::string::npos);
  // Guideline flags: mean gradient 9.27 mmHg and OSI 0.34 are outside normal; EOA 3.43 is not.
  EXPECT_NE(html.find("class=\"metric flag\" data-metric=\"pressure_drop_mean\""),
            std::string::npos);
  EXPECT_NE(html.find("class=\"metric flag\" data-metric=\"osi_mean\""), std::string::npos);
  EXPECT_NE(html.find("class=\"metric\" data-metric=\"eoa_continuity\""), std::string::npos);
  // Self-contained: no external references.
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  // Header, plots, stress distributions, provenance and solver health.
  EXPECT_NE(html.find("p01_native"), std::string::npos);
  EXPECT_NE(html.find("0123456789abcdef0123456789abcdef01234567"), std::string::npos);
  EXPECT_NE(html.find("Orifice area over time"), std::string::npos);
  EXPECT_NE(html.find("Flow over time"), std::string::npos);
  EXPECT_NE(html.find("Max principal stress per region"), std::string::npos);
  EXPECT_NE(html.find("mass_balance_error"), std::string::npos);
  EXPECT_NE(html.find("time step reduced"), std::string::npos);
  EXPECT_NE(html.find("peak systole"), std::string::npos);
  EXPECT_TRUE(fs::exists(c / "report" / "figures" / "stress_by_leaflet.svg"));
  if (rendering_possible()) {
    EXPECT_NE(html.find("data:image/png;base64,"), std::string::npos) << "no picture rendered";
    EXPECT_EQ(html.find("picture-missing"), std::string::npos) << "a picture failed";
    EXPECT_TRUE(fs::exists(c / "report" / "figures" / "wall_tawss_1.png"));
    EXPECT_TRUE(fs::exists(c / "report" / "figures" / "wall_ecap_2.png"));
    // TAWSS, OSI and ECAP on the lumen surface, front and back.
    EXPECT_NE(html.find("Aortic wall OSI (back (posterior) view), on the lumen surface"),
              std::string::npos);
    EXPECT_TRUE(fs::exists(c / "report" / "figures" / "coaptation_zone.png"));
  } else {
    EXPECT_NE(html.find("not rendered: no X display"), std::string::npos);
  }
  // The wall maps' range: percentiles of the fixture's TAWSS (0.3 + 2 i / 30 Pa, 30 x 16).
  std::vector<double> tawss;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 16; ++j) tawss.push_back(0.3 + 2.0 * i / 30);
  expect_colour_range(c, "wall_tawss_1", tawss);
  // The jet at peak systole (0.2 s, step 2: full speed) on the vena contracta plane (z = 10 mm,
  // the fixture's grid layer there): 1.5 (1 - r^2 / 144) m/s, r <= 12 mm.
  std::vector<double> jet;
  for (int ix = -6; ix <= 6; ++ix)
    for (int iy = -6; iy <= 6; ++iy)
      if (double r2 = 4.0 * (ix * ix + iy * iy); r2 <= 144) jet.push_back(1.5 * (1 - r2 / 144));
  expect_colour_range(c, "flow_velocity_plane", jet);
  if (rendering_possible()) {
    EXPECT_TRUE(fs::exists(c / "report" / "figures" / "flow_velocity_plane.png"));
    // A valve: the findings show the jet.
    EXPECT_LT(html.find("data-picture=\"flow_velocity_plane\""), html.find("id=\"metrics\""));
  }
  // Identical inputs: the stage is skipped.
  rc = run(kReport + " --case " + cf.string() + " --in " + (c / "metrics").string() + " --in " +
               (c / "solver").string() + " --in " + (c / "segmentation").string() + " --out " +
               (c / "report").string(),
           out / "log2.txt");
  EXPECT_EQ(rc, 0);
  EXPECT_NE(read_text(out / "log2.txt").find("up to date"), std::string::npos);
  remove_output(out);
}

// The metrics stage's own example outputs (tests/metrics/fixtures), with its fields.h5 layout.
TEST(ReportStage, MetricsStageExampleIsReportedCompletely) {
  fs::path mdir = fs::path(VALVESPH_SOURCE_DIR) / "tests/metrics/fixtures";
  if (!fs::exists(mdir / "metrics_example.json"))
    GTEST_SKIP() << mdir.string() << "/metrics_example.json absent (metrics stage not built)";
  fs::path out = fresh_dir("metrics_example");
  TreeOptions o{(mdir / "metrics_example.json").string(), (mdir / "curves_example.csv").string()};
  o.leaflet_fields = true;
  o.particles = true;
  fs::path c = make_case_tree(out, o);
  fs::path cf = write_case_file(c, R"({"picture_width": 400, "picture_height": 300})");
  int rc = run(kReport + " --case " + cf.string() + " --in " + (c / "metrics").string() + " --in " +
                   (c / "particles").string() + " --out " + (c / "report").string(),
               out / "log.txt");
  ASSERT_EQ(rc, 0) << read_text(out / "log.txt");
  std::string html = read_text(c / "report" / "report.html");
  json mj = vsph::read_json_file((c / "metrics" / "metrics.json").string());
  auto shown = shown_metrics(html);
  for (const auto& m : mj["metrics"])
    if (m["status"] == "ok")
      EXPECT_EQ(shown[m["name"].get<std::string>()],
                vsph::reports::html_escape(m["unit"].get<std::string>()))
          << m["name"];
  expect_findings_first(html);
  expect_clean(html, out);
  expect_findings_complete(html, {{"mr_grade", "Mitral regurgitation"},
                                  {"coaptation", "Coaptation length and height"},
                                  {"prolapse", "Prolapse by scallop"},
                                  {"stress_anterior", "Max principal stress, anterior leaflet"},
                                  {"stress_posterior", "Max principal stress, posterior leaflet"},
                                  {"timing", "Valve closing and opening"}});
  EXPECT_NE(html.find("<td>EROA 10.2 mm^2 (&lt; 20 mm^2)</td><td><span>none or mild MR</span>"),
            std::string::npos);
  // 10.2 mm^2 = 0.102 cm^2: below the 0.20 cm^2 moderate grade.
  EXPECT_NE(html.find("class=\"metric\" data-metric=\"regurgitant_orifice_area\""),
            std::string::npos);
  EXPECT_NE(html.find("none or mild MR"), std::string::npos);
  EXPECT_NE(html.find("Max principal stress per region"), std::string::npos);
  EXPECT_NE(html.find("metrics/fields.h5"), std::string::npos);
  EXPECT_TRUE(fs::exists(c / "report" / "figures" / "metrics_max_principal_stress_regions.svg"));
  if (rendering_possible()) {
    EXPECT_TRUE(fs::exists(c / "report" / "figures" / "coaptation_zone.png"));
    EXPECT_TRUE(fs::exists(c / "report" / "figures" / "valve_stress_3.png"));
    // The findings show the atrial view of the stress.
    const size_t f = html.find("data-picture=\"valve_stress_1\"");
    EXPECT_LT(f, html.find("id=\"metrics\""));
  }
  // The leaflets are drawn as surfaces; the colour range is the field's 2nd-98th percentile
  // (the fixture's stress: 2 x (50 + 10 j + 2 i) kPa on the 20 x 10 sheet, one layer), with
  // the values outside it counted in the caption.
  EXPECT_NE(html.find("Leaflet mid-surfaces (200 particle columns of 1 layers)"),
            std::string::npos);
  std::vector<double> field;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 10; ++j) field.push_back(2 * (50 + 10 * j + 2 * i));
  expect_colour_range(c, "valve_stress_1", field);
  remove_output(out);
}

TEST(ReportStage, MissingMetricsAreNamedWithTheirReason) {
  fs::path out = fresh_dir("missing");
  fs::path c = make_case_tree(out, {"metrics_mitral_missing.json", "", false, false});
  fs::path cf = write_case_file(c, R"({"mitral_regurgitation": "secondary"})");
  int rc = run(kReport + " --case " + cf.string() + " --in " + (c / "metrics").string() +
                   " --out " + (c / "report").string(),
               out / "log.txt");
  ASSERT_EQ(rc, 0) << read_text(out / "log.txt");
  std::string html = read_text(c / "report" / "report.html");
  size_t listed = 0;
  for (size_t p = html.find("<li class=\"not-computed\">metric "); p != std::string::npos;
       p = html.find("<li class=\"not-computed\">metric ", p + 1))
    ++listed;
  EXPECT_EQ(listed, 2u);
  expect_clean(html, out);
  EXPECT_NE(html.find("no coaptation at peak systole: the leaflets do not touch"),
            std::string::npos);
  EXPECT_NE(html.find("the solver folder has no contact field"), std::string::npos);
  EXPECT_NE(html.find("the metrics stage wrote no curves.csv"), std::string::npos);
  EXPECT_NE(html.find("no solver folder was given to the report"), std::string::npos);
  EXPECT_NE(html.find("Solver health</h3><p class=\"missing\">Not reported"), std::string::npos);
  EXPECT_EQ(shown_metrics(html).size(), 2u);
  // No simulated span known (no curves, no solver): the top says so and nothing is graded.
  EXPECT_NE(html.find("id=\"window-note\""), std::string::npos);
  EXPECT_EQ(html.find("none or mild MR"), std::string::npos);
  remove_output(out);
}

// Peak systole is the metrics stage's: without its peak_systole_time the report picks no
// results.h5 step of its own and says why.
TEST(ReportStage, MrEtiologyFollowsTheSimulatedPathologyUnlessDeclared) {
  // One declaration: the solver's secondary_mr grades EROA as secondary MR; the case may
  // override it; without a solver folder (or a healthy valve) primary.
  fs::path out = fresh_dir("etiology");
  TreeOptions o{"metrics_mitral_missing.json", "", true, false};
  o.pathology = "secondary_mr";
  fs::path c = make_case_tree(out, o);
  for (const auto& [report, graded] : std::vector<std::pair<std::string, std::string>>{
           {R"({"pictures": false})", "secondary"},
           {R"({"pictures": false, "mitral_regurgitation": "primary"})", "primary"}}) {
    fs::path cf = write_case_file(c, report);
    fs::remove_all(c / "report");
    const int rc = run(kReport + " --case " + cf.string() + " --in " + (c / "metrics").string() +
                           " --in " + (c / "solver").string() + " --out " + (c / "report").string(),
                       out / "log.txt");
    ASSERT_EQ(rc, 0) << read_text(out / "log.txt");
    EXPECT_NE(read_text(c / "report" / "report.html").find("EROA graded as " + graded + " MR"),
              std::string::npos)
        << report;
  }
  remove_output(out);
}

TEST(ReportStage, NoPeakSystoleFromMetricsNoStepOfItsOwn) {
  fs::path out = fresh_dir("nopeak");
  fs::path c = make_case_tree(out, {"metrics_mitral_missing.json", "", true, false});
  fs::path cf = write_case_file(c, R"({"pictures": false})");
  int rc = run(kReport + " --case " + cf.string() + " --in " + (c / "metrics").string() + " --in " +
                   (c / "solver").string() + " --out " + (c / "report").string(),
               out / "log.txt");
  ASSERT_EQ(rc, 0) << read_text(out / "log.txt");
  std::string html = read_text(c / "report" / "report.html");
  EXPECT_NE(html.find("the metrics stage did not compute peak_systole_time"), std::string::npos);
  EXPECT_EQ(html.find("solver/results.h5 output step"), std::string::npos);
  remove_output(out);
}

TEST(ReportStage, ComparesScenariosSideBySide) {
  fs::path out = fresh_dir("compare");
  fs::path a = make_case_tree(out, {"metrics_aortic.json", "curves_aortic.csv", false, false});
  // A second scenario of the same patient: the mechanical valve, with a larger pressure drop.
  fs::path other = out / "other";
  fs::path b = make_case_tree(other, {"metrics_aortic.json", "curves_aortic.csv", false, false});
  json mj = vsph::read_json_file((b / "metrics" / "metrics.json").string());
  mj["case_id"] = "p01_mechanical";
  mj["metrics"][1]["value"] = 17.64;
  fs::path bm = other / "p01_mechanical";
  fs::rename(b, bm);
  std::ofstream(bm / "metrics" / "metrics.json") << mj.dump();
  fs::remove(bm / "metrics" / "manifest.json");
  {  // refresh the manifest's output hashes
    auto m = *vsph::Manifest::read(a / "metrics");
    m.outputs = vsph::hash_outputs(bm / "metrics");
    m.write(bm / "metrics");
  }
  fs::path cf =
      write_case_file(a, R"({"pictures": false, "compare": [{"path": "other/p01_mechanical"}]})");
  int rc = run(kReport + " --case " + cf.string() + " --in " + (a / "metrics").string() +
                   " --out " + (a / "report").string(),
               out / "log.txt");
  ASSERT_EQ(rc, 0) << read_text(out / "log.txt");
  std::string html = read_text(a / "report" / "report.html");
  EXPECT_NE(html.find("Scenario comparison"), std::string::npos);
  EXPECT_NE(html.find("<th>p01_mechanical</th>"), std::string::npos);
  EXPECT_NE(html.find("17.64"), std::string::npos);
  EXPECT_NE(html.find("p01_mechanical: orifice_area"), std::string::npos);  // overlaid curve
  EXPECT_NE(html.find("switched off by report.pictures = false"), std::string::npos);
  remove_output(out);
}

// A mechanical valve (its leaflet angles measured by the metrics stage): graded against the
// prosthetic aortic valve criteria (Zoghbi et al. 2009), with the per-leaflet timing, the
// backflow volumes and the aortic FSI paper's values beside this case's.
TEST(ReportStage, MechanicalValveGradedAsAProsthesis) {
  fs::path out = fresh_dir("mechanical");
  fs::path c = make_case_tree(out, {"metrics_aortic.json", "curves_aortic.csv", false, false});
  json mj = vsph::read_json_file((c / "metrics" / "metrics.json").string());
  auto set = [&](const std::string& name, const std::string& unit, const json& v) {
    for (json& m : mj["metrics"])
      if (m["name"] == name) return void(m["value"] = v);
    mj["metrics"].push_back({{"name", name},
                             {"group", "orifice"},
                             {"value", v},
                             {"unit", unit},
                             {"definition", "test value"},
                             {"time_s", nullptr},
                             {"status", "ok"}});
  };
  set("eoa_continuity", "cm^2", 2.7);
  set("pressure_drop_mean", "mmHg", 12.0);
  set("doppler_velocity_index", "1", 0.27);
  set("acceleration_time", "ms", 75.0);
  set("regurgitant_fraction", "%", 8.0);
  set("closing_volume", "mL", 2.5);
  set("leakage_volume", "mL", 3.1);
  set("forward_volume", "mL", 70.0);
  set("valve_opening_angle_max", "deg", json::array({85.0, 84.0}));
  set("leaflet_opening_time", "s", json::array({0.02, 0.025}));
  set("leaflet_fully_open_time", "s", json::array({0.06, 0.065}));
  set("leaflet_closing_time", "s", json::array({0.33, 0.34}));
  std::ofstream(c / "metrics" / "metrics.json") << mj.dump();
  {  // refresh the manifest's output hashes
    auto m = *vsph::Manifest::read(c / "metrics");
    m.outputs = vsph::hash_outputs(c / "metrics");
    m.write(c / "metrics");
  }
  const std::string html =
      report_html(out, c, write_case_file(c, R"({"pictures": false})"), {"metrics"});
  expect_findings_first(html);
  expect_clean(html, out);
  EXPECT_NE(html.find("Key results for the mechanical aortic valve and aorta"), std::string::npos);
  // EOA 2.7 cm^2 is normal for a prosthesis (> 1.2); a native valve's would be flagged.
  EXPECT_NE(html.find("<td>EOA 2.7 cm^2 (&gt;= 1.2 cm^2)</td><td><span>normal prosthetic "
                      "function</span>"),
            std::string::npos);
  EXPECT_NE(html.find("<td>DVI 0.27 (0.25-0.3)</td><td><span class=\"flagmark\">&#9873; "
                      "possible stenosis</span>"),
            std::string::npos);
  EXPECT_NE(html.find("<td>AT 75 ms (&lt; 80 ms)</td><td><span>normal prosthetic function"),
            std::string::npos);
  EXPECT_NE(html.find("<td>RF 8% (&lt; 30 %)</td><td><span>mild regurgitation</span>"),
            std::string::npos);
  EXPECT_NE(html.find("Zoghbi et al. 2009"), std::string::npos);
  EXPECT_NE(html.find("closing 2.5 mL; leakage 3.1 mL; forward 70 mL"), std::string::npos);
  EXPECT_NE(html.find("opens 1: 0.02 s, 2: 0.025 s; fully open 1: 0.06 s, 2: 0.065 s; closes 1: "
                      "0.33 s, 2: 0.34 s; largest angle 1: 85 deg, 2: 84 deg"),
            std::string::npos);
  // The paper's values beside ours: the mechanical valve's column is this case's.
  const size_t paper = html.find("id=\"paper-values\"");
  ASSERT_NE(paper, std::string::npos);
  EXPECT_NE(html.find("<tr data-paper=\"eoa_continuity\"><td>Effective orifice area</td><td>2.7 "
                      "cm^2 <span class=\"note\">(eoa_continuity)</span></td><td "
                      "class=\"same-valve\">2.7 cm^2</td><td>3.43 cm^2</td>",
                      paper),
            std::string::npos);
  EXPECT_NE(html.find("<td class=\"same-valve\">17.64 mmHg</td><td>9.27 mmHg</td>", paper),
            std::string::npos);
  // Native stenosis grades are not applied to the prosthesis.
  EXPECT_EQ(html.find("mild reduction"), std::string::npos);
  remove_output(out);
}

// An aorta without a valve, simulated for half its cycle: the top says so, nothing is graded
// (no stenosis grade without a valve, no grade without a whole cycle), no valve or leaflet
// section appears.
TEST(ReportStage, ShortWindowWithoutValveGradesNothing) {
  fs::path out = fresh_dir("short");
  TreeOptions o{"metrics_aortic.json", "curves_aortic.csv"};
  o.cycle_period = 0.8;  // the curves end at 0.4 s
  fs::path c = make_case_tree(out, o);
  const std::string html =
      report_html(out, c, write_case_file(c, R"({"pictures": false})"), {"metrics"});
  expect_findings_first(html);
  expect_clean(html, out);
  const size_t note =
      html.find("id=\"window-note\">Simulated window 0&ndash;0.4 s (50 % of the 0.8 s");
  EXPECT_NE(note, std::string::npos);
  EXPECT_LT(note, html.find("<table"));
  for (const char* grade : {"stenosis (", "normal (", "disturbed flow", "&#9873; "})
    EXPECT_EQ(html.find(grade), std::string::npos) << grade << " graded";
  EXPECT_NE(html.find("not graded: no valve in this case"), std::string::npos);
  EXPECT_NE(html.find("not graded: the simulated window is shorter than a cardiac cycle"),
            std::string::npos);
  expect_findings_complete(html, {{"pressure_drop", "Pressure drop"},
                                  {"outflow", "Outflow split"},
                                  {"osi_area", "Wall area at risk: high OSI"}});
  EXPECT_EQ(html.find("data-finding=\"eoa\""), std::string::npos);
  EXPECT_EQ(html.find("Leaflet stress"), std::string::npos);
  EXPECT_EQ(html.find("id=\"pictures\""), std::string::npos);
  remove_output(out);
}

// Messages holding a path (here results.h5 without a step at the metrics stage's peak systole)
// show it relative to the case folder; no absolute path of the machine is left.
TEST(ReportStage, AbsolutePathsAreWithheld) {
  fs::path out = fresh_dir("paths");
  fs::path mdir = fs::path(VALVESPH_SOURCE_DIR) / "tests/metrics/fixtures";
  fs::path c = make_case_tree(out, {(mdir / "metrics_example.json").string(),
                                    (mdir / "curves_example.csv").string(), true});
  const std::string html =
      report_html(out, c, write_case_file(c, R"({"pictures": false})"), {"metrics", "solver"});
  // The fixture's results.h5 has steps every 0.1 s; the metrics' peak systole is at 0.36 s.
  EXPECT_NE(html.find("(solver/results.h5: no output step at t = 0.36 s"), std::string::npos);
  expect_clean(html, out);
  for (const auto& e : fs::directory_iterator(c / "report" / "figures"))
    EXPECT_EQ(read_text(e.path()).find(out.string()), std::string::npos) << e.path();
  remove_output(out);
}

TEST(ReportStage, BadInputsFailWithOneLineAndNoOutput) {
  fs::path out = fresh_dir("bad");
  fs::path c = make_case_tree(out, {"metrics_aortic.json", "", false, false});
  fs::path cf = write_case_file(c, R"({"mitral_regurgitation": "tertiary"})");
  int rc = run(kReport + " --case " + cf.string() + " --in " + (c / "metrics").string() +
                   " --out " + (c / "report").string(),
               out / "log.txt");
  EXPECT_EQ(rc, 1);
  EXPECT_NE(read_text(out / "log.txt").find("mitral_regurgitation"), std::string::npos);
  EXPECT_FALSE(fs::exists(c / "report"));
  cf = write_case_file(c, R"({"compare": [{"path": "nowhere"}]})");
  rc = run(kReport + " --case " + cf.string() + " --in " + (c / "metrics").string() + " --out " +
               (c / "report").string(),
           out / "log.txt");
  EXPECT_EQ(rc, 1);
  EXPECT_NE(read_text(out / "log.txt").find("nowhere"), std::string::npos);
  EXPECT_FALSE(fs::exists(c / "report"));
  remove_output(out);
}

TEST(ReportCohort, CsvTablesParseBackToTheSameValues) {
  fs::path out = fresh_dir("cohort");
  fs::path a = make_case_tree(out, {"metrics_aortic.json", "curves_aortic.csv", false, false});
  fs::path m = make_case_tree(out, {"metrics_mitral_missing.json", "", false, false});
  // p03: its metrics stage failed; p04: only its solver ran.
  vsph::Manifest failed;
  failed.stage = "metrics", failed.tool_version = "x", failed.status = "failed";
  failed.config = json::object();
  fs::create_directories(out / "p03_unfinished" / "metrics");
  failed.write(out / "p03_unfinished" / "metrics");
  failed.stage = "solver", failed.status = "ok";
  fs::create_directories(out / "p04_solver_only" / "solver");
  failed.write(out / "p04_solver_only" / "solver");
  int rc = run(kReport + " --cohort " + out.string() + " --out " + (out / "cohort").string(),
               out / "log.txt");
  ASSERT_EQ(rc, 0) << read_text(out / "log.txt");
  using vsph::parse_csv;
  auto longt = parse_csv(read_text(out / "cohort" / "cohort_long.csv"), "long");
  auto wide = parse_csv(read_text(out / "cohort" / "cohort_wide.csv"), "wide");
  auto units = parse_csv(read_text(out / "cohort" / "cohort_units.csv"), "units");
  ASSERT_EQ(wide.size(), 3u);  // header + two cases with metrics
  std::map<std::string, size_t> col;
  for (size_t i = 0; i < wide[0].size(); ++i) col[wide[0][i]] = i;
  std::map<std::string, std::string> unit_of;
  for (size_t r = 1; r < units.size(); ++r) unit_of[units[r][0]] = units[r][2];
  size_t long_rows = 0;
  for (const fs::path& dir : {a, m}) {
    json mj = vsph::read_json_file((dir / "metrics" / "metrics.json").string());
    const auto& row = wide[1][0] == mj["case_id"] ? wide[1] : wide[2];
    ASSERT_EQ(row[0], mj["case_id"].get<std::string>());
    for (const auto& e : mj["metrics"]) {
      std::string name = e["name"];
      std::vector<std::pair<std::string, json>> cells;
      if (e["value"].is_array())
        for (size_t i = 0; i < e["value"].size(); ++i)
          cells.push_back({name + "[" + std::to_string(i) + "]", e["value"][i]});
      else
        cells.push_back({name, e["value"]});
      for (const auto& [key, v] : cells) {
        ASSERT_TRUE(col.count(key)) << key;
        EXPECT_EQ(unit_of[key], e["unit"].get<std::string>());
        const std::string& cellv = row[col[key]];
        if (v.is_null()) {
          EXPECT_EQ(cellv, "");
        } else {
          EXPECT_EQ(std::stod(cellv), v.get<double>()) << key;
        }
        // The long table holds the same value in its row.
        bool found = false;
        for (const auto& lr : longt) {
          if (lr[0] != row[0] || lr[2] != name) continue;
          if (e["value"].is_array() &&
              lr[3] != key.substr(name.size() + 1, key.size() - name.size() - 2))
            continue;
          found = true;
          EXPECT_EQ(lr[5], e["unit"].get<std::string>());
          EXPECT_EQ(lr[6], e["status"].get<std::string>());
          if (!v.is_null()) {
            EXPECT_EQ(std::stod(lr[4]), v.get<double>());
          }
        }
        EXPECT_TRUE(found) << key;
        ++long_rows;
      }
    }
  }
  EXPECT_EQ(longt.size(), long_rows + 1);
  std::string html = read_text(out / "cohort" / "cohort.html");
  EXPECT_NE(html.find("data-case=\"p01_native\""), std::string::npos);
  EXPECT_NE(html.find("data-case=\"p03_unfinished\""), std::string::npos);
  EXPECT_NE(html.find("the metrics stage did not finish"), std::string::npos);
  EXPECT_NE(html.find("data-case=\"p04_solver_only\""), std::string::npos);
  EXPECT_NE(html.find("no metrics stage folder"), std::string::npos);
  remove_output(out);
}

// cohort.html plots each finding per patient over the guideline's bands: a severe and a normal
// effective orifice area each sit in their band.
TEST(ReportCohort, FindingsPlottedPerPatientInTheirBands) {
  fs::path out = fresh_dir("cohort_plots");
  make_case_tree(out, {"metrics_aortic.json", "curves_aortic.csv"});
  json mj = vsph::read_json_file((fixtures_dir() / "metrics_aortic.json").string());
  mj["case_id"] = "p05_severe";
  for (auto& m : mj["metrics"])
    if (m["name"] == "eoa_continuity") m["value"] = 0.8;  // cm^2: severe stenosis (< 1.0)
  std::ofstream(out / "p05.json") << mj.dump(1);
  make_case_tree(out, {(out / "p05.json").string(), "curves_aortic.csv"});
  int rc = run(kReport + " --cohort " + out.string() + " --out " + (out / "cohort").string(),
               out / "log.txt");
  ASSERT_EQ(rc, 0) << read_text(out / "log.txt");
  const std::string html = read_text(out / "cohort" / "cohort.html");
  const size_t at = html.find("data-cohort-plot=\"eoa_continuity\"");
  ASSERT_NE(at, std::string::npos);
  const std::string svg = html.substr(at, html.find("</svg>", at) - at);
  std::vector<std::pair<double, double>> bands;  // y, height in order: severe, moderate, ...
  std::regex band(
      "class=\"band\" x=\"[^\"]*\" y=\"([^\"]*)\" width=\"[^\"]*\" height=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), band); it != std::sregex_iterator();
       ++it)
    bands.push_back({std::stod((*it)[1]), std::stod((*it)[2])});
  std::vector<double> dots;  // cy of the case dots (not the legend's), cases by folder name
  std::regex dot("<circle cx=\"[^\"]*\" cy=\"([^\"]*)\" r=\"4\"");
  const std::string data = svg.substr(0, svg.find("class=\"legend\""));
  for (auto it = std::sregex_iterator(data.begin(), data.end(), dot); it != std::sregex_iterator();
       ++it)
    dots.push_back(std::stod((*it)[1]));
  ASSERT_GE(bands.size(), 4u);
  ASSERT_EQ(dots.size(), 2u);
  auto inside = [&](double y, size_t b) {
    return y >= bands[b].first && y <= bands[b].first + bands[b].second;
  };
  EXPECT_TRUE(inside(dots[0], 3)) << "p01 (3.43 cm^2) not in the normal 3-4 band";
  EXPECT_TRUE(inside(dots[1], 0)) << "p05 (0.8 cm^2) not in the severe band";
  EXPECT_NE(html.find("data-cohort-plot=\"pressure_drop_mean\""), std::string::npos);
  remove_output(out);
}

TEST(ReportCohort, AnUnreadableManifestLeavesOnlyItsCaseWithoutMetrics) {
  fs::path out = fresh_dir("cohort_corrupt");
  make_case_tree(out, {"metrics_aortic.json", "curves_aortic.csv", false, false});
  fs::create_directories(out / "p09_corrupt" / "metrics");
  std::ofstream(out / "p09_corrupt" / "metrics" / "manifest.json") << "{";
  int rc = run(kReport + " --cohort " + out.string() + " --out " + (out / "cohort").string(),
               out / "log.txt");
  ASSERT_EQ(rc, 0) << read_text(out / "log.txt");
  auto wide = vsph::parse_csv(read_text(out / "cohort" / "cohort_wide.csv"), "wide");
  ASSERT_EQ(wide.size(), 2u);  // header + the readable case
  std::string html = read_text(out / "cohort" / "cohort.html");
  EXPECT_NE(html.find("data-case=\"p09_corrupt\""), std::string::npos);
  EXPECT_NE(html.find((out / "p09_corrupt" / "metrics" / "manifest.json").string()),
            std::string::npos);
  remove_output(out);
}
