// Mitral measurements from label maps perturbed as a network or a hurried user would leave
// them (label_noise.hpp), on the phantom and on the shared 008 valve: the measurements'
// drift with the perturbation's strength, and the mid-surface quality checks.
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>

#include "../shared_data.hpp"
#include "closed_valve.hpp"
#include "label_noise.hpp"
#include "seg_test_util.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/phantom/phantoms.hpp"
#include "valvesph/segmentation/mitral.hpp"
#include "valvesph/segmentation/mitral_quality.hpp"

using namespace segtest;
using namespace vsph::seg;

namespace {

LabelGrid phantom_grid() {
  auto ph = vsph::phantom::make_mitral(vsph::phantom::mitral_schema()->load(json::object(), "p"));
  LabelGrid g;
  g.size = ph.volume.size;
  g.spacing.setConstant(ph.volume.spacing_mm);
  g.origin = ph.volume.origin_mm;
  g.labels.assign(ph.volume.labels.begin(), ph.volume.labels.end());
  g.source = "phantom";
  return g;
}

MitralResult analyse(const LabelGrid& g, const std::string& phase, bool stop = false) {
  MitralOptions o;
  o.phase = phase;
  o.quality_stop = stop;
  return analyse_mitral(g, MitralLabels{}, o, MitralExtras{});
}

double value(const MitralResult& R, const std::string& k) {
  return R.measurements.at(k).at("value").get<double>();
}

double dice(const LabelGrid& a, const LabelGrid& b, int32_t l) {
  size_t both = 0, na = 0, nb = 0;
  for (size_t q = 0; q < a.count(); ++q) {
    na += a.labels[q] == l, nb += b.labels[q] == l;
    both += a.labels[q] == l && b.labels[q] == l;
  }
  return 2.0 * both / (na + nb);
}

const char* kMeasured[] = {"anterior_leaflet_area",   "posterior_leaflet_area",
                           "anterior_leaflet_length", "posterior_leaflet_length",
                           "annulus_ap_diameter",     "annulus_commissural_width",
                           "annular_height"};

struct Perturbation {
  std::string name;
  std::function<LabelGrid(const LabelGrid&, int)> apply;  // strength 1, 2, 3
};

std::vector<Perturbation> perturbations() {
  return {
      {"boundary noise p=0.1/0.2/0.3",
       [](const LabelGrid& g, int s) { return boundary_noise(g, 0.1 * s, 7); }},
      {"islands 10/30/60",
       [](const LabelGrid& g, int s) { return islands(g, s * (s + 1) * 5, 7); }},
      {"bridges 2/5/10",
       [](const LabelGrid& g, int s) { return bridges(g, s == 1 ? 2 : 5 * (s - 1), 7); }},
      {"holes 10/30/60", [](const LabelGrid& g, int s) { return holes(g, s * (s + 1) * 5, 7); }},
      {"bleed 1/2/4 mm", [](const LabelGrid& g, int s) { return bleed(g, s == 3 ? 4.0 : s); }}};
}

// Drift of each measurement against the clean labels (lengths in mm, the others relative), per
// perturbation and strength; printed as the table in docs/validation.md. Returns
// [perturbation][strength][measurement].
std::vector<std::vector<std::vector<double>>> drift_table(const LabelGrid& g,
                                                          const std::string& phase,
                                                          const std::string& what) {
  const MitralResult clean = analyse(g, phase);
  std::vector<std::vector<std::vector<double>>> out;
  std::printf("%s, clean:", what.c_str());
  for (const char* k : kMeasured) std::printf(" %s %.2f", k, value(clean, k));
  std::printf("\n");
  for (const auto& p : perturbations()) {
    out.emplace_back();
    for (int s = 1; s <= 3; ++s) {
      const LabelGrid noisy = p.apply(g, s);
      const MitralResult R = analyse(noisy, phase);
      out.back().emplace_back();
      std::printf("  %-28s %d: Dice %.2f %.2f |", p.name.c_str(), s, dice(g, noisy, 2),
                  dice(g, noisy, 3));
      for (const char* k : kMeasured) {
        const bool length = std::string(k).find("length") != std::string::npos;
        out.back().back().push_back(length ? value(R, k) - value(clean, k)
                                           : value(R, k) / value(clean, k) - 1);
        std::printf(length ? " %+.2f mm" : " %+.1f%%",
                    (length ? 1 : 100) * out.back().back().back());
      }
      std::printf(" | outside %.3f unused %.3f\n",
                  R.quality["anterior"]["outside_fraction"].get<double>(),
                  R.quality["anterior"]["unused_fraction"].get<double>());
    }
  }
  return out;
}

}  // namespace

// Bounds. Mildest strength (about one voxel, 0.5 mm, of change on 2 mm thick leaflets):
// areas 10 %; lengths 1.5 mm (the free edge ends on a 1 mm chart row, plus a voxel); annulus
// 5 % (its label is not perturbed). Every strength: areas 25 %, lengths 5 mm (the prediction
// of 008 gave +52 % and -11.7 mm with the old chart).
static void expect_bounded(const std::vector<std::vector<std::vector<double>>>& t) {
  for (size_t p = 0; p < t.size(); ++p)
    for (int s = 0; s < 3; ++s)
      for (size_t k = 0; k < std::size(kMeasured); ++k) {
        const bool length = std::string(kMeasured[k]).find("length") != std::string::npos;
        const double bound = length ? (s ? 5.0 : 1.5) : (k < 2 ? (s ? 0.25 : 0.10) : 0.05);
        EXPECT_LT(std::abs(t[p][s][k]), bound)
            << perturbations()[p].name << " strength " << s + 1 << " " << kMeasured[k];
      }
}

// The phantom (open valve) at three strengths of each perturbation.
TEST(MitralNoisyLabels, PhantomDriftBounded) {
  expect_bounded(drift_table(phantom_grid(), "open", "phantom"));
}

// A closed valve whose anterior leaflet runs 12 mm past the valve centre (the 008 prediction's
// anterior ran 11 mm past it, past the old fixed chart axis): its central length within
// 1.5 mm (a 1 mm chart row plus the annulus tube's 1 mm radius, where the sheet starts inside
// the tube), its area within 10 % (the label's own sheet: with the 1 mm it runs on past the
// free edge), and no quality stop. The old chart gave a fan over the
// orifice here.
TEST(MitralNoisyLabels, ClosedLeafletPastTheCentre) {
  const ClosedValve cv = closed_valve();
  const MitralResult R = analyse(cv.grid, "closed", true);
  std::printf(
      "closed valve: anterior length %.2f mm (sheet %.2f), area %.1f mm2 (sheet %.1f); "
      "quality %s\n",
      value(R, "anterior_leaflet_length"), cv.anterior_length, value(R, "anterior_leaflet_area"),
      cv.anterior_area, R.quality.dump().c_str());
  EXPECT_NEAR(value(R, "anterior_leaflet_length"), cv.anterior_length, 1.5);
  EXPECT_NEAR(value(R, "anterior_leaflet_area") / cv.anterior_area, 1.0, 0.10);
}

// A mid-surface spread over the orifice (a disc spanning the annulus in place of the anterior
// leaflet), a middle cut short (central length a tenth of the true one), a surface on the
// other leaflet's and a label partly off the surface (a large island) are each stopped, with
// the number in the message.
TEST(MitralNoisyLabels, QualityChecksStopBadSurfaces) {
  const LabelGrid g = phantom_grid();
  MitralResult R = analyse(g, "open", true);
  const json clean = R.quality;
  for (const char* l : {"anterior", "posterior"}) {
    EXPECT_LT(clean[l]["outside_fraction"].get<double>(), 0.05) << l;
    EXPECT_LT(clean[l]["unused_fraction"].get<double>(), 0.05) << l;
    EXPECT_LT(clean[l]["length_ratio"].get<double>(), 1.0) << l;
  }
  const PlaneFrame plane = fit_plane(voxels_of(g, 1));
  const double thick = 1.0, la = value(R, "anterior_leaflet_length");
  auto quality = [&](const LeafletSurface& L, double central) {
    return leaflet_quality(g, 2, 1, R.annulus, L, plane, 0.45 * value(R, "annulus_circumference"),
                           central, R.posterior.mesh, thick);
  };
  const LeafletQuality good = quality(R.anterior, la);
  LeafletSurface fan = R.anterior;  // a disc over the whole orifice
  fan.mesh = disc_mesh(0, 25, 64, 25);
  for (auto& p : fan.mesh.points) p = plane.centre + p.x() * plane.e1 + p.y() * plane.e2;
  const LeafletQuality over = quality(fan, la);
  std::printf("outside fraction: leaflet %.3f, disc over the orifice %.3f\n", good.outside_fraction,
              over.outside_fraction);
  EXPECT_GT(over.outside_fraction, 0.2);
  auto stops = [&](const LeafletQuality& a, const std::string& what) {
    try {
      check_mitral_quality("valve.nii.gz", a, good, thick, true);
    } catch (const vsph::Error& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("valve.nii.gz: anterior"), std::string::npos);
      return true;
    }
    return false;
  };
  EXPECT_FALSE(stops(good, ""));
  EXPECT_TRUE(stops(over, "outside the label's own projection"));
  EXPECT_NO_THROW(check_mitral_quality("valve.nii.gz", over, good, thick, false));  // warn mode
  const LeafletQuality cut = quality(R.anterior, 0.1 * la);
  EXPECT_GT(cut.length_ratio, 1.5);
  EXPECT_TRUE(stops(cut, "over its central length"));
  // A surface lying on the other leaflet's (here: on itself).
  const LeafletQuality on =
      leaflet_quality(g, 2, 1, R.annulus, R.anterior, plane,
                      0.45 * value(R, "annulus_circumference"), la, R.anterior.mesh, thick);
  EXPECT_GT(on.near_other_fraction, 0.99);
  EXPECT_LT(good.near_other_fraction, 0.10);
  EXPECT_TRUE(stops(on, "lie on the other leaflet's mid-surface"));
  // An island of anterior label, away from the annulus, holding 30 % of the anterior's voxels.
  LabelGrid big = g;
  const size_t na = big.count_label(2);
  const Eigen::Vector3d far = plane.centre + 18.0 * plane.normal;
  for (double r = 1; big.count_label(2) < 1.3 * na; r += 0.5) paint_ball(big, far, r, 2);
  try {
    analyse(big, "open", true);
    ADD_FAILURE() << "a label 23 % off its mid-surface was not stopped";
  } catch (const vsph::Error& e) {
    EXPECT_NE(std::string(e.what()).find("are not in the mid-surface"), std::string::npos)
        << e.what();
  }
}

// The shared 008 valve (closed), from its manual labels, at three strengths of each
// perturbation; bounds as on the phantom.
TEST(MitralNoisyLabels, Valve008DriftBounded) {
  VALVESPH_NEED_SHARED(shared("mitral/mv_3dtee_008_gt.nii.gz"));
  expect_bounded(
      drift_table(read_label_map(shared("mitral/mv_3dtee_008_gt.nii.gz")), "closed", "008"));
}
