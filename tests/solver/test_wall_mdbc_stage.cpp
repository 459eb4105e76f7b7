// valvesph-solve with solver.fluid.wall_boundary mdbc on a small water tank whose walls carry
// normal and layer: runs, reports the mDBC wall counts in the summary, a resumed run gives
// bit-identical results to the uninterrupted one; walls without normal/layer are refused with
// one line naming the key and the body, leaving no output.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "particles_stage_dir.hpp"
#include "valvesph/core/manifest.hpp"
#include "valvesph/core/particles.hpp"
#include "valvesph/core/results.hpp"

namespace fs = std::filesystem;

namespace {

// A 6 x 6 x 6 block of water in an open-top box, three wall layers; walls with normal (out of
// the lumen: the normalised sum of the face normals) and layer (Chebyshev distance - 1).
fs::path particles(const fs::path& root, const std::string& name, bool normals) {
  const double dp = 0.01;
  vsph::ParticleSet set;
  set.attributes["spacing"] = dp;
  set.attributes["smoothing_length"] = 1.4 * dp;
  std::vector<double> fl, wl, nl;
  std::vector<int32_t> layer;
  for (int k = -3; k < 12; ++k)
    for (int j = -3; j < 9; ++j)
      for (int i = -3; i < 9; ++i) {
        const int c[3] = {i, j, k};
        const double p[3] = {(i + 0.5) * dp, (j + 0.5) * dp, (k + 0.5) * dp};
        double n[3] = {0, 0, 0}, len = 0;
        int out = 0;
        for (int a = 0; a < 3; ++a) {
          const int o = c[a] < 0 ? -c[a] : (a < 2 && c[a] >= 6) ? c[a] - 5 : 0;
          if (o > 0) n[a] = c[a] < 0 ? -1.0 : 1.0;
          out = std::max(out, o);
          len += n[a] * n[a];
        }
        if (out == 0) {
          if (k < 6) fl.insert(fl.end(), p, p + 3);
          continue;
        }
        wl.insert(wl.end(), p, p + 3);
        for (double v : n) nl.push_back(v / std::sqrt(len));
        layer.push_back(out - 1);
      }
  auto& f = set.add_body("fluid", "fluid", fl.size() / 3);
  f.add("position", 3, "m").real = fl;
  auto& w = set.add_body("wall", "boundary", wl.size() / 3);
  w.add("position", 3, "m").real = wl;
  if (normals) {
    w.add("normal", 3, "1").real = nl;
    w.add("layer", 1, "1", true).ints = layer;
  }
  fs::path dir = root / name;
  return vsph::testing::write_particles_stage(dir, set);
}

fs::path write_case(const fs::path& root, const std::string& name, double end) {
  fs::path c = root / (name + ".json");
  std::ofstream(c) << R"({"id": "tank", "scenario": "aortic_fsi", "solver": {
    "time": {"duration": )"
                   << end << R"(, "output_interval": 10, "checkpoint_interval": 0.02},
    "fluid": {"density": 1000, "viscosity": 1, "max_speed": 1.0, "gravity": [0, 0, -9.81],
              "turbulence": "none", "wall_boundary": "mdbc"}}})";
  return c;
}

// Runs valvesph-solve; its output goes to log.
int solve(const std::string& args, const fs::path& log) {
  const std::string cmd = std::string(VALVESPH_BIN_DIR) + "/valvesph-solve --threads 1 " + args +
                          " > " + log.string() + " 2>&1";
  return std::system(cmd.c_str()) == 0 ? 0 : 1;
}

std::string read(const fs::path& p) {
  std::ifstream is(p);
  return {std::istreambuf_iterator<char>(is), {}};
}

}  // namespace

TEST(WallMdbcStage, RunsResumesIdenticallyAndRefusesWallsWithoutNormals) {
  const fs::path root = fs::temp_directory_path() / ("vsph_mdbc_" + std::to_string(getpid()));
  fs::remove_all(root);
  const fs::path in = particles(root, "particles", true), log = root / "log.txt";
  ASSERT_EQ(solve("--case " + write_case(root, "full", 0.04).string() + " --in " + in.string() +
                      " --out " + (root / "full").string(),
                  log),
            0)
      << read(log);
  const auto m = vsph::Manifest::read(root / "full");
  ASSERT_TRUE(m.has_value());
  ASSERT_TRUE(m->summary.contains("mdbc_walls")) << m->summary.dump();
  EXPECT_GT(m->summary["mdbc_walls"]["linear"].get<int>(), 0);
  vsph::ResultsReader a(root / "full" / "results.h5");
  const auto last = a.step(a.steps() - 1);
  // The walls under the water carry the fluid's extrapolated density, above rho0.
  double rho_max = 0;
  for (double r : last.body("wall").at("density").real) rho_max = std::max(rho_max, r);
  EXPECT_GT(rho_max, 1000.0);
  // The same run in two parts: to 0.02 s, then resumed to 0.04 s.
  const fs::path part = root / "part";
  ASSERT_EQ(solve("--case " + write_case(root, "half", 0.02).string() + " --in " + in.string() +
                      " --out " + part.string(),
                  log),
            0)
      << read(log);
  ASSERT_EQ(solve("--case " + write_case(root, "full2", 0.04).string() + " --in " + in.string() +
                      " --out " + part.string() + " --resume",
                  log),
            0)
      << read(log);
  vsph::ResultsReader b(part / "results.h5");
  ASSERT_EQ(b.steps(), a.steps());
  const auto last_b = b.step(b.steps() - 1);
  for (const char* body : {"fluid", "wall"})
    for (const auto& f : last.body(body).fields) {
      EXPECT_EQ(f.real, last_b.body(body).at(f.name).real) << body << "." << f.name;
      EXPECT_EQ(f.ints, last_b.body(body).at(f.name).ints) << body << "." << f.name;
    }
  // Walls without normal and layer: one line naming the key and the body, no output folder.
  const fs::path bare = particles(root, "bare", false);
  EXPECT_NE(solve("--case " + write_case(root, "bad", 0.01).string() + " --in " + bare.string() +
                      " --out " + (root / "bad").string(),
                  log),
            0);
  const std::string out = read(log);
  EXPECT_NE(out.find("solver.fluid.wall_boundary mdbc: body wall (boundary) carries no 'normal' "
                     "and 'layer' fields"),
            std::string::npos)
      << out;
  EXPECT_FALSE(fs::exists(root / "bad"));
  fs::remove_all(root);
}
