// valvesph-particles end to end on synthetic segmentations, the shared aortic leaflets and,
// when the segmentation stage is built, the phantoms (integration).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <set>

#include "../shared_data.hpp"
#include "synth.hpp"
#include "valvesph/core/manifest.hpp"
#include "valvesph/core/particles.hpp"
#include "valvesph/particle_gen/lumen.hpp"

using namespace vsph;
using namespace vsph::pgen;
using namespace vsph::pgen::test;

namespace {

const fs::path kBin = VALVESPH_BIN_DIR;

int run(const fs::path& kase, const fs::path& in, const fs::path& out, const fs::path& log) {
  const std::string cmd = (kBin / "valvesph-particles").string() + " --case " + kase.string() +
                          " --in " + in.string() + " --out " + out.string() +
                          " --force --threads 2 > " + log.string() + " 2>&1";
  return std::system(cmd.c_str());
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

fs::path mitral_seg(const fs::path& root, bool tips = true) {
  MitralGeometry g;
  const fs::path seg = root / (tips ? "seg" : "seg_notips");
  write_segmentation(seg,
                     {mitral_leaflet(g, g.a0, g.a1, kRegionA1, "anterior_leaflet"),
                      mitral_leaflet(g, g.p0, g.p1, kRegionP1, "posterior_leaflet")},
                     mitral_landmarks(g, tips));
  return seg;
}

void expect_same_sets(const ParticleSet& a, const ParticleSet& b) {
  ASSERT_EQ(a.bodies.size(), b.bodies.size());
  for (const Body& x : a.bodies) {
    const Body& y = b.body(x.name);
    ASSERT_EQ(x.count, y.count) << x.name;
    for (const Field& f : x.fields) {
      const Field& g = y.at(f.name);
      EXPECT_EQ(f.real, g.real) << x.name << "/" << f.name;
      EXPECT_EQ(f.ints, g.ints) << x.name << "/" << f.name;
    }
  }
}

}  // namespace

TEST(ParticlesStage, MitralRunIsCompleteAndDeterministic) {
  const fs::path root = temp_dir("stage_mitral");
  const fs::path seg = mitral_seg(root);
  const fs::path kase = write_case(root, "mitral_structural",
                                   {{"spacing_mm", 0.7}, {"chordae", {{"particles", true}}}});
  ASSERT_EQ(run(kase, seg, root / "p1", root / "log1.txt"), 0) << slurp(root / "log1.txt");
  ASSERT_EQ(run(kase, seg, root / "p2", root / "log2.txt"), 0) << slurp(root / "log2.txt");
  ASSERT_TRUE(fs::exists(root / "p1" / "particles.xdmf"));
  const ParticleSet a = read_particles_file(root / "p1" / "particles.h5");
  const ParticleSet b = read_particles_file(root / "p2" / "particles.h5");
  expect_same_sets(a, b);
  EXPECT_TRUE(a.has("leaflets") && a.has("chordae") && a.has("chordae_particles"));
  const auto m = Manifest::read(root / "p1");
  ASSERT_TRUE(m);
  EXPECT_EQ(m->summary["counts"]["chordae"], 156);
  EXPECT_EQ(m->summary["leaflets_per_layer"].size(), 3u);
  EXPECT_TRUE(m->summary.contains("smallest_distance_all_bodies_mm"));
  fs::remove_all(root);
}

// Posterior columns within the contact distance of the anterior leaflet are dropped; when
// the posterior label overlaps the anterior one (its sector widened from [80, 280] to
// [20, 280] degrees: 50 of its 260 degrees lie on the anterior [-70, 70]) about a fifth go and
// the stage warns with the numbers; the clean valve drops none and does not warn.
TEST(ParticlesStage, OverlappingLeafletsWarnOfDroppedPosteriorColumns) {
  const fs::path root = temp_dir("stage_overlap");
  MitralGeometry g;
  const fs::path seg = root / "seg";
  write_segmentation(seg,
                     {mitral_leaflet(g, g.a0, g.a1, kRegionA1, "anterior_leaflet"),
                      mitral_leaflet(g, 20, g.p1, kRegionP1, "posterior_leaflet")},
                     mitral_landmarks(g));
  const fs::path kase = write_case(root, "mitral_structural", {{"spacing_mm", 0.7}});
  ASSERT_EQ(run(kase, seg, root / "p", root / "log.txt"), 0) << slurp(root / "log.txt");
  const auto m = Manifest::read(root / "p");
  ASSERT_TRUE(m);
  const double f = m->summary["leaflets"]["posterior_columns_trimmed_fraction"].get<double>();
  std::cout << "  overlapping posterior: " << m->summary["leaflets"]["posterior_columns_trimmed"]
            << " columns dropped, fraction " << f << "\n";
  EXPECT_NEAR(f, 50.0 / 260.0, 0.05);
  const std::string log = slurp(root / "log.txt");
  EXPECT_NE(log.find("posterior leaflet columns ("), std::string::npos) << log;
  EXPECT_NE(log.find("labels overlap"), std::string::npos) << log;
  const fs::path clean = mitral_seg(root);
  ASSERT_EQ(run(kase, clean, root / "c", root / "clean.txt"), 0) << slurp(root / "clean.txt");
  EXPECT_EQ(slurp(root / "clean.txt").find("labels overlap"), std::string::npos);
  EXPECT_EQ(Manifest::read(root / "c")->summary["leaflets"]["posterior_columns_trimmed"], 0);
  fs::remove_all(root);
}

TEST(ParticlesStage, BadInputsFailWithOneLineAndNoOutput) {
  const fs::path root = temp_dir("stage_bad");
  const fs::path seg = mitral_seg(root, false);
  const fs::path kase = write_case(root, "mitral_structural", {{"spacing_mm", 0.7}});
  EXPECT_NE(run(kase, seg, root / "out", root / "log.txt"), 0);
  const std::string log = slurp(root / "log.txt");
  EXPECT_NE(log.find("papillary_tips.anterolateral"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(root / "out" / "particles.h5"));
  // Spacing too coarse for the leaflets.
  const fs::path seg2 = mitral_seg(root);
  const fs::path k2 = write_case(root / "c2", "mitral_structural", {{"spacing_mm", 5.0}});
  EXPECT_NE(run(k2, seg2, root / "out2", root / "log2.txt"), 0);
  EXPECT_NE(slurp(root / "log2.txt").find("too coarse"), std::string::npos)
      << slurp(root / "log2.txt");
  EXPECT_FALSE(fs::exists(root / "out2" / "particles.h5"));
  fs::remove_all(root);
}

// Issue 32: a fine spacing within its range used to allocate until std::bad_alloc. The run
// is refused before any allocation with the estimate and the key to change.
TEST(ParticlesStage, SpacingNeedingMoreThanTheMemoryLimitIsRefusedUpFront) {
  const fs::path root = temp_dir("stage_memory");
  const fs::path seg = root / "seg";
  write_segmentation(seg, {tube(12.5e-3, 40e-3, 96, 40)}, tube_landmarks(12.5e-3, 40e-3));
  // 0.1 mm fills the 19.6 cm^3 tube with about 20 million particles (some GB): over 0.5 GB.
  const fs::path kase =
      write_case(root, "aortic_fsi", {{"spacing_mm", 0.1}, {"max_memory_gb", 0.5}});
  const int rc = run(kase, seg, root / "out", root / "log.txt");
  EXPECT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 1) << rc;  // an error, not a crash
  const std::string log = slurp(root / "log.txt");
  EXPECT_NE(log.find("error: particles.spacing_mm: 0.1 mm needs about 2"), std::string::npos)
      << log;
  EXPECT_NE(log.find("more than particles.max_memory_gb = 0.5 GB: use a larger "
                     "particles.spacing_mm\n"),
            std::string::npos)
      << log;
  EXPECT_FALSE(fs::exists(root / "out"));
  // Without a declared limit the machine's available memory is the limit: 0.01 mm (the
  // smallest spacing allowed) would need about 5 TB here.
  const fs::path fine = write_case(root / "fine", "aortic_fsi", {{"spacing_mm", 0.01}});
  EXPECT_NE(run(fine, seg, root / "out", root / "log_fine.txt"), 0);
  EXPECT_NE(slurp(root / "log_fine.txt").find(" GB available: use a larger particles.spacing_mm"),
            std::string::npos)
      << slurp(root / "log_fine.txt");
  EXPECT_FALSE(fs::exists(root / "out"));
  // The same limit lets a coarse spacing through.
  const fs::path ok =
      write_case(root / "ok", "aortic_fsi", {{"spacing_mm", 1.0}, {"max_memory_gb", 0.5}});
  EXPECT_EQ(run(ok, seg, root / "out", root / "log_ok.txt"), 0) << slurp(root / "log_ok.txt");
  fs::remove_all(root);
}

TEST(ParticlesStage, TubeWithMechanicalValve) {
  const fs::path root = temp_dir("stage_mech");
  const fs::path seg = root / "seg";
  write_segmentation(seg, {tube(12.5e-3, 40e-3, 96, 40)}, tube_landmarks(12.5e-3, 40e-3));
  const fs::path kase = write_case(
      root, "aortic_fsi", {{"spacing_mm", 0.8}, {"aortic_valve", {{"kind", "mechanical"}}}});
  ASSERT_EQ(run(kase, seg, root / "p", root / "log.txt"), 0) << slurp(root / "log.txt");
  const ParticleSet s = read_particles_file(root / "p" / "particles.h5");
  ASSERT_TRUE(s.has("mechanical_valve"));
  const auto& parts = s.body("mechanical_valve").attributes["parts"];
  ASSERT_EQ(parts.size(), 3u);
  EXPECT_TRUE(parts[1].contains("hinge_axis"));
  const auto m = Manifest::read(root / "p");
  EXPECT_GT(m->summary["aorta"]["fluid_removed_by_valve"].get<int>(), 0);
  fs::remove_all(root);
}

TEST(ParticlesStage, SewingCuffClosesTheGapBetweenHousingAndWall) {
  // A 25 mm valve in a 28 mm lumen: the cuff fills 12.5 .. 14 mm, no fluid passes around.
  const fs::path root = temp_dir("stage_cuff");
  const fs::path seg = root / "seg";
  const double R = 14e-3, L = 30e-3;
  write_segmentation(seg, {tube(R, L, 128, 30)}, tube_landmarks(R, L));
  const fs::path kase = write_case(
      root, "aortic_fsi", {{"spacing_mm", 0.8}, {"aortic_valve", {{"kind", "mechanical"}}}});
  ASSERT_EQ(run(kase, seg, root / "p", root / "log.txt"), 0) << slurp(root / "log.txt");
  const ParticleSet s = read_particles_file(root / "p" / "particles.h5");
  ASSERT_TRUE(s.has("sewing_cuff"));
  const Body& mv = s.body("mechanical_valve");
  const auto& parts = mv.attributes["parts"];
  const Vec3 c(parts[0]["centre_of_mass"][0].get<double>(),
               parts[0]["centre_of_mass"][1].get<double>(),
               parts[0]["centre_of_mass"][2].get<double>());
  const double Ro = 12.5e-3, H = 5e-3;
  // The cuff reaches the wall all round: its outer cells within 1.5 spacings of the surface.
  double outer = 0;
  for (const auto& p : body_positions(s.body("sewing_cuff"))) {
    const double r = std::hypot(p.x() - c.x(), p.y() - c.y());
    EXPECT_GT(r, Ro);
    outer = std::max(outer, r);
  }
  EXPECT_GT(outer, R - 1.5 * 0.8e-3);
  // Its cells fill the ring: volume pi (R^2 - Ro^2) H within 1 % (the lumen is a 128-gon).
  double vc = 0;
  for (double v : s.body("sewing_cuff").at("volume").real) vc += v;
  EXPECT_NEAR(vc, M_PI * (R * R - Ro * Ro) * H, 0.01 * M_PI * (R * R - Ro * Ro) * H);
  // No fluid or buffer particle in the ring beside the housing.
  for (const char* b : {"fluid", "inlet_buffer", "outlet_buffer"})
    for (const auto& p : body_positions(s.body(b)))
      if (std::abs(p.z() - c.z()) < 0.5 * H) {
        EXPECT_LT(std::hypot(p.x() - c.x(), p.y() - c.y()), Ro - 1e-3) << b;
      }
  fs::remove_all(root);
}

TEST(ParticlesStage, SharedNativeAorticLeafletsInATube) {
  const fs::path av = fs::path(VALVESPH_SHARED_DIR) / "data" / "aortic_valve";
  VALVESPH_NEED_SHARED(av / "simplified_av_leaflet_1_0_5mm.stl");
  const fs::path root = temp_dir("stage_native");
  const fs::path seg = root / "seg";
  write_segmentation(seg, {tube(13e-3, 20e-3, 96, 20)}, tube_landmarks(13e-3, 20e-3));
  json surfaces = json::array();
  for (int k = 1; k <= 3; ++k)
    surfaces.push_back(
        {{"path", (av / ("simplified_av_leaflet_" + std::to_string(k) + "_0_5mm.stl")).string()}});
  const fs::path kase =
      write_case(root, "aortic_fsi",
                 {{"spacing_mm", 0.5},
                  {"aortic_valve", {{"kind", "native"}, {"native", {{"surfaces", surfaces}}}}}});
  ASSERT_EQ(run(kase, seg, root / "p", root / "log.txt"), 0) << slurp(root / "log.txt");
  const ParticleSet s = read_particles_file(root / "p" / "particles.h5");
  const Body& b = s.body("leaflets");
  std::set<int> ids(b.at("leaflet_id").ints.begin(), b.at("leaflet_id").ints.end());
  EXPECT_EQ(ids.size(), 3u);
  const auto m = Manifest::read(root / "p");
  // Each cusp: represented volume = mid-surface area x measured 0.5 mm thickness.
  for (const auto& [name, v] : m->summary["aorta"]["aortic_leaflets"].items()) {
    const double a = v["represented_area_mm2"], vol = v["volume_mm3"];
    EXPECT_NEAR(vol, 0.5 * a, 0.02 * 0.5 * a) << name;
    EXPECT_GT(a, 50.0) << name;
  }
  fs::remove_all(root);
}

namespace {
// Runs valvesph-segment then valvesph-particles on a case; skips without the segment stage.
void chain(const std::string& tag, const json& inputs, const std::string& scenario,
           const json& particles) {
  const fs::path seg_exe = kBin / "valvesph-segment";
  if (!fs::exists(seg_exe)) GTEST_SKIP() << "valvesph-segment not built in " << kBin;
  const fs::path root = temp_dir("chain_" + tag);
  json c{{"id", tag}, {"scenario", scenario}, {"inputs", inputs}, {"particles", particles}};
  std::ofstream(root / "case.json") << c.dump(2);
  const std::string cmd = seg_exe.string() + " --case " + (root / "case.json").string() +
                          " --out " + (root / "seg").string() + " > " +
                          (root / "seg.txt").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(root / "seg.txt");
  ASSERT_EQ(run(root / "case.json", root / "seg", root / "p", root / "log.txt"), 0)
      << slurp(root / "log.txt");
  const auto m = Manifest::read(root / "p");
  ASSERT_TRUE(m);
  if (scenario == "aortic_fsi") {
    // Fluid + buffers represent the lumen volume within 2 %.
    EXPECT_NEAR(m->summary["aorta"]["fluid_volume_over_lumen"].get<double>(), 1.0, 0.02);
    // Full kernel support next to the wall, also at the openings (issue 4: within 5 % of 1).
    const json& k = m->summary["aorta"]["near_wall_kernel_sum"];
    EXPECT_GT(k["min"].get<double>(), 0.95) << tag;
    EXPECT_LT(k["max"].get<double>(), 1.05) << tag;
    // No fluid particle within half a spacing of a wall particle.
    EXPECT_GE(m->summary["aorta"]["min_distance_fluid_wall_mm"].get<double>(),
              0.5 * particles["spacing_mm"].get<double>())
        << tag;
  } else {
    EXPECT_EQ(m->summary["counts"]["chordae"], 156);
    EXPECT_GT(m->summary["leaflets"]["anterior_leaflet"]["annulus_columns"].get<int>(), 0);
  }
  fs::remove_all(root);
}
}  // namespace

TEST(ParticlesChain, MitralPhantom) {
  chain("mitral_phantom", {{"phantom", "mitral"}}, "mitral_structural", {{"spacing_mm", 0.8}});
}

// 1 mm: the phantom's 8 mm left carotid needs 8 spacings across for kernel sums within 5 % of 1
// (at 1.5 mm, 5.3 across, its sums drop to 0.91 and the stage warns).
TEST(ParticlesChain, AortaPhantom) {
  chain("aorta_phantom", {{"phantom", "aorta"}}, "aortic_fsi",
        {{"spacing_mm", 1.0}, {"aorta", {{"fluid_relaxation_iterations", 10}}}});
}

// The example cases' inputs (paths made absolute), with a coarse particles section.
json example_inputs(const std::string& name) {
  const fs::path dir = fs::path(VALVESPH_SOURCE_DIR) / "examples" / name;
  json in = read_json_file((dir / "case.json").string())["inputs"];
  for (const char* k : {"label_map", "surface"})
    if (in.contains(k)) in[k] = (dir / in[k].get<std::string>()).lexically_normal().string();
  return in;
}

TEST(ParticlesChain, SharedEchoMitralAndArch) {
  const fs::path d = fs::path(VALVESPH_SHARED_DIR) / "data";
  VALVESPH_NEED_SHARED(d / "mitral" / "mv_3dtee_008_gt.nii.gz");
  chain("mitral_008", example_inputs("mitral_008"), "mitral_structural", {{"spacing_mm", 0.8}});
  chain("aortic_arch", example_inputs("aortic_arch"), "aortic_fsi",
        {{"spacing_mm", 1.2}, {"aorta", {{"fluid_relaxation_iterations", 10}}}});
}
