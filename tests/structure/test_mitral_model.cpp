// The mitral model on the synthetic valve: pathologies as case options, loading waveforms,
// bad inputs named.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "synthetic_valve.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/core/units.hpp"
#include "valvesph/solver/integrator.hpp"
#include "valvesph/solver/run/checkpoint.hpp"
#include "valvesph/structure/layer_face_area.hpp"
#include "valvesph/structure/leaflet_columns.hpp"
#include "valvesph/structure/scenario.hpp"
#include "valvesph/structure/tlsph_deformation.hpp"

using namespace vsph;
using namespace vsph::structure;
using vsph::structure::testing::make_synthetic_valve;
using vsph::structure::testing::SyntheticValve;

namespace {

MitralOptions options(const json& j) {
  return options_from_config(schema()->load(j, "solver.structure"), 0.8, "open");
}

}  // namespace

TEST(MitralModel, PrimaryAndTraumaticMrChangeOnlyTheP1P2Chords) {
  const ParticleSet set = make_synthetic_valve({});
  const MitralModel healthy(set, options({}));
  const MitralModel primary(set, options({{"pathology", "primary_mr"}}));
  const MitralModel traumatic(set, options({{"pathology", "traumatic_mr"}}));
  size_t affected = 0;
  for (size_t c = 0; c < healthy.chords().size(); ++c) {
    const int r = healthy.chords()[c].region;
    const double K = healthy.chords()[c].stiffness;
    if (r == kRegionP1 || r == kRegionP2) {
      ++affected;
      EXPECT_NEAR(primary.chords()[c].stiffness, 0.8 * K, 1e-12);
      EXPECT_EQ(traumatic.chords()[c].stiffness, 0.0);
    } else {
      EXPECT_EQ(primary.chords()[c].stiffness, K);
      EXPECT_EQ(traumatic.chords()[c].stiffness, K);
    }
  }
  EXPECT_GT(affected, 5u);
}

TEST(MitralModel, SecondaryMrDilatesAnnulusAndMovesTips) {
  const ParticleSet set = make_synthetic_valve({});
  MitralModel m(set, options({{"pathology", "secondary_mr"},
                              {"annulus_dilation", 1.2},
                              {"pathology_ramp", 1e-4},
                              {"pathology_settle", 0.0},
                              {"papillary_amplitude_mm", 0.0},
                              {"papillary_apical_mm", 4.0},
                              {"papillary_lateral_mm", 2.0},
                              {"mass_scaling", 100.0}}));
  // the diseased geometry is reached in a preload that ends at the cycle start
  ASSERT_NEAR(m.preload(), 1e-4, 1e-15);
  ASSERT_NEAR(m.time(), -1e-4, 1e-15);
  const std::vector<Vec3> tips0 = m.papillary_tips(m.time());
  while (m.time() < m.cycle_start()) m.advance(m.cycle_start() - m.time());
  EXPECT_EQ(m.time(), m.cycle_start());
  const SolidBody& b = m.leaflets();
  for (size_t i = 0; i < b.size(); ++i)
    if (b.fixed[i]) {
      const double r0 = std::hypot(b.X[i].x(), b.X[i].y()), r = std::hypot(b.x[i].x(), b.x[i].y());
      EXPECT_NEAR(r / r0, 1.2, 1e-9);
      EXPECT_NEAR(b.x[i].z(), b.X[i].z(), 1e-12);
    }
  const std::vector<Vec3> tips = m.papillary_tips(m.time());
  EXPECT_NEAR(tips[0].z() - tips0[0].z(), 4e-3, 1e-9);  // apical (+z)
  EXPECT_NEAR(tips[0].y() - tips0[0].y(), 2e-3, 1e-9);  // lateral (away from axis)
  EXPECT_NEAR(tips[1].y() - tips0[1].y(), -2e-3, 1e-9);
}

TEST(MitralModel, PreloadIsUnloadedAndHoldsTheTips) {
  // secondary MR's preload: no transvalvular pressure and the papillary curve held at its
  // cycle-start value until the cycle starts; the other conditions have none
  const MitralOptions o = options_from_config(schema()->load(json{{"pathology", "secondary_mr"},
                                                                  {"papillary_apical_mm", 0.0},
                                                                  {"papillary_lateral_mm", 0.0}},
                                                             "solver.structure"),
                                              0.8, "closed");
  const ParticleSet set = make_synthetic_valve({});
  const MitralModel m(set, o);
  ASSERT_NEAR(m.preload(), 0.2, 1e-12);  // pathology_ramp 0.15 + pathology_settle 0.05
  ASSERT_NEAR(m.cycle_start(), 0.24, 1e-12);
  ASSERT_GT(std::abs(o.pressure(0.2)), 0.0);  // the curve is not zero before 0.24 s
  for (double t : {0.04, 0.2, 0.2399}) {
    EXPECT_EQ(m.transvalvular_pressure(t), 0.0) << t;
    for (int p = 0; p < 2; ++p)
      EXPECT_LT((m.papillary_tips(t)[p] - m.papillary_tips(0.24)[p]).norm(), 1e-15) << t;
  }
  EXPECT_GT(std::abs(m.transvalvular_pressure(0.3)), 0.0);
  // the preload is damped (dynamic relaxation), the cycle has the case's damping (0)
  MitralModel quick(set, options_from_config(schema()->load(json{{"pathology", "secondary_mr"},
                                                                 {"pathology_ramp", 2e-5},
                                                                 {"pathology_settle", 0.0},
                                                                 {"mass_scaling", 100.0}},
                                                            "solver.structure"),
                                             0.8, "closed"));
  quick.advance();
  EXPECT_EQ(quick.solid().damping, 200.0);
  while (quick.time() < quick.cycle_start()) quick.advance(quick.cycle_start() - quick.time());
  quick.advance();
  EXPECT_EQ(quick.solid().damping, 0.0);
  const MitralModel healthy(
      set, options_from_config(schema()->load(json::object(), "solver.structure"), 0.8, "closed"));
  EXPECT_EQ(healthy.preload(), 0.0);
  EXPECT_EQ(healthy.time(), healthy.cycle_start());
}

namespace {

MitralOptions secondary_preload(double remodel_interval, bool remodel_chords = true,
                                bool remodel_thickness = true) {
  return options({{"pathology", "secondary_mr"},
                  {"remodel_chords", remodel_chords},
                  {"remodel_thickness", remodel_thickness},
                  {"annulus_dilation", 1.2},
                  {"pathology_ramp", 0.004},
                  {"pathology_settle", 0.002},
                  {"papillary_amplitude_mm", 0.0},
                  {"papillary_apical_mm", 2.0},
                  {"papillary_lateral_mm", 1.0},
                  {"remodel_interval", remodel_interval},
                  {"mass_scaling", 100.0}});
}

void run_preload(MitralModel& m) {
  while (m.time() < m.cycle_start()) m.advance(m.cycle_start() - m.time());
}

double mean_stress_norm(const MitralModel& m) {
  const SolidBody& b = m.leaflets();
  double s = 0.0;
  for (size_t i = 0; i < b.size(); ++i) s += first_piola(m.solid().material, b.F[i]).norm();
  return s / double(b.size());
}

}  // namespace

TEST(MitralModel, RemodelledPreloadEndsStressFreeWithTheAnnulusDilated) {
  const ParticleSet set = make_synthetic_valve({});
  MitralModel elastic(set, secondary_preload(0.0)),
      remodelled(set, secondary_preload(0.001, true, false));
  run_preload(elastic);
  run_preload(remodelled);
  EXPECT_EQ(elastic.remodels(), 0);
  // one reset per 1 ms of the 6 ms preload and one at the cycle start
  EXPECT_GE(remodelled.remodels(), 6);
  EXPECT_LE(remodelled.remodels(), 8);
  const SolidBody &e = elastic.leaflets(), &r = remodelled.leaflets();
  // the elastic valve is stretched by the 20 % dilation; the remodelled one is its reference
  EXPECT_GT(mean_stress_norm(elastic), 1e4);
  EXPECT_LT(mean_stress_norm(remodelled), 1e-6 * mean_stress_norm(elastic));
  double V0 = 0.0, V = 0.0, m0 = 0.0, m = 0.0;
  for (size_t i = 0; i < r.size(); ++i) {
    EXPECT_EQ(r.X[i], r.x[i]);
    EXPECT_LT((r.F[i] - Mat3::Identity()).norm(), 1e-12);
    V0 += e.volume[i];
    V += r.volume[i];
    m0 += e.mass[i];
    m += r.mass[i];
    // the annulus is prescribed from the segmented shape, not from the remodelled reference
    if (r.fixed[i]) {
      EXPECT_NEAR(std::hypot(r.x[i].x(), r.x[i].y()) / std::hypot(e.X[i].x(), e.X[i].y()), 1.2,
                  1e-9);
      EXPECT_EQ(r.x[i], e.x[i]);
    }
  }
  EXPECT_EQ(m, m0);  // mass kept
  // V <- J V: the volume follows the stretched valve's (2.4 % larger in TL-SPH at this
  // dilation) within 1 %
  double VJ = 0.0;
  for (size_t i = 0; i < e.size(); ++i) VJ += e.volume[i] * e.F[i].determinant();
  EXPECT_NEAR(V / VJ, 1.0, 0.01);
  EXPECT_NE(r.area0, e.area0);  // the loaded face area follows Nanson's formula
  // the chords' rest lengths are the diseased geometry's (the segmented-phase rule)
  const std::vector<Vec3> tips = remodelled.papillary_tips(remodelled.time());
  for (size_t c = 0; c < remodelled.chords().size(); ++c) {
    const Chord& ch = remodelled.chords()[c];
    EXPECT_NEAR(ch.rest_length, (r.x[ch.anchor] - (tips[ch.papillary] + ch.tip_offset)).norm(),
                1e-15);
    EXPECT_NE(ch.rest_length, elastic.chords()[c].rest_length);
  }
}

// Thickness-keeping remodelling: the dilated leaflets that thin by 8 % on average (26 % at most)
// when only their shape is taken keep their segmented thickness instead, growing in volume and mass
// at the same density, and still start the cycle stress-free.
TEST(MitralModel, ThicknessKeepingRemodellingGrowsTheDilatedLeaflets) {
  const ParticleSet set = make_synthetic_valve({});
  MitralModel thin(set, secondary_preload(0.001, true, false)),
      grown(set, secondary_preload(0.001, true, true));
  run_preload(thin);
  run_preload(grown);
  const auto t = thin.remodel_thickness_ratio(), g = grown.remodel_thickness_ratio();
  std::cout << "thickness / segmented at the cycle start: thin " << t[0] << " " << t[1] << " "
            << t[2] << ", grown " << g[0] << " " << g[1] << " " << g[2] << "\n";
  EXPECT_LT(t[1], 0.95);
  EXPECT_LT(t[0], 0.8);
  EXPECT_NEAR(g[1], 1.0, 0.05);  // columns pushed out past t0 are not resorbed
  EXPECT_GT(g[0], 0.97);
  const SolidBody &a = thin.leaflets(), &b = grown.leaflets();
  double ma = 0.0, mb = 0.0, Va = 0.0, Vb = 0.0;
  for (size_t i = 0; i < b.size(); ++i) {
    EXPECT_LT((b.F[i] - Mat3::Identity()).norm(), 1e-12);
    ma += a.mass[i];
    mb += b.mass[i];
    Va += a.volume[i];
    Vb += b.volume[i];
  }
  EXPECT_GT(mb, 1.05 * ma);                       // grown tissue
  EXPECT_NEAR((mb / Vb) / (ma / Va), 1.0, 0.01);  // at the same density
  EXPECT_LT(mean_stress_norm(grown), 1e-6);
  // a single-layer sheet cannot keep a thickness: named, not ignored
  ParticleSet one = set;
  for (auto& k : one.body("leaflets").at("layer").ints) k = 0;
  EXPECT_THROW(MitralModel(one, secondary_preload(0.001)), vsph::Error);
  EXPECT_NO_THROW(MitralModel(one, secondary_preload(0.001, true, false)));
}

// Chords that keep their segmented length tether the remodelling leaflets: the anchors end
// nearer the displaced tips than when the chords remodel too, and the chords stay taut.
TEST(MitralModel, ChordsKeepingTheirLengthTetherTheRemodelledLeaflets) {
  const ParticleSet set = make_synthetic_valve({});
  const MitralModel segmented(set, secondary_preload(0.001, false));
  MitralModel follow(set, secondary_preload(0.001)), tether(set, secondary_preload(0.001, false));
  run_preload(follow);
  run_preload(tether);
  EXPECT_GE(tether.remodels(), 6);
  const std::vector<Vec3> tips = tether.papillary_tips(tether.time());
  double reach_follow = 0.0, reach_tether = 0.0;
  int taut = 0;
  const size_t nc = tether.chords().size();
  for (size_t c = 0; c < nc; ++c) {
    const Chord& ch = tether.chords()[c];
    EXPECT_EQ(ch.rest_length, segmented.chords()[c].rest_length);
    const Vec3 tip = tips[ch.papillary] + ch.tip_offset;
    const double L = (tether.leaflets().x[ch.anchor] - tip).norm();
    reach_tether += L;
    reach_follow += (follow.leaflets().x[ch.anchor] - tip).norm();
    taut += L > ch.slack * ch.rest_length ? 1 : 0;
  }
  EXPECT_LT(reach_tether, reach_follow - 0.1e-3 * double(nc));  // > 0.1 mm nearer on average
  EXPECT_GT(taut, int(nc) / 2);
}

// Chords that remodel follow the valve through the whole preload and pull on nothing there;
// tethering chords pull.
TEST(MitralModel, RemodellingChordsPullOnNothingInThePreload) {
  const ParticleSet set = make_synthetic_valve({});
  MitralModel follow(set, secondary_preload(0.001)), tether(set, secondary_preload(0.001, false));
  const auto pull = [](MitralModel& m) {
    double most = 0.0;
    while (m.time() < m.cycle_start()) {
      m.advance(m.cycle_start() - m.time());
      for (double f : m.chord_tension()) most = std::max(most, f);
    }
    return most;
  };
  EXPECT_EQ(pull(follow), 0.0);
  EXPECT_GT(pull(tether), 1e-3);  // N
}

// Chords pre-tensioned at the segmented phase (p < 1) carry nothing at the stress-free start
// and their full pre-tension once the pressure ramp is over.
TEST(MitralModel, PreTensionedChordsAreLoadedWithThePressure) {
  const ParticleSet set = make_synthetic_valve({});
  MitralModel m(set,
                options({{"chord_slack", 0.9}, {"pressure_ramp", 2e-4}, {"mass_scaling", 100.0}}));
  m.advance();
  for (double f : m.chord_tension()) EXPECT_LT(f, 1e-9);  // N
  while (m.time() < 2e-4) m.advance(2e-4 - m.time());
  m.advance();
  size_t pulling = 0;
  for (size_t c = 0; c < m.chords().size(); ++c) {
    const Chord& ch = m.chords()[c];
    // anchors moved little in 0.2 ms: the tension is close to K (1 - p) L0
    if (m.chord_tension()[c] > 0.5 * ch.stiffness * 0.1 * ch.rest_length) ++pulling;
  }
  EXPECT_EQ(pulling, m.chords().size());
}

// A chord's insertion is material: remodelling reweighs its particles by their new volumes
// but keeps who they are, however far the chord has pulled the anchor out of the sheet.
TEST(MitralModel, RemodellingKeepsTheChordInsertionsParticles) {
  const ParticleSet set = make_synthetic_valve({});
  MitralOptions o = secondary_preload(0.001, false);
  o.chord_insertion_radius = 1.1e-3;
  const MitralModel segmented(set, o);
  MitralModel tether(set, o);
  run_preload(tether);
  ASSERT_GE(tether.remodels(), 6);
  const SolidBody& b = tether.leaflets();
  size_t spread = 0;
  for (size_t c = 0; c < tether.chords().size(); ++c) {
    const ChordInsertion &now = tether.chord_insertions()[c],
                         &then = segmented.chord_insertions()[c];
    ASSERT_EQ(now.size(), then.size()) << "chord " << c;
    double vsum = 0.0, wsum = 0.0;
    for (const auto& [j, w] : now) vsum += b.volume[j];
    for (size_t k = 0; k < now.size(); ++k) {
      EXPECT_EQ(now[k].first, then[k].first);
      EXPECT_NEAR(now[k].second, b.volume[now[k].first] / vsum, 1e-15);
      wsum += now[k].second;
    }
    EXPECT_NEAR(wsum, 1.0, 1e-12);
    spread += now.size() > 1;
  }
  EXPECT_EQ(spread, tether.chords().size());
}

namespace {

// The valve as one model on the engine's System, as the mitral_structural scenario runs it.
struct ValveSystem {
  solver::System s;
  solver::TimeIntegrator integrator;
  MitralModel* m = nullptr;
  ValveSystem(const ParticleSet& set, const MitralOptions& o) {
    m = &MitralModel::add_to(s, set, o);
    integrator.setup(s);
  }
  void step() {
    integrator.step(s, s.time < m->cycle_start() ? m->cycle_start() - s.time : INFINITY);
  }
};

}  // namespace

TEST(MitralModel, OnTheSystemStepsAsItsOwnStepAndResumesBitIdentically) {
  const ParticleSet set = make_synthetic_valve({});
  MitralModel alone(set, secondary_preload(0.001));
  run_preload(alone);
  ValveSystem a(set, secondary_preload(0.001));
  while (a.s.time < a.m->cycle_start()) a.step();
  ASSERT_GT(a.m->remodels(), 0);
  for (int k = 0; k < 3; ++k) {
    a.step();
    alone.advance();
  }
  const fs::path cp = fs::temp_directory_path() / "valvesph_mitral_system_checkpoint.h5";
  a.m->before_write(a.s);
  solver::write_checkpoint(cp, a.s, json::object());
  ValveSystem b(set, secondary_preload(0.001));
  solver::read_checkpoint(cp, b.s);
  fs::remove(cp);
  EXPECT_EQ(b.m->remodels(), a.m->remodels());
  EXPECT_EQ(b.s.time, a.s.time);
  for (int k = 0; k < 20; ++k) {
    a.step();
    b.step();
    alone.advance();
  }
  EXPECT_EQ(a.s.time, b.s.time);
  EXPECT_EQ(a.m->time(), alone.time());
  const double* x = b.s.store.real("position");
  for (size_t i = 0; i < a.m->leaflets().size(); ++i) {
    ASSERT_EQ(a.m->leaflets().x[i], b.m->leaflets().x[i]) << i;
    ASSERT_EQ(a.m->leaflets().X[i], b.m->leaflets().X[i]) << i;
    ASSERT_EQ(a.m->leaflets().x[i], alone.leaflets().x[i]) << i;
    ASSERT_EQ(Vec3(x[3 * i], x[3 * i + 1], x[3 * i + 2]), b.m->leaflets().x[i]) << i;
  }
  // remodelling belongs to the secondary MR preload
  EXPECT_THROW(MitralModel(set, options({{"remodel_interval", 0.001}})), vsph::Error);
}

TEST(MitralModel, ClosedPhaseStartKeepsTheSegmentedTips) {
  // A closed segmentation starts at 0.3 T, where the default papillary curve has already moved
  // the tips ~1.5 mm towards the annulus: the segmented tips are that phase's tips, so the
  // model must start from them and move them only by the waveform's change since then.
  const ParticleSet set = make_synthetic_valve({});
  const MitralOptions o =
      options_from_config(schema()->load(json::object(), "solver.structure"), 0.8, "closed");
  ASSERT_NEAR(o.start_time, 0.24, 1e-12);
  ASSERT_GT(o.papillary(o.start_time), 1e-3);
  const MitralModel m(set, o);
  const json& seg = set.attributes["papillary_tips"];
  const std::vector<Vec3> at0 = m.papillary_tips(m.time());
  const std::vector<Vec3> later = m.papillary_tips(0.36);
  const double moved = o.papillary(0.36) - o.papillary(o.start_time);
  for (int p = 0; p < 2; ++p) {
    const Vec3 tip(seg[p][0].get<double>(), seg[p][1].get<double>(), seg[p][2].get<double>());
    EXPECT_LT((at0[p] - tip).norm(), 1e-15) << "tip " << p;
    EXPECT_LT((later[p] - (tip - moved * Vec3::UnitZ())).norm(), 1e-15) << "tip " << p;
  }
  // an open segmentation starts at 0, where the curve is 0: its tips are unchanged too
  const MitralModel open(set, options({}));
  for (int p = 0; p < 2; ++p)
    EXPECT_LT((open.papillary_tips(0.0)[p] - at0[p]).norm(), 1e-15) << "open tip " << p;
}

namespace {

// The synthetic valve stacks its 3 layers dp apart (V = dp^3, face area dp^2); this squeezes
// them to `gap` apart (V = dp^2 gap), as the particle stage makes a 1 mm leaflet of 3 layers at
// a spacing above 0.5 mm.
void squeeze_layers(ParticleSet& set, double dp, double gap) {
  Body& L = set.body("leaflets");
  for (size_t i = 0; i < L.count; ++i) {
    const int k = L.at("layer").ints[i];
    for (int a = 0; a < 3; ++a) {
      const double shift = (1 - k) * (gap - dp) * L.at("normal").real[3 * i + a];
      L.at("position").real[3 * i + a] += shift;
      L.at("reference_position").real[3 * i + a] += shift;
    }
    L.at("volume").real[i] = dp * dp * gap;
  }
}

}  // namespace

TEST(MitralModel, PressureAreaIsTheColumnFaceAreaWhateverTheLayerSpacing) {
  // Squeezed to 0.4 dp apart (V = 0.4 dp^3, as at dp = 0.83 mm), each particle still stands
  // for dp^2 of leaflet face; V / dp would be 0.4 dp^2.
  ParticleSet set = make_synthetic_valve({});
  const double dp = 0.5e-3;
  squeeze_layers(set, dp, 0.4 * dp);
  const MitralModel m(set, options({}));
  const SolidBody& b = m.leaflets();
  size_t loaded = 0;
  for (size_t i = 0; i < b.size(); ++i) {
    EXPECT_NEAR(b.area0[i] / (dp * dp), 1.0, 1e-9) << "particle " << i;
    loaded += b.loaded[i];
  }
  EXPECT_GT(loaded, 100u);
  // one layer: no layer distance, the in-plane spacing stands in
  const std::vector<double> one =
      layer_face_areas({Vec3::Zero(), Vec3(dp, 0, 0)}, {2e-10, 2e-10}, {0, 0}, {0, 0}, dp, 2 * dp);
  EXPECT_NEAR(one[0], 2e-10 / dp, 1e-20);
}

TEST(MitralModel, LeafletColumnsFollowTheParticleStageOrder) {
  // two sheets of two 3-layer columns, layer 0 first, 0.5 mm apart through a 1.5 mm thickness
  const std::vector<int32_t> layer{0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2},
      sheet{0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1};
  const LeafletColumns c = leaflet_columns(layer, sheet);
  EXPECT_EQ(c.layers, 3);
  EXPECT_EQ(c.first, (std::vector<int32_t>{0, 3, 6, 9}));
  std::vector<Vec3> x{Vec3(0, 0, 0), Vec3(0.3e-3, 0, 0.4e-3), Vec3(0.6e-3, 0, 0.8e-3)};
  EXPECT_NEAR(column_thickness(x, 0, 3), 1.5e-3, 1e-15);
  // out of order, or a column across two sheets: not columns
  std::vector<int32_t> swapped = layer;
  std::swap(swapped[3], swapped[4]);
  EXPECT_EQ(leaflet_columns(swapped, sheet).layers, 0);
  std::vector<int32_t> split = sheet;
  split[4] = 1;
  EXPECT_EQ(leaflet_columns(layer, split).layers, 0);
  EXPECT_EQ(leaflet_columns({0, 0, 0}, {0, 0, 0}).layers, 0);
}

TEST(MitralModel, DefaultWaveformsAndCsv) {
  const MitralOptions o = options({});
  const double mmhg = units::kMmHg;
  EXPECT_LT(o.pressure(0.05), 0.0);                 // diastole: LA above LV
  EXPECT_NEAR(o.pressure(0.32), 110 * mmhg, 1e-6);  // mid-systole peak
  EXPECT_LT(o.pressure(0.6), 0.0);                  // reopened at 70 % of 0.8 s... (0.75)
  EXPECT_NEAR(o.papillary(0.36), 3e-3, 1e-12);
  const auto dir = std::filesystem::temp_directory_path() / "vsph_struct_wave";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "p.csv") << "time_s,dp_mmHg\n0,0\n0.4,100\n0.8,0\n";
  const MitralOptions c = options({{"pressure_csv", (dir / "p.csv").string()}});
  EXPECT_NEAR(c.pressure(0.2), 50 * mmhg, 1e-9);
  std::ofstream(dir / "bad.csv") << "t,v\n0,0\n0.9,1\n";
  EXPECT_THROW(options({{"pressure_csv", (dir / "bad.csv").string()}}), Error);
  std::filesystem::remove_all(dir);
}

TEST(MitralModel, BadInputsAreNamed) {
  ParticleSet set = make_synthetic_valve({});
  set.body("chordae").at("anchor").ints[0] = 999999;
  try {
    MitralModel m(set, options({}));
    FAIL() << "accepted a bad anchor";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("anchor"), std::string::npos) << e.what();
  }
  ParticleSet close = make_synthetic_valve({.half_span_deg = 89.9});  // leaflets touching
  EXPECT_THROW(MitralModel(close, options({})), Error);
  EXPECT_THROW(schema()->load(json{{"pathology", "unknown"}}, "solver.structure"), Error);
  EXPECT_THROW(schema()->load(json{{"poisson_ratio", 0.5}}, "solver.structure"), Error);
}

TEST(MitralModel, EachBoundParameterDefaultsAsItsOptionsField) {
  // Declared once: the schema's defaults (in SI) are what a default MitralOptions holds.
  const std::vector<std::string> drift = options_binding().differing_defaults(MitralOptions{});
  EXPECT_TRUE(drift.empty()) << "schema and MitralOptions disagree on " << drift.front();
  // A changed field is found (the comparison is not vacuous).
  MitralOptions o;
  o.material.youngs_modulus *= 2.0;
  o.chordae_contact = false;
  EXPECT_EQ(options_binding().differing_defaults(o),
            (std::vector<std::string>{"youngs_modulus", "chordae_contact"}));
  // Each bound value reaches its field in SI.
  const MitralOptions r = options_from_config(
      schema()->load(json{{"youngs_modulus", 2.0}, {"papillary_apical_mm", 7.0}}, "s"), 0.8,
      "open");
  EXPECT_DOUBLE_EQ(r.material.youngs_modulus, 2.0e6);
  EXPECT_DOUBLE_EQ(r.papillary_apical, 7.0e-3);
}

TEST(MitralModel, ExampleCaseSectionsLoad) {
  for (const char* ex : {"mitral_phantom", "mitral_008"}) {
    const json j =
        read_json_file(std::string(VALVESPH_SOURCE_DIR) + "/examples/" + ex + "/case.json");
    ASSERT_TRUE(j.contains("solver") && j["solver"].contains("structure")) << ex;
    const Config c = schema()->load(j["solver"]["structure"], "solver.structure");
    EXPECT_EQ(c.string("pathology"), "healthy") << ex;
  }
}

TEST(MitralModel, UnloadedValveStaysAtRestWithLayersCloserThanTheSpacing) {
  // Layers 0.25 dp apart are stiffer through the thickness than the in-plane spacing suggests:
  // a step from the smoothing length alone (cfl h / c = 1.56 d_min / c here) let round-off
  // grow into ~100 kPa of stress noise in 2 ms on the 1 mm phantom (1.26 d_min / c). The step
  // must follow the closest particles.
  ParticleSet set = make_synthetic_valve({});
  const double dp = 0.5e-3;
  squeeze_layers(set, dp, 0.25 * dp);
  MitralModel m(set, options({{"peak_pressure", 0.0},
                              {"papillary_amplitude_mm", 0.0},
                              {"leaflet_contact", false},
                              {"self_contact", false},
                              {"chordae_contact", false},
                              {"mass_scaling", 100.0}}));
  for (int k = 0; k < 300; ++k) m.advance();
  EXPECT_LT(max_speed(m.leaflets()), 1e-6) << "after 300 steps, t = " << m.time() << " s";
}
