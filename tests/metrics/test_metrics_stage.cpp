// valvesph-metrics on synthetic results with closed-form answers, and on bad inputs: the
// missing metric is listed as not_computed with its reason, the others are still computed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>

#include "synthetic_results.hpp"
#include "valvesph/core/centreline.hpp"
#include "valvesph/core/config.hpp"
#include "valvesph/core/csv.hpp"
#include "valvesph/core/results.hpp"
#include "valvesph/core/units.hpp"
#include "valvesph/metrics/metrics_stage.hpp"
#include "valvesph/reports/metrics_data.hpp"
#include "valvesph/reports/reference_ranges.hpp"

using vsph::json;
namespace fs = std::filesystem;

namespace {

int run_metrics_stage(const fs::path& case_file, const fs::path& in, const fs::path& out,
                      const fs::path& in2 = {}) {
  std::vector<std::string> args{
      "valvesph-metrics", "--case", case_file.string(), "--in", in.string(), "--out", out.string(),
      "--log-level",      "error"};
  if (!in2.empty()) args.insert(args.begin() + 5, {"--in", in2.string()});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  return vsph::run_stage(static_cast<int>(argv.size()), argv.data(),
                         vsph::metrics::metrics_stage_spec());
}

struct Sheet {
  json j;
  fs::path dir;  // the metrics output folder
  const json& get(const std::string& name) const {
    for (const json& m : j["metrics"])
      if (m["name"] == name) return m;
    static json none;
    ADD_FAILURE() << "metric " << name << " missing";
    return none;
  }
  double value(const std::string& name) const {
    const json& m = get(name);
    EXPECT_EQ(m.value("status", ""), "ok") << name << ": " << m.dump();
    return m["value"].is_number() ? m["value"].get<double>() : std::nan("");
  }
  bool has(const std::string& name) const {
    for (const json& m : j["metrics"])
      if (m["name"] == name) return true;
    return false;
  }
  std::string reason(const std::string& name) const {
    const json& m = get(name);
    EXPECT_EQ(m.value("status", ""), "not_computed") << name;
    return m.value("reason", "");
  }
};

Sheet run_case(const std::string& name, const std::string& case_json, const fs::path& solver,
               int expect_rc = 0, const fs::path& segmentation = {}) {
  fs::path d = synth::fresh_dir(name);
  std::ofstream(d / "case.json") << case_json;
  int rc = run_metrics_stage(d / "case.json", solver, d / "metrics", segmentation);
  EXPECT_EQ(rc, expect_rc);
  Sheet s;
  s.dir = d / "metrics";
  if (rc == 0)
    s.j = vsph::read_json_file((d / "metrics" / "metrics.json").string());
  else
    EXPECT_FALSE(fs::exists(d / "metrics" / "metrics.json"));
  return s;
}

const char* kAorticCase = R"({"id": "synth_aortic", "scenario": "aortic_fsi", "metrics": {
  %EXTRA%
  "planes": [
    {"name": "lvot", "role": "upstream", "centre": [0, 0, 4], "normal": [0, 0, 1], "radius": 4.4},
    {"name": "sinus", "role": "downstream", "centre": [0, 0, 12], "normal": [0, 0, 1], "radius": 4.4},
    {"name": "vc", "role": "vena_contracta", "centre": [0, 0, 8], "normal": [0, 0, 1], "radius": 4.4}
    %PLANE%]}})";

std::string aortic_case(const std::string& extra = "", const std::string& plane = "") {
  std::string c = kAorticCase;
  c.replace(c.find("%EXTRA%"), 7, extra);
  c.replace(c.find("%PLANE%"), 7, plane);
  return c;
}

}  // namespace

TEST(MetricsStage, MitralSyntheticCycle) {
  fs::path solver = synth::fresh_dir("mitral_solver");
  synth::Mitral m;
  synth::write_mitral(solver, m);
  Sheet s = run_case("mitral", R"({"id": "synth_mitral", "scenario": "mitral_structural",
    "metrics": {"closed_area_fraction": 0.15}})",
                     solver);
  EXPECT_NEAR(s.value("peak_systole_time"), 0.4, 1e-12);
  EXPECT_NEAR(s.value("peak_transvalvular_pressure"), 120.0, 1e-9);
  // Uniaxial sigma_xx = 20 r kPa per region r (P1 = 4 ... P3 = 6): principal = von Mises.
  EXPECT_NEAR(s.value("max_principal_stress_mean_A2"), 40.0, 1e-9);
  EXPECT_NEAR(s.value("von_mises_stress_p95_P1"), 80.0, 1e-9);
  EXPECT_NEAR(s.value("max_principal_stress_max_all"), 120.0, 1e-9);
  EXPECT_EQ(s.get("max_principal_stress_max_location").value("region", ""), "P3");
  EXPECT_LT(s.value("cauchy_stress_check"), 1e-12);
  // Contact on |x| <= 5 mm in the two rows nearest the gap: 21 x 2 anterior particles of s^2.
  EXPECT_NEAR(s.value("coaptation_area"), 42 * 0.25, 1e-9);
  EXPECT_NEAR(s.value("coaptation_height"), 0.5, 1e-9);  // flat contact: one particle size
  EXPECT_NEAR(s.value("max_contact_pressure"), 80.0, 1e-9);
  // The contact-area curve: 10.5 mm^2 while closed (0.24 .. 0.56 s), 0 while open.
  std::ifstream curves(s.dir / "curves.csv");
  std::string header, row;
  std::getline(curves, header);
  ASSERT_NE(header.find("contact_area [mm^2]"), std::string::npos);
  std::vector<std::string> cols;
  for (size_t p = 0, q; p <= header.size(); p = q + 1) {
    q = header.find(',', p);
    if (q == std::string::npos) q = header.size();
    cols.push_back(header.substr(p, q - p));
  }
  size_t c = std::find(cols.begin(), cols.end(), "contact_area [mm^2]") - cols.begin();
  std::vector<double> area;
  while (std::getline(curves, row)) {
    std::vector<std::string> cells;
    for (size_t p = 0, q; p <= row.size(); p = q + 1) {
      q = row.find(',', p);
      if (q == std::string::npos) q = row.size();
      cells.push_back(row.substr(p, q - p));
    }
    area.push_back(std::stod(cells.at(c)));
  }
  ASSERT_EQ(area.size(), 11u);
  EXPECT_NEAR(area[2], 0.0, 1e-12);  // t = 0.16 s, open
  EXPECT_NEAR(area[5], 10.5, 1e-9);  // t = 0.40 s, closed
  EXPECT_NEAR(area[8], 0.0, 1e-12);  // t = 0.64 s, open
  // Free edges y = +-1 mm from x = -11.5 to 11.5 mm; coapted within 1 mm of contact
  // (|x| <= 6 mm) plus half of each end segment: 12.5 mm; the rest 10.5 mm.
  EXPECT_NEAR(s.value("coaptation_length"), 12.5, 1e-9);
  EXPECT_NEAR(s.value("non_coaptation_length"), 10.5, 1e-9);
  EXPECT_NEAR(s.value("non_coaptation_length_anterior"), 10.5, 1e-9);
  EXPECT_NEAR(s.value("max_gap"), 1.5, 1e-9);  // edges 2 mm apart, less the 0.5 mm spacing
  // Regurgitant orifice: the 2 mm strip less the footprints' mean half-width (0.32 mm) each
  // side, over the 24 mm chord: ~32 mm^2; 10 % for the raster and the annulus slivers.
  EXPECT_NEAR(s.value("regurgitant_orifice_area"), 24.0 * (2.0 - 2 * 0.321), 3.3);
  // Prolapse: P2 (|x| <= 4 mm, y <= -2 mm) lifted 1.5 mm into the atrium.
  EXPECT_NEAR(s.value("prolapse_height_P2"), 1.5, 1e-9);
  EXPECT_NEAR(s.value("prolapse_height_A2"), 0.0, 1e-12);
  double area_p2 = 0;  // mm^2 of P2 inside the annulus: int_{-4}^{4} (sqrt(12^2 - x^2) - 2) dx
  for (int i = 0; i < 8000; ++i) {
    double x = -4 + (i + 0.5) * 1e-3;
    area_p2 += (std::sqrt(144 - x * x) - 2 + 0.32) * 1e-3;  // footprint edge at y = -2 + 0.32
  }
  EXPECT_NEAR(s.value("prolapse_volume_P2"), 1.5 * area_p2, 0.1 * 1.5 * area_p2);
  // Timing: open area ~ pi (12 - 0.36)^2 mm^2, closed ~ the orifice strip; closing between
  // the saved times 0.16 and 0.24 s, reopening between 0.56 and 0.64 s (fraction of 0.8 s).
  double close = s.value("valve_closing_time"), open = s.value("valve_opening_time");
  EXPECT_GT(close, 0.2);
  EXPECT_LT(close, 0.3);
  EXPECT_GT(open, 0.7);
  EXPECT_LT(open, 0.8);
  double Ao = M_PI * 11.64 * 11.64, Ac = 32.6;
  EXPECT_NEAR(close, (0.16 + 0.08 * (Ao - 0.15 * Ao) / (Ao - Ac)) / 0.8, 0.01);
  EXPECT_NEAR(open, (0.56 + 0.08 * (0.15 * Ao - Ac) / (Ao - Ac)) / 0.8, 0.01);
}

// Leaflet separation: the closed free edges y = +-1 mm are 2 mm apart, 47 particles each
// (x = -11.5 .. 11.5 mm). With a declared contact distance of 2.4 mm (search 4.8 mm) and every
// particle closer than it counted inside, the 94 free-edge particles are inside while closed.
TEST(MetricsStage, TheCycleIsTheSolversUnlessDeclared) {
  // One declaration: without metrics.cycle_period the stage takes the solver's
  // solver.time.cycle_period from its manifest; a declared value overrides it.
  fs::path solver = synth::fresh_dir("mitral_cycle_solver");
  synth::write_mitral(solver);
  synth::write_solver_manifest(solver, "solver",
                               {{"solver", {{"time", {{"cycle_period", 0.64}}}}}});
  const std::string head = R"({"id": "synth_mitral", "scenario": "mitral_structural", "metrics": )";
  Sheet own = run_case("mitral_cycle_own", head + R"({"closed_area_fraction": 0.15}})", solver);
  Sheet declared =
      run_case("mitral_cycle_declared",
               head + R"({"closed_area_fraction": 0.15, "cycle_period": 0.8}})", solver);
  const json a = vsph::read_json_file((own.dir / "manifest.json").string())["summary"]["cycle"];
  const json b =
      vsph::read_json_file((declared.dir / "manifest.json").string())["summary"]["cycle"];
  EXPECT_DOUBLE_EQ(a["period_s"].get<double>(), 0.64);
  EXPECT_EQ(a["period_source"], "solver/time/cycle_period");
  EXPECT_DOUBLE_EQ(b["period_s"].get<double>(), 0.8);
  EXPECT_EQ(b["period_source"], "metrics.cycle_period");
  // Closing time is a fraction of the cycle: the same instant over 0.64 s and over 0.8 s.
  EXPECT_NEAR(own.value("valve_closing_time") * 0.64, declared.value("valve_closing_time") * 0.8,
              1e-9);
}

TEST(MetricsStage, ProlapseIsMeasuredBeyondTheSaddleShapedAnnulus) {
  // A saddle annulus whose high points lie 2 mm atrial of its plane, the closed leaflets on
  // the saddle, P2 lifted 1.5 mm beyond it: only P2 prolapses, by 1.5 mm (beyond the plane
  // the annulus row itself would read 2 mm everywhere near the saddle's high points).
  fs::path solver = synth::fresh_dir("mitral_saddle_solver");
  synth::Mitral m;
  m.saddle = 2e-3;
  synth::write_mitral(solver, m);
  Sheet s = run_case("mitral_saddle", R"({"id": "synth_mitral", "scenario": "mitral_structural",
    "metrics": {"closed_area_fraction": 0.15}})",
                     solver);
  // Linear interpolation between ring particles ~0.5 mm apart on the 2 mm cos(2 phi): 0.01 mm.
  EXPECT_NEAR(s.value("prolapse_height_P2"), 1.5, 0.02);
  for (const char* r : {"A1", "A2", "A3", "P1", "P3"})
    EXPECT_LT(s.value(std::string("prolapse_height_") + r), 0.02) << r;
}

TEST(MetricsStage, MitralLeafletSeparation) {
  fs::path solver = synth::fresh_dir("mitral_separation_solver");
  synth::write_mitral(solver);
  Sheet s = run_case("mitral_separation", R"({"id": "synth_mitral", "scenario":
    "mitral_structural", "metrics": {"contact_distance": 2.4, "penetration_fraction": 1.0}})",
                     solver);
  EXPECT_NEAR(s.value("leaflet_separation_min"), 2.0, 1e-9);
  const json& inside = s.get("leaflet_penetration_particles_max");
  EXPECT_EQ(inside.value("value", -1), 94);
  EXPECT_GT(inside.value("time_s", 0.0), 0.2);  // a closed step
  EXPECT_LT(inside.value("time_s", 1.0), 0.6);
  // the disc maps onto the open cylinder without folding: no non-neighbour comes closer
  // than it was in the reference, so nothing closer than the 1.5 mm (3 spacings) exclusion
  EXPECT_GE(s.value("self_separation_min"), 1.5 - 1e-9);
  EXPECT_NE(s.reason("chord_separation_min").find("chordae"), std::string::npos);
}

TEST(MetricsStage, AorticSyntheticCycle) {
  fs::path solver = synth::fresh_dir("aortic_solver");
  synth::Aortic a;
  synth::write_aortic(solver, a);
  Sheet s = run_case("aortic", aortic_case(), solver);
  EXPECT_NEAR(s.value("peak_systole_time"), 0.1, 1e-12);
  // Poiseuille flow Qp = 20 mL/s; the 8-spacing lattice disc holds ~2 % less (tolerance 3 %).
  EXPECT_NEAR(s.value("flow_rate_peak_lvot"), 20.0, 0.6);
  EXPECT_NEAR(s.value("flow_rate_peak_inlet"), 20.0, 0.6);
  EXPECT_NEAR(s.value("flow_rate_peak_outlet"), 20.0, 0.6);
  // Stroke volume: int Q dt = Qp * 0.15 s = 3 mL (triangle; trapezoid exact on its knots).
  EXPECT_NEAR(s.value("flow_volume_inlet"), 3.0, 0.09);
  // Pressure drop between z = 4 and 12 mm: Gp * 8 mm = 160 Pa, exact (linear pressure).
  const double dp_peak = 2.0e4 * 8e-3 / vsph::units::kMmHg;
  EXPECT_NEAR(s.value("pressure_drop_peak"), dp_peak, 1e-9);
  // Forward flow from Q = 5 % Qp rising (t = 0.005 s) to falling (0.29 s): mean of the
  // triangle there = 0.149625 / 0.285 = 0.525.
  const double mean_f = 0.149625 / 0.285;
  EXPECT_NEAR(s.value("pressure_drop_mean"), dp_peak * mean_f, 1e-9);
  // Plug jet of radius 2 mm carrying Qp: v = Qp / (pi Rj^2) = 1.5915 m/s; EOA = pi Rj^2.
  const double vj = 20e-6 / (M_PI * 4e-6);
  EXPECT_NEAR(s.value("peak_jet_velocity"), vj, 1e-9);
  EXPECT_NEAR(s.value("bernoulli_pressure_drop"), 4 * vj * vj, 1e-9);
  // The lattice jet (49 particles of s^2 = 12.25 mm^2 vs 12.57) is 2.5 % below pi Rj^2.
  EXPECT_NEAR(s.value("eoa_continuity"), M_PI * 0.04, 0.03 * M_PI * 0.04);
  // Gorlin: Q_mean [mL/s] / (44.3 sqrt(dp_mean [mmHg])), with the lattice jet's Q.
  const double q_mean = 20.0 * 12.25 / (M_PI * 4.0) * mean_f;
  EXPECT_NEAR(s.value("eoa_gorlin"), q_mean / (44.3 * std::sqrt(dp_peak * mean_f)), 0.005);
  // WSS by hand over the cycle T = 0.8 s of the triangle f (0 -> 1 at 0.1 s -> 0 at 0.3 s):
  // int f = 0.15 s; f >= 1/2 on [0.05, 0.2] s, a triangle of base 0.15 and height 1/2 above
  // 1/2: int (f - 1/2)+ = 0.0375 s, int (f - 1/2) = 0.15 - 0.4 = -0.25 s, so
  // int |f - 1/2| = 0.25 + 2 x 0.0375 = 0.325 s. Ascending 2 f: TAWSS = 2 x 0.15 / 0.8 =
  // 0.375 Pa, OSI 0, ECAP 0. Arch 4 (f - 1/2): TAWSS = 4 x 0.325 / 0.8 = 1.625 Pa,
  // OSI = (1 - 0.25 / 0.325) / 2 = 3/26, ECAP = OSI / TAWSS (Di Achille et al. 2014) =
  // (3/26) / 1.625 = 0.0710 1/Pa. Equal areas: the means are halves of the sums (a ratio of
  // the means, 0.0577 / 1.0, would fail).
  const double osi_arch = 3.0 / 26.0, ecap_arch = osi_arch / 1.625;
  EXPECT_NEAR(s.value("tawss_mean"), 0.5 * (0.375 + 1.625), 1e-9);
  EXPECT_NEAR(s.value("osi_mean"), 0.5 * osi_arch, 1e-9);
  EXPECT_NEAR(s.value("ecap_mean"), 0.5 * (0.0 + ecap_arch), 1e-9);
  EXPECT_NEAR(ecap_arch, 0.0710059, 1e-7);  // the closed form's value, for the reader
  EXPECT_NEAR(s.value("pswss_max"), 2.0, 1e-9);
  // DVI: the Poiseuille centre velocity upstream 2 Qp / (pi R^2) over the jet's Qp / (pi Rj^2)
  // = 2 Rj^2 / R^2 = 0.5. Acceleration time: forward flow from 0.005 s to the jet's peak at
  // 0.1 s = 95 ms, of the 0.285 s forward-flow period.
  EXPECT_NEAR(s.value("doppler_velocity_index"), 0.5, 1e-9);
  EXPECT_NEAR(s.value("acceleration_time"), 95.0, 1e-9);
  EXPECT_NEAR(s.value("acceleration_time_ratio"), 0.095 / 0.285, 1e-9);
  // No valve plane (no valve body, none declared): no regurgitant volumes, said why.
  EXPECT_NE(s.reason("regurgitant_fraction").find("no valve plane"), std::string::npos);
  EXPECT_FALSE(s.has("leaflet_opening_time"));
  EXPECT_NEAR(s.value("area_fraction_low_tawss_ascending"), 100.0, 1e-9);
  EXPECT_NEAR(s.value("area_fraction_low_tawss_arch"), 0.0, 1e-9);
  EXPECT_NEAR(s.value("area_fraction_low_tawss_all"), 50.0, 1e-9);
  EXPECT_NEAR(s.value("area_fraction_high_tawss_all"), 0.0, 1e-9);
  // A plane inside the inlet buffer zone samples the buffer particles with the fluid.
  fs::path buffered = synth::fresh_dir("aortic_buffer_solver");
  a.buffer_depth = 2.5e-3;
  synth::write_aortic(buffered, a);
  Sheet sb = run_case("aortic_buffer", aortic_case("", R"(, {"name": "root", "centre": [0, 0, 1],
      "normal": [0, 0, 1], "radius": 4.4})"),
                      buffered);
  EXPECT_NEAR(sb.value("flow_rate_peak_root"), s.value("flow_rate_peak_lvot"), 1e-9);
  // One outlet: no outflow split.
  EXPECT_FALSE(s.has("outflow_share_outlet"));
  // A second outlet disc of radius R/2 on the same plane (sampled to 1.1 x its radius) takes
  // the Poiseuille flow inside r = 0.55 R: 1 - (1 - 0.55^2)^2 = 0.5135 of the tube's.
  fs::path two = synth::fresh_dir("aortic_two_outlets_solver");
  a.buffer_depth = 0;
  a.second_outlet_radius = 0.5 * a.R;
  synth::write_aortic(two, a);
  Sheet s2 = run_case("aortic_two_outlets", aortic_case(), two);
  const double va = s2.value("flow_volume_outlet"), vb = s2.value("flow_volume_outlet_b");
  EXPECT_NEAR(vb / va, 0.5135, 0.05 * 0.5135);  // lattice disc sampling, as above (3-5 %)
  EXPECT_NEAR(s2.value("outflow_share_outlet"), 100.0 * va / (va + vb), 1e-9);
  EXPECT_NEAR(s2.value("outflow_share_outlet_b"), 100.0 * vb / (va + vb), 1e-9);
  // No valve body in these results: the geometric orifice area is listed, not computed.
  EXPECT_NE(s.reason("geometric_orifice_area").find("no leaflets or mechanical_valve"),
            std::string::npos);
}

// No metrics.planes: lvot, vena_contracta and ascending are placed on the inlet opening's
// axis (the synthetic tube's inlet at z = 0, outward normal -z, radius 4 mm) at the declared
// distances, and give exactly the metrics of the same planes declared by hand; the manifest
// says where they came from. Distances out of order are a case error.
TEST(MetricsStage, AorticPlanesPlacedFromTheInlet) {
  fs::path solver = synth::fresh_dir("aortic_auto_solver");
  synth::write_aortic(solver);
  const std::string dist =
      R"("lvot_distance_mm": 4, "vena_contracta_distance_mm": 8, "ascending_distance_mm": 12)";
  Sheet a = run_case("aortic_auto",
                     R"({"id": "a", "scenario": "aortic_fsi", "metrics": {)" + dist + "}}", solver);
  Sheet e = run_case("aortic_explicit", R"({"id": "e", "scenario": "aortic_fsi", "metrics": {
    "planes": [
    {"name": "lvot", "role": "upstream", "centre": [0, 0, 4], "normal": [0, 0, 1], "radius": 4.4},
    {"name": "vena_contracta", "role": "vena_contracta", "centre": [0, 0, 8], "normal": [0, 0, 1],
     "radius": 4.4},
    {"name": "ascending", "role": "downstream", "centre": [0, 0, 12], "normal": [0, 0, 1],
     "radius": 4.4}]}})",
                     solver);
  for (const char* k : {"flow_rate_peak_lvot", "flow_rate_peak_vena_contracta",
                        "flow_rate_peak_ascending", "pressure_drop_peak", "pressure_drop_mean",
                        "peak_jet_velocity", "eoa_continuity", "eoa_gorlin"})
    EXPECT_NEAR(a.value(k), e.value(k), 1e-9 * std::max(1.0, std::abs(e.value(k)))) << k;
  EXPECT_NEAR(a.value("pressure_drop_peak"), 2.0e4 * 8e-3 / vsph::units::kMmHg, 1e-9);
  const json m = vsph::read_json_file((a.dir / "manifest.json").string());
  const json& planes = m["summary"]["planes"];
  EXPECT_NE(planes["source"].get<std::string>().find("opening inlet"), std::string::npos);
  ASSERT_EQ(planes["planes"].size(), 3u);
  EXPECT_NEAR(planes["planes"][1]["centre_mm"][2].get<double>(), 8.0, 1e-9);
  EXPECT_NEAR(planes["planes"][1]["radius_mm"].get<double>(), 4.4, 1e-9);
  EXPECT_EQ(vsph::read_json_file((e.dir / "manifest.json").string())["summary"]["planes"]["source"],
            "metrics.planes");
  // Results without openings, the segmentation stage's folder beside them: its landmarks'
  // inlet (mm, outward normal, diameter) places the same planes.
  fs::path bare = synth::fresh_dir("aortic_bare_solver"), seg = synth::fresh_dir("aortic_seg");
  synth::Aortic no_openings;
  no_openings.openings_in_results = false;
  synth::write_aortic(bare, no_openings);
  std::ofstream(seg / "landmarks.json") << R"({"units": "mm", "frame": "LPS", "openings": [
      {"name": "inlet", "kind": "inlet", "centre": [0, 0, 0], "normal": [0, 0, -1],
       "diameter_mm": 8}]})";
  synth::write_solver_manifest(seg, "segmentation");
  Sheet l = run_case("aortic_auto_landmarks", R"({"id": "l", "scenario": "aortic_fsi",
      "metrics": {)" + dist + "}}",
                     bare, 0, seg);
  EXPECT_NEAR(l.value("pressure_drop_peak"), e.value("pressure_drop_peak"), 1e-9);
  EXPECT_NEAR(l.value("eoa_continuity"), e.value("eoa_continuity"), 1e-12);
  EXPECT_NEAR(l.value("flow_rate_peak_lvot"), e.value("flow_rate_peak_lvot"), 1e-9);
  run_case("aortic_auto_order",
           R"({"id": "o", "scenario": "aortic_fsi", "metrics": {"lvot_distance_mm": 10,
               "vena_contracta_distance_mm": 8}})",
           solver, 1);
}

// The segmentation folder holds a centreline (centreline.csv, as the segmentation writes it):
// the auto planes sit at the declared arc lengths along it, not on the inlet's axis. Along
// the synthetic tube's axis (section radius 4 mm) they give exactly the metrics of the planes
// declared by hand; on a centreline bending 45 degrees at s = 6 mm the vena contracta plane
// (s = 8) lies 2 mm along the bent leg, its normal between the two rows' tangents. Declared
// planes still override; a distance past the centreline's end or a broken file stops the
// stage without output.
TEST(MetricsStage, AorticPlanesPlacedAlongTheCentreline) {
  fs::path solver = synth::fresh_dir("aortic_cl_solver");
  synth::Aortic no_openings;
  no_openings.openings_in_results = false;
  synth::write_aortic(solver, no_openings);
  auto seg_folder = [](const std::string& name, const std::vector<vsph::CentrelineRow>& rows,
                       const std::string& text = "") {
    fs::path seg = synth::fresh_dir(name);
    std::ofstream(seg / "landmarks.json") << R"({"units": "mm", "frame": "LPS", "openings": [
      {"name": "inlet", "kind": "inlet", "centre": [0, 0, 0], "normal": [0, 0, -1],
       "diameter_mm": 6}], "centreline": {"file": "centreline.csv", "from": "inlet",
       "to": "outlet", "length_mm": 1, "voxel_mm": 1}})";
    std::ofstream(seg / "centreline.csv") << (text.empty() ? vsph::centreline_csv(rows) : text);
    synth::write_solver_manifest(seg, "segmentation");
    return seg;
  };
  auto row = [](double s, Eigen::Vector3d p, Eigen::Vector3d t) {
    return vsph::CentrelineRow{s, p, t.normalized(), 3.5, 40.0, 4.0};
  };
  const std::string dist =
      R"({"id": "c", "scenario": "aortic_fsi", "metrics": {"lvot_distance_mm": 4,
          "vena_contracta_distance_mm": 8, "ascending_distance_mm": 12}})";
  fs::path straight = seg_folder(
      "aortic_cl_straight",
      {row(0, {0, 0, 0}, {0, 0, 1}), row(6, {0, 0, 6}, {0, 0, 1}), row(16, {0, 0, 16}, {0, 0, 1})});
  Sheet a = run_case("aortic_cl_auto", dist, solver, 0, straight);
  Sheet e = run_case("aortic_cl_explicit", aortic_case(), solver, 0, straight);
  for (const char* k : {"pressure_drop_peak", "eoa_continuity", "peak_jet_velocity"})
    EXPECT_NEAR(a.value(k), e.value(k), 1e-9 * std::max(1.0, std::abs(e.value(k)))) << k;
  json planes = vsph::read_json_file((a.dir / "manifest.json").string())["summary"]["planes"];
  EXPECT_NE(planes["source"].get<std::string>().find("centreline"), std::string::npos);
  EXPECT_NEAR(planes["planes"][2]["centre_mm"][2].get<double>(), 12.0, 1e-9);
  EXPECT_NEAR(planes["planes"][2]["radius_mm"].get<double>(), 4.4, 1e-9);
  EXPECT_EQ(vsph::read_json_file((e.dir / "manifest.json").string())["summary"]["planes"]["source"],
            "metrics.planes");

  const double leg = std::sqrt(72.0);
  fs::path bent =
      seg_folder("aortic_cl_bent", {row(0, {0, 0, 0}, {0, 0, 1}), row(6, {0, 0, 6}, {0, 0, 1}),
                                    row(6 + leg, {6, 0, 12}, {1, 0, 1})});
  Sheet b = run_case("aortic_cl_bent_auto", dist, solver, 0, bent);
  planes = vsph::read_json_file((b.dir / "manifest.json").string())["summary"]["planes"];
  const json& vc = planes["planes"][1];
  EXPECT_EQ(vc["name"], "vena_contracta");
  const double u = 2 / leg;  // 2 mm along the bent leg
  EXPECT_NEAR(vc["centre_mm"][0].get<double>(), 6 * u, 1e-6);
  EXPECT_NEAR(vc["centre_mm"][2].get<double>(), 6 + 6 * u, 1e-6);
  const Eigen::Vector3d t = (Eigen::Vector3d(0, 0, 1) +
                             u * (Eigen::Vector3d(1, 0, 1).normalized() - Eigen::Vector3d(0, 0, 1)))
                                .normalized();
  EXPECT_NEAR(vc["normal"][0].get<double>(), t.x(), 1e-6);
  EXPECT_NEAR(vc["normal"][2].get<double>(), t.z(), 1e-6);
  EXPECT_NEAR(planes["planes"][0]["centre_mm"][2].get<double>(), 4.0, 1e-6);

  run_case("aortic_cl_too_short",
           R"({"id": "s", "scenario": "aortic_fsi", "metrics": {"ascending_distance_mm": 40}})",
           solver, 1, bent);
  run_case(
      "aortic_cl_broken", dist, solver, 1,
      seg_folder("aortic_cl_broken_seg", {},
                 vsph::centreline_csv({row(0, {0, 0, 0}, {0, 0, 1})}) + "1,0,0,x,0,0,1,3,4,5\n"));
}

TEST(MetricsStage, PlaneNameWithCommaAndQuoteRoundTripsThroughCurvesCsv) {
  fs::path solver = synth::fresh_dir("aortic_quoted_solver");
  synth::write_aortic(solver);
  // The plane's name holds a comma and a quote: curves.csv must quote its column header.
  Sheet s = run_case("aortic_quoted", aortic_case("", R"(, {"name": "a,\"b\"", "centre": [0, 0, 6],
      "normal": [0, 0, 1], "radius": 4.4})"),
                     solver);
  const vsph::reports::Curves c = vsph::reports::read_curves_file(s.dir / "curves.csv");
  bool found = false;
  for (const auto& series : c.series) {
    EXPECT_EQ(series.values.size(), c.time_s.size()) << series.name;
    if (series.name == "flow_a,\"b\"") {
      found = true;
      EXPECT_EQ(series.unit, "mL/s");
    }
  }
  EXPECT_TRUE(found) << "no column flow_a,\"b\" in curves.csv";
  EXPECT_NEAR(s.value("flow_rate_peak_a,\"b\""), s.value("flow_rate_peak_lvot"), 0.6);
}

TEST(MetricsStage, MechanicalValveOrificeAndAngle) {
  fs::path solver = synth::fresh_dir("mechanical_solver");
  synth::Aortic a;
  a.mechanical = true;
  a.backflow = 0.1;
  synth::write_aortic(solver, a);
  Sheet s = run_case("mechanical", aortic_case(), solver);
  // Both leaflets reach the 85 deg stop.
  const json& ang = s.get("valve_opening_angle_max");
  ASSERT_TRUE(ang["value"].is_array());
  EXPECT_NEAR(ang["value"][0].get<double>(), 85.0, 1e-9);
  EXPECT_NEAR(ang["value"][1].get<double>(), 85.0, 1e-9);
  // Open above 30 + 5 % of 55 = 32.75 deg, fully open above 82.25 deg: the 0.05 s ramp crosses
  // them at 0.0025 and 0.0475 s; closing ramps from 0.3 s to 0.4 s (leaflet 1) and 0.5 s
  // (leaflet 2) fall below 32.75 deg at 0.395 and 0.49 s.
  auto list = [&](const std::string& n, size_t i) { return s.get(n)["value"][i].get<double>(); };
  for (size_t i : {0u, 1u}) {
    EXPECT_NEAR(list("leaflet_opening_time", i), 0.0025, 1e-12);
    EXPECT_NEAR(list("leaflet_fully_open_time", i), 0.0475, 1e-12);
  }
  EXPECT_NEAR(list("leaflet_closing_time", 0), 0.395, 1e-12);
  EXPECT_NEAR(list("leaflet_closing_time", 1), 0.49, 1e-12);
  // Valve-plane flow c Q(t) (c: the lattice disc's sampling factor, ~1): forward c Qp 0.15 s;
  // backflow 0.1 c Qp from 0.3 s (ramp to 0.35 s): 0.1 c Qp x 0.475 s in all, of which from
  // the peak flow (0.1 s) to the closure of the last leaflet (0.49 s) 0.1 c Qp x 0.165 s
  // (closing) and after it 0.1 c Qp x 0.31 s (leakage).
  const double fwd = s.value("forward_volume"), c = fwd / 3.0;
  EXPECT_NEAR(c, 1.0, 0.03);
  EXPECT_NEAR(s.value("regurgitant_volume"), fwd * 0.1 * 0.475 / 0.15, 1e-9);
  EXPECT_NEAR(s.value("closing_volume"), fwd * 0.1 * 0.165 / 0.15, 1e-9);
  EXPECT_NEAR(s.value("leakage_volume"), fwd * 0.1 * 0.31 / 0.15, 1e-9);
  EXPECT_NEAR(s.value("regurgitant_fraction"), 100 * 0.1 * 0.475 / 0.15, 1e-9);
  const json& cw = s.get("closing_volume")["window_s"];
  EXPECT_NEAR(cw[0].get<double>(), 0.1, 1e-12);
  EXPECT_NEAR(cw[1].get<double>(), 0.49, 1e-12);
  // The valve plane's flow is a curve (mL/s) beside the openings'.
  EXPECT_NEAR(s.value("flow_rate_peak_valve"), 20.0 * c, 1e-9);
  // A cycle ending at 0.45 s, before leaflet 2 closes (0.49 s): its closing time and the
  // closing / leakage split are not computed, naming the leaflet; the rest still is.
  Sheet e = run_case("mechanical_early", aortic_case(R"("cycle_period": 0.45,)"), solver);
  EXPECT_NE(e.reason("leaflet_closing_time").find("leaflet 2 does not fall below 32.75 deg"),
            std::string::npos);
  EXPECT_NE(e.reason("closing_volume").find("leaflet 2 does not close after the peak forward"),
            std::string::npos);
  EXPECT_NEAR(e.value("forward_volume"), fwd, 1e-9);
  // Geometric orifice of the housing disc (R = 4 mm): minus the housing ring's footprint
  // band (discs of r = 0.355 mm every 0.157 mm: mean half-width h(r, d) inside) and the two
  // vertical plates projected as lines of 13 discs 0.5 mm apart (6 mm + 2 r long).
  auto h = [](double r, double d) {
    double q = d / 2;
    return (q * std::sqrt(r * r - q * q) + r * r * std::asin(q / r)) / d;
  };
  const double r = 0.355, R = 4.0;
  double band = 2 * M_PI * R * h(r, 2 * M_PI * R / 160);
  double plates = 2 * (6.0 * 2 * h(r, 0.5) + M_PI * r * r);
  double goa = (M_PI * R * R - band - plates) / 100;  // cm^2
  EXPECT_NEAR(s.value("geometric_orifice_area"), goa, 0.05 * goa);
  // The synthetic plates never move: no opening crossing, reported as such.
  EXPECT_NE(s.reason("valve_opening_time").find("never rises above 5 %"), std::string::npos);
}

TEST(MetricsStage, BadInputsLeaveOtherMetricsComputed) {
  fs::path solver = synth::fresh_dir("aortic_bad_solver");
  synth::write_aortic(solver);
  // A cycle longer than the simulated time: cycle metrics not computed, peak ones are.
  Sheet s = run_case("long_cycle", aortic_case(R"("cycle_period": 2.0,)"), solver);
  EXPECT_NE(
      s.reason("tawss_mean").find("cycle [0, 2] s is not inside the simulated time [0, 0.8] s"),
      std::string::npos);
  EXPECT_NE(s.reason("flow_volume_inlet").find("flow_volume_inlet: cycle"), std::string::npos);
  EXPECT_NEAR(s.value("pswss_max"), 2.0, 1e-9);
  EXPECT_NEAR(s.value("flow_rate_peak_lvot"), 20.0, 0.6);
  // A plane that cuts no fluid.
  s = run_case("far_plane", aortic_case("", R"(, {"name": "far", "centre": [0, 0, 100],
      "normal": [0, 0, 1], "radius": 4})"),
               solver);
  EXPECT_NE(s.reason("flow_rate_peak_far").find("plane far cuts no fluid"), std::string::npos);
  EXPECT_NEAR(s.value("pressure_drop_peak"), 2.0e4 * 8e-3 / vsph::units::kMmHg, 1e-9);
  // A declared plane named like an opening is a case error: the stage fails, no output.
  run_case("dup_plane", aortic_case("", R"(, {"name": "inlet", "centre": [0, 0, 2],
      "normal": [0, 0, 1], "radius": 4})"),
           solver, 1);
  // Results without the wall shear field.
  fs::path nowss = synth::fresh_dir("aortic_nowss_solver");
  synth::Aortic a;
  a.with_wss = false;
  synth::write_aortic(nowss, a);
  s = run_case("no_wss", aortic_case(), nowss);
  EXPECT_NE(s.reason("tawss_mean").find("body wall has no field wss"), std::string::npos);
  EXPECT_NEAR(s.value("eoa_continuity"), M_PI * 0.04, 0.03 * M_PI * 0.04);
  // Mitral results without contact fields: coaptation not computed, stresses are.
  fs::path nocontact = synth::fresh_dir("mitral_nocontact_solver");
  synth::Mitral m;
  m.with_contact = false;
  synth::write_mitral(nocontact, m);
  s = run_case("no_contact", R"({"id": "x", "scenario": "mitral_structural"})", nocontact);
  EXPECT_NE(s.reason("coaptation_area").find("neither contact_pressure nor contact"),
            std::string::npos);
  EXPECT_NEAR(s.value("max_principal_stress_mean_A2"), 40.0, 1e-9);
}

TEST(MetricsStage, NothingComputableFailsWithoutOutput) {
  // Results with a fluid body only and no step scalars, read as a mitral case: nothing at all
  // can be computed, so the stage fails and leaves no metrics folder.
  fs::path solver = synth::fresh_dir("nothing_solver");
  {
    auto w = vsph::ResultsWriter::create(solver / "results.h5");
    for (double t : {0.0, 0.8}) {
      vsph::ParticleSet set;
      set.add_body("fluid", "fluid", 2).add("position", 3, "m");
      w.append(t, set);
    }
  }
  synth::write_solver_manifest(solver);
  run_case("nothing", R"({"id": "x", "scenario": "mitral_structural"})", solver, 1);
}

namespace {

// Every metric object: the contract's keys with their types (docs/contracts.md).
void expect_contract(const json& sheet, const std::string& what) {
  ASSERT_TRUE(sheet.contains("case_id") && sheet.contains("scenario")) << what;
  ASSERT_TRUE(sheet["metrics"].is_array()) << what;
  const std::set<std::string> keys{"name",   "group",  "value",  "unit",     "definition",
                                   "time_s", "status", "reason", "window_s", "region"};
  for (const json& m : sheet["metrics"]) {
    for (auto it = m.begin(); it != m.end(); ++it)
      EXPECT_TRUE(keys.count(it.key())) << what << ": " << m["name"] << " has key " << it.key();
    EXPECT_TRUE(m["name"].is_string() && m["group"].is_string() && m["unit"].is_string() &&
                m["definition"].is_string())
        << what << ": " << m.dump();
    EXPECT_TRUE(m["value"].is_number() || m["value"].is_array() || m["value"].is_null()) << what;
    EXPECT_TRUE(m["time_s"].is_number() || m["time_s"].is_null()) << what;
    const std::string st = m["status"];
    EXPECT_TRUE(st == "ok" || st == "not_computed") << what;
    EXPECT_EQ(st != "ok", m.contains("reason")) << what << ": " << m.dump();
    if (st != "ok") {
      EXPECT_TRUE(m["value"].is_null()) << what;
    }
  }
}

}  // namespace

TEST(MetricsStage, OutputAndFixturesFollowTheContract) {
  fs::path solver = synth::fresh_dir("contract_solver");
  synth::write_aortic(solver);
  Sheet s = run_case("contract", aortic_case(R"("cycle_period": 2.0,)"), solver);
  expect_contract(s.j, "aortic output");
  fs::path fx = fs::path(VALVESPH_SOURCE_DIR) / "tests/metrics/fixtures";
  for (const char* f : {"metrics_example.json", "metrics_example_aortic.json"})
    expect_contract(vsph::read_json_file((fx / f).string()), f);
  // The fixtures use the names this stage writes.
  json ex = vsph::read_json_file((fx / "metrics_example_aortic.json").string());
  std::set<std::string> names;
  for (const json& m : ex["metrics"]) names.insert(m["name"]);
  for (const char* n : {"pressure_drop_peak", "eoa_continuity", "eoa_gorlin", "tawss_mean",
                        "area_fraction_low_tawss_all", "pswss_max", "peak_jet_velocity"}) {
    EXPECT_TRUE(names.count(n)) << n;
    s.get(n);
  }
}

// The report's inputs against this stage's real output: the report fixtures
// (tests/reports/fixtures) may hold only names and units that a run of this stage writes (the
// synthetic aortic cycle with two outlets, the synthetic mitral cycle), and every guideline range
// the report grades with must grade at least one metric that this stage writes. A range or a
// fixture keyed on a name the stage never writes (once `mean_pressure_drop`,
// `effective_orifice_area`) fails here.
TEST(MetricsStage, ReportFixturesAndRangesUseNamesThisStageWrites) {
  fs::path two = synth::fresh_dir("names_aortic_solver");
  synth::Aortic a;
  a.second_outlet_radius = 0.5 * a.R;
  synth::write_aortic(two, a);
  fs::path mit = synth::fresh_dir("names_mitral_solver");
  synth::write_mitral(mit, synth::Mitral{});
  std::map<std::string, std::map<std::string, std::string>> written;  // scenario: name -> unit
  for (const Sheet& s :
       {run_case("names_aortic", aortic_case(), two),
        run_case("names_mitral", R"({"id": "synth_mitral", "scenario": "mitral_structural",
    "metrics": {"closed_area_fraction": 0.15}})",
                 mit)})
    for (const json& m : s.j["metrics"])
      written[s.j["scenario"]][m["name"]] = m["unit"].get<std::string>();
  fs::path fx = fs::path(VALVESPH_SOURCE_DIR) / "tests/reports/fixtures";
  for (const char* f : {"metrics_aortic.json", "metrics_mitral_missing.json"}) {
    const json j = vsph::read_json_file((fx / f).string());
    const auto& names = written[j["scenario"].get<std::string>()];
    for (const json& m : j["metrics"]) {
      auto it = names.find(m["name"]);
      ASSERT_NE(it, names.end()) << f << ": " << m["name"] << " is not written by the stage";
      EXPECT_EQ(it->second, m["unit"]) << f << ": " << m["name"];
    }
  }
  for (const char* mr : {"primary", "secondary"})
    for (const vsph::reports::ReferenceRange& r : vsph::reports::reference_ranges(mr)) {
      bool graded = false;
      for (const auto& [name, unit] : written[r.scenario]) {
        vsph::reports::Metric m;
        m.name = name, m.unit = unit, m.value = 1.0, m.status = "ok";
        vsph::reports::Applicability valve;
        valve.valve_kind = r.valve_kind;
        const auto g = vsph::reports::grade_metric(m, r.scenario, mr, valve);
        graded = graded || (g && g->range->quantity == r.quantity);
      }
      EXPECT_TRUE(graded) << r.quantity << " (" << r.name_regex
                          << ") grades no metric this stage writes";
    }
}

// metrics.lines on the synthetic tube (Poiseuille u = umax (1 - r^2 / R^2), p = 1e4 + G (L - z)):
// the axis line's pressure is the linear field (the lattice is symmetric about the samples),
// its velocity umax less the kernel's smoothing of the parabola (1.6 % at h = 0.7 mm, R = 4 mm:
// Wendland C2's second moment), averaged over the window's steps with their RMS in time; a
// sample outside the lumen is empty; bad lines and windows stop the stage naming the key.
TEST(MetricsStage, LinesSampleTheFluidAlongPolylinesOverAWindow) {
  fs::path solver = synth::fresh_dir("aortic_lines_solver");
  synth::Aortic a;
  synth::write_aortic(solver, a);
  auto kase = [](const std::string& lines) { return aortic_case(R"("lines": [)" + lines + "],"); };
  Sheet s = run_case("aortic_lines", kase(R"(
    {"name": "axis", "points": [0, 0, 2, 0, 0, 6], "samples": 5, "window": [0.1, 0.1]},
    {"name": "bent", "points": [0, 0, 4, 2, 0, 4, 10, 0, 4], "samples": 11,
     "window": [0.05, 0.1]})"),
                     solver);
  std::ifstream in(s.dir / "lines.csv");
  const auto rows =
      vsph::parse_csv(std::string(std::istreambuf_iterator<char>(in), {}), "lines.csv");
  ASSERT_EQ(rows.size(), 1u + 5 + 11);
  EXPECT_EQ(rows[0][7], "u_z [m/s]");
  const double umax = 2 * a.Qp / (M_PI * a.R * a.R);
  for (size_t i = 1; i <= 5; ++i) {
    const double z = 1e-3 * std::stod(rows[i][4]);
    EXPECT_NEAR(z, 2e-3 + 1e-3 * double(i - 1), 1e-12);
    EXPECT_NEAR(std::stod(rows[i][9]), 1e4 + a.Gp * (a.L - z), 1e-6 * a.Gp * a.L) << z;
    const double u = std::stod(rows[i][7]);
    EXPECT_LT(u, umax);
    EXPECT_GT(u, 0.98 * umax) << z;
    EXPECT_EQ(rows[i][12], "1");
  }
  // bent: arc length 10 mm, samples 1 mm apart; at the axis (first row) over the window's
  // steps 0.05, 0.075, 0.1 s (Q / Qp = 0.5, 0.75, 1): mean 0.75, RMS in time 0.204 of umax.
  const auto& b0 = rows[6];
  EXPECT_EQ(b0[0], "bent");
  EXPECT_EQ(b0[12], "3");
  EXPECT_NEAR(std::stod(b0[7]), 0.75 * std::stod(rows[3][7]), 1e-9);
  EXPECT_NEAR(std::stod(b0[8]), std::sqrt(0.0625 / 1.5) * std::stod(rows[3][7]), 1e-9);
  EXPECT_NEAR(std::stod(rows[8][2]), 2.0, 1e-9);  // the vertex (2, 0, 4) mm
  EXPECT_EQ(rows[16][7], "");                     // (10, 0, 4) mm: outside the lumen
  EXPECT_EQ(rows[16][12], "0");
  const json manifest = vsph::read_json_file((s.dir / "manifest.json").string());
  const json& summary = manifest["summary"];
  EXPECT_EQ(summary["lines"][1]["steps"], 3);
  EXPECT_EQ(summary["lines"][1]["with_fluid"], 6);  // x = 0 to 5 mm: within 2h of the lumen

  auto refused = [&](const std::string& name, const std::string& lines) {
    fs::path d = synth::fresh_dir(name);
    std::ofstream(d / "case.json") << kase(lines);
    testing::internal::CaptureStderr();
    EXPECT_NE(run_metrics_stage(d / "case.json", solver, d / "metrics"), 0) << name;
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_FALSE(fs::exists(d / "metrics" / "lines.csv")) << name;
    return err;
  };
  EXPECT_NE(refused("lines_points", R"({"name": "a", "points": [0, 0, 1, 0, 0]})")
                .find("metrics.lines[0].points: needs x, y, z of at least two points"),
            std::string::npos);
  EXPECT_NE(refused("lines_window", R"({"name": "a", "points": [0, 0, 1, 0, 0, 5],
                                        "window": [0.11, 0.12]})")
                .find("no saved step in [0.11, 0.12] s"),
            std::string::npos);
  EXPECT_NE(refused("lines_outside", R"({"name": "a", "points": [20, 0, 1, 20, 0, 5]})")
                .find("metrics.lines a: no point has fluid"),
            std::string::npos);
}
