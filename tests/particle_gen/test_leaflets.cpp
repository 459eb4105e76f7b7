// Leaflet and chordae particles on the synthetic conical mitral valve (unit).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>

#include "synth.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/particle_gen/cell_list.hpp"
#include "valvesph/particle_gen/chordae.hpp"
#include "valvesph/particle_gen/geometry.hpp"
#include "valvesph/particle_gen/inputs.hpp"
#include "valvesph/particle_gen/leaflets.hpp"
#include "valvesph/particle_gen/lumen.hpp"
#include "valvesph/particle_gen/particles_stage.hpp"
#include "valvesph/particle_gen/schema.hpp"
#include "valvesph/particle_gen/surface_sampler.hpp"

using namespace vsph;
using namespace vsph::pgen;
using namespace vsph::pgen::test;

namespace {

SegmentationInputs mitral_inputs(const MitralGeometry& g, bool tips = true) {
  SegmentationInputs in;
  in.dir = "synthetic";
  in.anterior = mitral_leaflet(g, g.a0, g.a1, kRegionA1, "anterior_leaflet");
  in.posterior = mitral_leaflet(g, g.p0, g.p1, kRegionP1, "posterior_leaflet");
  const fs::path d = temp_dir("lm");
  std::ofstream(d / "landmarks.json") << mitral_landmarks(g, tips).dump();
  in.landmarks = read_landmarks(d / "landmarks.json");
  fs::remove_all(d);
  return in;
}

Config config(const json& j) { return particles_schema()->load(j, "particles"); }

}  // namespace

TEST(Sampler, FlatSquareIsRegularAndCoversTheArea) {
  TriMesh sq;
  sq.name = "square";
  const int n = 10;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) sq.points.emplace_back(1e-3 * i, 1e-3 * j, 0);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i;
      sq.tris.push_back({a, a + 1, a + n + 2});
      sq.tris.push_back({a, a + n + 2, a + n + 1});
    }
  SurfaceIndex s(sq);
  SamplerOptions o;
  o.spacing = 0.5e-3;
  SurfaceSamples ss = sample_surface(s, o);
  double area = 0;
  for (double a : ss.area) area += a;
  EXPECT_NEAR(area, 1e-4, 1e-10);  // Voronoi areas partition the square exactly
  EXPECT_NEAR(double(ss.points.size()), 400.0, 0.05 * 400);
  // A regular distribution: no close pairs, nearest neighbours about one spacing away
  // (hexagonal packing at area dp^2 per particle: 1.075 dp).
  EXPECT_GT(smallest_distance(ss.points, 2e-3), 0.6 * o.spacing);
  CellList cl(ss.points, 2e-3);
  double mean = 0;
  for (size_t i = 0; i < ss.points.size(); ++i) mean += cl.nearest_distance(ss.points[i], long(i));
  mean /= double(ss.points.size());
  EXPECT_GT(mean, 0.85 * o.spacing);
  EXPECT_LT(mean, 1.12 * o.spacing);
}

TEST(Leaflets, LayerCountsPositionsVolumesAndFlags) {
  MitralGeometry g;
  SegmentationInputs in = mitral_inputs(g);
  json summary;
  const double dp = 0.6e-3;
  ParticleSet set = generate_particles(
      in,
      config({{"spacing_mm", 0.6},
              {"chordae", {{"count", 0}}},
              {"leaflets", {{"anterior_thickness_mm", 0.69}, {"posterior_thickness_mm", 0.51}}}}),
      "mitral_structural", nullptr, summary);
  const Body& b = set.body("leaflets");
  const auto& lay = b.at("layer").ints;
  const auto& lid = b.at("leaflet_id").ints;
  const auto& vol = b.at("volume").real;
  const auto& flg = b.at("flags").ints;
  const auto& nor = b.at("normal").real;
  const auto pos = body_positions(b);
  const double thick[2] = {0.69e-3, 0.51e-3};
  const double area[2] = {sector_area(g, g.a0, g.a1), sector_area(g, g.p0, g.p1)};
  SurfaceIndex mids[2] = {SurfaceIndex(*in.anterior), SurfaceIndex(*in.posterior)};
  for (int id = 0; id < 2; ++id) {
    for (int k = 0; k < 3; ++k) {
      size_t n = 0;
      for (size_t i = 0; i < b.count; ++i) n += lid[i] == id && lay[i] == k;
      // Each layer holds area / spacing^2 particles (5 %; trimming at the commissures aside).
      EXPECT_NEAR(double(n), area[id] / (dp * dp), 0.05 * area[id] / (dp * dp)) << id << " " << k;
    }
    double v = 0;
    for (size_t i = 0; i < b.count; ++i)
      if (lid[i] == id) {
        v += vol[i];
        // Within half the thickness plus one spacing of the mid-surface.
        EXPECT_LE(mids[id].closest(pos[i]).distance, 0.5 * thick[id] + dp);
      }
    // Represented volume = mesh area x thickness (the faceted cone is 0.1 % below the exact).
    const double mesh_area = mids[id].area();
    EXPECT_NEAR(v, mesh_area * thick[id], 0.01 * mesh_area * thick[id]) << id;
    EXPECT_NEAR(summary["leaflets"][id == 0 ? "anterior_leaflet" : "posterior_leaflet"]
                       ["represented_area_mm2"]
                           .get<double>(),
                mesh_area * 1e6, 1e-6 * mesh_area * 1e6);
  }
  size_t annulus = 0, free = 0;
  for (size_t i = 0; i < b.count; ++i) {
    if (flg[i] & kFlagAnnulus) {
      ++annulus;
      EXPECT_LT(pos[i].z(), 2 * dp);  // the ring is at z = 0
      EXPECT_TRUE(flg[i] & kFlagFixed);
    }
    if (flg[i] & kFlagFreeEdge) {
      ++free;
      EXPECT_GT(pos[i].z(), g.Hz - 2 * dp);
    }
    // Layer 0 faces the ventricle (+z here) and is flagged for the pressure load.
    if (lay[i] == 0) {
      EXPECT_TRUE(flg[i] & kFlagVentricular);
      EXPECT_GT(nor[3 * i + 2], 0.0);
    }
  }
  EXPECT_GT(annulus, 0u);
  EXPECT_GT(free, 0u);
  // Anterior and posterior are at least the contact distance (default: spacing) apart.
  EXPECT_GE(summary["leaflets"]["min_distance_anterior_posterior_mm"].get<double>(), 0.6 - 1e-9);
}

TEST(Chordae, CountAnchorsSidesRestLengthsAndRegions) {
  MitralGeometry g;
  SegmentationInputs in = mitral_inputs(g);
  json summary;
  ParticleSet set = generate_particles(
      in, config({{"spacing_mm", 0.6}, {"chordae", {{"particles", true}, {"strut_anterior", 2}}}}),
      "mitral_structural", nullptr, summary);
  const Body& c = set.body("chordae");
  const Body& b = set.body("leaflets");
  ASSERT_EQ(c.count, 158u);  // 156 marginal (paper) + 2 struts
  const auto lpos = body_positions(b);
  const auto& anc = c.at("anchor").ints;
  const auto& pid = c.at("papillary_id").ints;
  const auto& tip = c.at("papillary_tip").real;
  const auto& L0 = c.at("rest_length").real;
  const auto& reg = c.at("region").ints;
  const auto& strut = c.at("strut").ints;
  std::set<int> distinct(anc.begin(), anc.end());
  EXPECT_EQ(distinct.size(), c.count);
  size_t p1p2 = 0;
  for (size_t j = 0; j < c.count; ++j) {
    const Vec3 a = lpos[anc[j]];
    const int flags = b.at("flags").ints[anc[j]];
    EXPECT_TRUE(flags & kFlagChordAnchor);
    if (!strut[j]) {
      EXPECT_TRUE(flags & kFlagFreeEdge);
    }
    // Side: anchors with y > 0 lie towards the anterolateral commissure (+75 deg).
    if (std::abs(a.y()) > 2e-3) {
      EXPECT_EQ(pid[j], a.y() > 0 ? 0 : 1) << j;
    }
    const Vec3 t(tip[3 * j], tip[3 * j + 1], tip[3 * j + 2]);
    EXPECT_NEAR(L0[j], (t - a).norm(), 1e-12);
    EXPECT_EQ(reg[j], b.at("region").ints[anc[j]]);
    p1p2 += reg[j] == kRegionP1 || reg[j] == kRegionP2;
  }
  EXPECT_GT(p1p2, 30u);  // "the chords of P1-P2" are selectable by region
  ASSERT_TRUE(set.has("chordae_particles"));
  // Chord chains keep the contact distance from the leaflets.
  EXPECT_GE(smallest_distance(body_positions(set.body("chordae_particles")), lpos, 3e-3), 0.6e-3);
}

TEST(BadInput, CoarseSpacingMissingTipsAreOneLineErrors) {
  MitralGeometry g;
  SegmentationInputs in = mitral_inputs(g);
  json summary;
  try {
    generate_particles(in, config({{"spacing_mm", 4.0}}), "mitral_structural", nullptr, summary);
    FAIL() << "coarse spacing accepted";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("anterior_leaflet"), std::string::npos) << m;
    EXPECT_NE(m.find("too coarse"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos);
  }
  SegmentationInputs notips = mitral_inputs(g, false);
  try {
    generate_particles(notips, config({{"spacing_mm", 0.8}}), "mitral_structural", nullptr,
                       summary);
    FAIL() << "chordae without papillary tips accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("papillary_tips.anterolateral"), std::string::npos)
        << e.what();
  }
}
