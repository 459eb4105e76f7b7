// valvesph-solve with open boundaries on a tiny square duct (inlet and outlet buffers, walls):
// the step scalars flow_<opening> / pressure_<opening> the metrics stage reads (the Windkessel
// outlet's pressure against the RCR ODE over the reported outflow), buffer bodies in
// the results, the per-opening summary, a resumed run bit-identical to the uninterrupted one
// (particles created and deleted on the way), a bad per-outlet name rejected, and the inlet
// waveform CSV hashed as an input of the skip rule.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "particles_stage_dir.hpp"
#include "valvesph/core/h5.hpp"
#include "valvesph/core/manifest.hpp"
#include "valvesph/core/results.hpp"

namespace fs = std::filesystem;
using vsph::json;

namespace {

constexpr double kDp = 1e-3;

// 6 x 6 dp duct along z, 20 dp long (buffers 4 dp at each end), three wall layers around.
fs::path duct_particles(const fs::path& root) {
  vsph::ParticleSet set;
  set.attributes["spacing"] = kDp;
  set.attributes["smoothing_length"] = 1.4 * kDp;
  const double c = 3 * kDp, area = 36 * kDp * kDp;
  set.attributes["openings"] = {{{"name", "in"},
                                 {"kind", "inlet"},
                                 {"centre", {c, c, 0}},
                                 {"normal", {0, 0, -1}},
                                 {"area", area},
                                 {"diameter", 6 * kDp}},
                                {{"name", "out"},
                                 {"kind", "outlet"},
                                 {"centre", {c, c, 20 * kDp}},
                                 {"normal", {0, 0, 1}},
                                 {"area", area},
                                 {"diameter", 6 * kDp}}};
  std::vector<double> pts[4];  // fluid, wall, inlet buffer, outlet buffer
  for (int k = 0; k < 20; ++k)
    for (int j = -3; j < 9; ++j)
      for (int i = -3; i < 9; ++i) {
        const double p[3] = {(i + 0.5) * kDp, (j + 0.5) * kDp, (k + 0.5) * kDp};
        const bool lumen = i >= 0 && i < 6 && j >= 0 && j < 6;
        const int b = !lumen ? 1 : k < 4 ? 2 : k >= 16 ? 3 : 0;
        pts[b].insert(pts[b].end(), p, p + 3);
      }
  const char* names[4] = {"fluid", "wall", "inlet_buffer", "outlet_buffer"};
  for (int b = 0; b < 4; ++b) {
    const size_t n = pts[b].size() / 3;
    auto& body = set.add_body(names[b], b == 1 ? "boundary" : "fluid", n);
    body.add("position", 3, "m").real = pts[b];
    body.add("mass", 1, "kg").real.assign(n, 1060 * kDp * kDp * kDp);
    if (b >= 2) {
      body.attributes["depth"] = 4 * kDp;
      body.add("opening_id", 1, "1", true).ints.assign(n, b - 2);
    }
  }
  const fs::path dir = root / "particles";
  return vsph::testing::write_particles_stage(dir, set);
}

fs::path duct_case(const fs::path& root, const std::string& name, double end,
                   const std::string& outlets = R"("model": "windkessel")") {
  fs::path c = root / (name + ".json");
  std::ofstream(c) << R"({"id": "duct", "scenario": "aortic_fsi", "solver": {
    "time": {"duration": )"
                   << end << R"(, "output_interval": 1, "checkpoint_interval": 0.001},
    "fluid": {"max_speed": 0.5, "turbulence": "none"},
    "inlet": {"waveform": "constant", "peak_velocity": 0.2},
    "outlets": {)" << outlets
                   << R"(}}})";
  return c;
}

int run_solve(const fs::path& kase, const fs::path& in, const fs::path& out, bool resume) {
  const std::string cmd = std::string(VALVESPH_BIN_DIR) + "/valvesph-solve --threads 1 " +
                          "--log-level error --case " + kase.string() + " --in " + in.string() +
                          " --out " + out.string() + (resume ? " --resume" : "") +
                          " > /dev/null 2>&1";
  return std::system(cmd.c_str()) == 0 ? 0 : 1;
}

json scalars(const fs::path& results, size_t k) {
  vsph::h5::Handle f = vsph::h5::open_file(results);
  vsph::h5::Handle g = vsph::h5::open_group(f.id(), vsph::step_group(k));
  return json::parse(vsph::h5::attr_string(g.id(), "scalars"));
}

// The outlet's reported pressure against the RCR ODE (C dpc/dt = Q - pc / Rd, p = pc + Rp Q;
// windkessel_rcr.hpp) integrated by hand over the reported outflow, linear between outputs,
// at the schema defaults for one outlet (R = 1.2e8 Pa s/m^3, Rp / R = 0.09, C = 1e-8 m^3/Pa,
// pc(0) = 80 mmHg). With the flow's sign flipped p would sit 2 Rp Q lower: 84 and 236 Pa at 3
// and 4 ms. Tolerance 10 Pa: the reported pressure is the buffer particles' mean through the
// equation of state after the step, not the imposed value, and the flow between outputs is
// interpolated (<= Q dt_out / C = 1 Pa); measured |error| <= 2.9 Pa on 2026-12-22.
void expect_windkessel_response(const fs::path& results, const std::vector<double>& t) {
  const double Rp = 0.09 * 1.2e8, Rd = 0.91 * 1.2e8, C = 1e-8;
  double pc = 80 * 133.322, q_prev = 0.0;
  for (size_t k = 1; k < t.size(); ++k) {
    const json sc = scalars(results, k);
    const double q = sc["flow_out"].get<double>();
    EXPECT_GT(q, 0.0) << "output " << k;  // out of the lumen: the outlet's normal points out
    const int n = 100;
    for (int i = 0; i < n; ++i) {  // exact step of the ODE with Q at each sub-interval's middle
      const double Q = q_prev + (q - q_prev) * (i + 0.5) / n;
      pc = Q * Rd + (pc - Q * Rd) * std::exp(-(t[k] - t[k - 1]) / n / (Rd * C));
    }
    q_prev = q;
    EXPECT_NEAR(sc["pressure_out"].get<double>(), pc + Rp * q, 10.0)
        << "output " << k << ", t = " << t[k] << " s, flow_out " << q << " m^3/s";
  }
  EXPECT_GT(q_prev, 0.5 * 0.2 * 36 * kDp * kDp);  // the inflow has reached the outlet by 4 ms
}

}  // namespace

TEST(OpenBoundaryStage, ScalarsBuffersSummaryAndIdenticalResume) {
  const fs::path root = fs::temp_directory_path() / ("vsph_obstage_" + std::to_string(getpid()));
  fs::remove_all(root);
  const fs::path in = duct_particles(root);
  ASSERT_EQ(run_solve(duct_case(root, "full", 0.004), in, root / "full", false), 0);
  vsph::ResultsReader a(root / "full/results.h5");
  ASSERT_EQ(a.steps(), 5u);
  const json last = scalars(root / "full/results.h5", 4);
  for (const char* k : {"flow_in", "flow_out", "pressure_in", "pressure_out", "lumen_mass"})
    EXPECT_TRUE(last.contains(k)) << k;
  // Imposed inflow 0.2 m/s over 36 dp^2.
  EXPECT_NEAR(last["flow_in"].get<double>(), 0.2 * 36 * kDp * kDp, 1e-9 * 0.2 * 36 * kDp * kDp);
  expect_windkessel_response(root / "full/results.h5", a.times());
  const vsph::ParticleSet s4 = a.step(4);
  ASSERT_TRUE(s4.has("inlet_buffer"));
  EXPECT_TRUE(s4.body("inlet_buffer").has("opening_id"));
  EXPECT_TRUE(s4.body("outlet_buffer").has("velocity"));
  const json man = json::parse(std::ifstream(root / "full/manifest.json"));
  ASSERT_TRUE(man["summary"].contains("openings")) << man.dump();
  EXPECT_GT(man["summary"]["openings"][0]["particles_created"].get<long>(), 0);

  // In two parts: to 0.002 s, then resumed to 0.004 s.
  ASSERT_EQ(run_solve(duct_case(root, "half", 0.002), in, root / "part", false), 0);
  ASSERT_EQ(run_solve(duct_case(root, "full2", 0.004), in, root / "part", true), 0);
  vsph::ResultsReader b(root / "part/results.h5");
  ASSERT_EQ(b.steps(), a.steps());
  const vsph::ParticleSet t4 = b.step(4);
  for (const char* body : {"fluid", "inlet_buffer", "outlet_buffer", "wall"})
    for (const auto& f : s4.body(body).fields) {
      EXPECT_EQ(f.real, t4.body(body).at(f.name).real) << body << "." << f.name;
      EXPECT_EQ(f.ints, t4.body(body).at(f.name).ints) << body << "." << f.name;
    }
  EXPECT_EQ(scalars(root / "part/results.h5", 4), last);

  // A per-outlet entry naming no outlet: one-line error, no output folder.
  EXPECT_NE(run_solve(duct_case(root, "bad", 0.001,
                                R"("model": "windkessel", "per_outlet": [{"name": "in"}])"),
                      in, root / "bad", false),
            0);
  EXPECT_FALSE(fs::exists(root / "bad"));
  fs::remove_all(root);
}

TEST(OpenBoundaryStage, InletCsvIsAnInputOfTheSkipRule) {
  const fs::path root = fs::temp_directory_path() / ("vsph_obcsv_" + std::to_string(getpid()));
  fs::remove_all(root);
  const fs::path in = duct_particles(root);
  std::ofstream(root / "wave.csv") << "time_s,velocity_m_s\n0,0.1\n0.01,0.1\n";
  const fs::path kase = root / "csv.json";
  std::ofstream(kase) << R"({"id": "duct", "scenario": "aortic_fsi", "solver": {
    "time": {"duration": 0.0005, "output_interval": 1, "checkpoint_interval": 0.001},
    "fluid": {"max_speed": 0.5, "turbulence": "none"},
    "inlet": {"waveform": "csv", "csv": "wave.csv"}}})";
  auto csv_hash = [&] {
    const json man = json::parse(std::ifstream(root / "out/manifest.json"));
    for (const auto& [path, sha] : man["inputs"].items())
      if (path == "case:wave.csv") return sha.get<std::string>();
    return std::string();
  };
  ASSERT_EQ(run_solve(kase, in, root / "out", false), 0);
  const std::string first = csv_hash();
  EXPECT_FALSE(first.empty()) << "wave.csv is not among the manifest's inputs";
  std::ofstream(root / "wave.csv") << "time_s,velocity_m_s\n0,0.2\n0.01,0.2\n";
  ASSERT_EQ(run_solve(kase, in, root / "out", false), 0);
  EXPECT_NE(csv_hash(), first) << "an edited inlet CSV must rerun the solver";
  fs::remove_all(root);
}
