// Leaflet separation check on lattices with known distances: parallel sheets, sheets that
// cross, a sheet folded onto itself, and chords beside and through a sheet.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "valvesph/core/check.hpp"
#include "valvesph/metrics/separation.hpp"

using namespace vsph::metrics;

namespace {

constexpr double kS = 0.5e-3;  // spacing
const SeparationParams kP{kS, 3 * kS, 2 * kS, 0.5};

// An n x n sheet in the plane z = 0 (leaflet `id`), rotated by `tilt` about the x axis.
void add_sheet(SeparationInput& in, int id, int n, double z0, double tilt = 0.0) {
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double y = (j - 0.5 * (n - 1)) * kS;
      Vec3 p((i - 0.5 * (n - 1)) * kS, y * std::cos(tilt), z0 + y * std::sin(tilt));
      in.x.push_back(p);
      in.x_ref.push_back(p + Vec3(0, 0, 1.0 * id));  // leaflets far apart in the reference
      in.leaflet.push_back(id);
    }
}

}  // namespace

TEST(Separation, PointSegmentDistance) {
  const Vec3 a(0, 0, 0), b(1, 0, 0);
  EXPECT_DOUBLE_EQ(point_segment_distance(Vec3(0.5, 2, 0), a, b), 2.0);
  EXPECT_DOUBLE_EQ(point_segment_distance(Vec3(-3, 4, 0), a, b), 5.0);  // beyond the end a
  EXPECT_DOUBLE_EQ(point_segment_distance(Vec3(1, 1, 1), a, a), std::sqrt(3.0));
}

TEST(Separation, ParallelLeafletsAtTheirDistance) {
  for (double d : {0.7 * kS, 0.3 * kS}) {
    SeparationInput in;
    add_sheet(in, 0, 8, 0.0);
    add_sheet(in, 1, 8, d);
    Separation s = separation(in, kP);
    EXPECT_NEAR(s.leaflets, d, 1e-12);
    // inside: closer than half the contact distance; every particle of both sheets then
    EXPECT_EQ(s.leaflets_inside, d < 0.5 * kS ? 128u : 0u);
    EXPECT_DOUBLE_EQ(s.self, kP.search);  // flat sheets: only neighbours come close
    EXPECT_EQ(s.self_inside, 0u);
  }
  // the second sheet prescribed (annulus): leaflets meet there, nothing is counted
  SeparationInput in;
  add_sheet(in, 0, 8, 0.0);
  add_sheet(in, 1, 8, 0.3 * kS);
  in.fixed.assign(128, 0);
  std::fill(in.fixed.begin() + 64, in.fixed.end(), 1);
  EXPECT_DOUBLE_EQ(separation(in, kP).leaflets, kP.search);
}

TEST(Separation, SheetsThatCrossAreInside) {
  SeparationInput in;
  add_sheet(in, 0, 12, 0.0);
  add_sheet(in, 1, 12, 0.0, 0.5);  // tilted through the first along the line y = 0
  Separation s = separation(in, kP);
  EXPECT_LT(s.leaflets, 0.3 * kS);
  EXPECT_GT(s.leaflets_inside, 12u);  // at least a row along the crossing line
  // far from the crossing they are apart: not every particle is inside
  EXPECT_LT(s.leaflets_inside, 100u);
}

TEST(Separation, FoldedLeafletTouchesItself) {
  // one leaflet whose two halves lie 0.4 spacing apart now but far apart in the reference
  SeparationInput in;
  add_sheet(in, 0, 6, 0.0);
  add_sheet(in, 1, 6, 0.4 * kS);
  for (int& l : in.leaflet) l = 0;
  Separation s = separation(in, kP);
  EXPECT_NEAR(s.self, 0.4 * kS, 1e-12);
  EXPECT_EQ(s.self_inside, 72u);
  EXPECT_DOUBLE_EQ(s.leaflets, kP.search);
  // the same halves as reference neighbours (closer than the exclusion): not counted
  in.x_ref = in.x;
  s = separation(in, kP);
  EXPECT_DOUBLE_EQ(s.self, kP.search);
}

TEST(Separation, ChordBesideAndThroughASheet) {
  SeparationInput in;
  add_sheet(in, 0, 11, 0.0);  // particle 60 is the centre (0, 0, 0)
  // a chord hanging from the centre particle straight down: only its insertion is near
  in.chord_anchor = {60};
  in.chord_tip = {Vec3(0, 0, -20e-3)};
  Separation s = separation(in, kP);
  EXPECT_DOUBLE_EQ(s.chords, kP.search);
  EXPECT_EQ(s.chords_inside, 0u);
  // a second leaflet 3 mm above; a chord from its corner (particle 121, (-0.5, -0.5, 3) mm)
  // running level beside it stays clear of both sheets
  add_sheet(in, 1, 3, 3e-3);
  in.chord_anchor = {121};
  in.chord_tip = {Vec3(10e-3, -0.5e-3, 3e-3)};
  s = separation(in, kP);
  EXPECT_DOUBLE_EQ(s.chords, kP.search);
  // from that corner through the first sheet at its centre particle to a tip below it
  in.chord_tip = {Vec3(0.5e-3, 0.5e-3, -3e-3)};
  s = separation(in, kP);
  EXPECT_NEAR(s.chords, 0.0, 1e-12);
  EXPECT_GE(s.chords_inside, 1u);
  EXPECT_LE(s.chords_inside, 5u);  // the centre and, at most, its four lattice neighbours
}

TEST(Separation, BadInputIsNamed) {
  SeparationInput in;
  add_sheet(in, 0, 3, 0.0);
  in.chord_anchor = {99};
  in.chord_tip = {Vec3::Zero()};
  EXPECT_THROW(separation(in, kP), vsph::Error);
  in.chord_anchor = {0};
  SeparationParams bad = kP;
  bad.search = 0.5 * kS;
  EXPECT_THROW(separation(in, bad), vsph::Error);
  in.leaflet.pop_back();
  EXPECT_THROW(separation(in, kP), vsph::Error);
}
