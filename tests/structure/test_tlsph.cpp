// Total-Lagrangian SPH terms alone: exact affine F, conservation, rigid rotation, hourglass,
// normals, pressure load, chord springs, one contact collision.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "structure_fixtures.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/structure/artificial_viscosity_monaghan.hpp"
#include "valvesph/structure/chordae_springs.hpp"
#include "valvesph/structure/contact_wang.hpp"
#include "valvesph/structure/hourglass_ganzenmueller.hpp"
#include "valvesph/structure/pair_simd.hpp"
#include "valvesph/structure/pressure_load.hpp"
#include "valvesph/structure/surface_normals.hpp"
#include "valvesph/structure/tlsph_deformation.hpp"
#include "valvesph/structure/tlsph_reference.hpp"
#include "valvesph/structure/tlsph_stress_force.hpp"

using namespace vsph::structure;
using vsph::structure::testing::add_box;

namespace {

constexpr double kDp = 1e-3;

SolidBody block(WendlandC2& k) {
  SolidBody b;
  add_box(b, Vec3::Zero(), 6, 5, 4, kDp, 1100.0);
  k = WendlandC2(1.3 * kDp);
  build_reference(b, k);
  return b;
}

Mat3 sample_A() {
  Mat3 A;
  A << 1.05, 0.1, 0.0, -0.02, 0.97, 0.03, 0.01, 0.0, 1.1;
  return A;
}

}  // namespace

TEST(TLSPH, ReferenceGradientIsExactForAffineMotion) {
  WendlandC2 k;
  SolidBody b = block(k);
  const Mat3 A = sample_A();
  for (size_t i = 0; i < b.size(); ++i) b.x[i] = A * b.X[i] + Vec3(0.3, -0.1, 0.2);
  const NeoHookean m;
  update_deformation(b, m);
  // and the stress and cofactor behind the stored PB, CB are the law's (P = alpha F + beta
  // cof F there), recomputed from F by first_piola and cofactor to the same bits
  const Mat3 P = m.first_piola(A), cof = A.determinant() * A.inverse().transpose();
  for (size_t i = 0; i < b.size(); ++i) {
    EXPECT_LT((b.F[i] - A).norm(), 1e-10) << i;
    const Mat3 Pi = first_piola(m, b.F[i]), Ci = cofactor(b.F[i]);
    EXPECT_LT((Pi - P).norm(), 1e-8 * P.norm()) << i;
    EXPECT_LT((Ci - cof).norm(), 1e-9) << i;
    EXPECT_LT((simd::matrix(b.PB[i]) - Pi * b.BinvT[i]).norm(), 1e-12 * P.norm()) << i;
    EXPECT_LT((simd::matrix(b.CB[i]) - Ci * b.BinvT[i]).norm(), 1e-12) << i;
  }
}

TEST(TLSPH, StressForceConservesMomentumAndIsZeroForRigidRotation) {
  WendlandC2 k;
  SolidBody b = block(k);
  // a non-uniform deformation: forces sum to zero and have no net moment
  for (size_t i = 0; i < b.size(); ++i) {
    const Vec3& X = b.X[i];
    b.x[i] = X + 0.2 * kDp *
                     Vec3(std::sin(0.9 * X.y() / kDp), X.x() * X.z() / (kDp * kDp) * 0.05,
                          0.2 * std::cos(0.7 * X.x() / kDp));
  }
  NeoHookean m;
  update_deformation(b, m);
  add_stress_force(b);
  Vec3 f = Vec3::Zero(), moment = Vec3::Zero();
  double scale = 0.0;
  for (size_t i = 0; i < b.size(); ++i) {
    f += b.force[i];
    moment += b.x[i].cross(b.force[i]);
    scale += b.force[i].norm();
  }
  EXPECT_LT(f.norm(), 1e-10 * scale);
  EXPECT_LT(moment.norm(), 1e-10 * scale * 0.01);

  const Mat3 Q = Eigen::AngleAxisd(1.1, Vec3(0.3, -1, 0.5).normalized()).toRotationMatrix();
  for (size_t i = 0; i < b.size(); ++i) b.x[i] = Q * b.X[i];
  std::fill(b.force.begin(), b.force.end(), Vec3::Zero());
  update_deformation(b, m);
  add_stress_force(b);
  add_hourglass_control(b, 5.0, m.youngs_modulus);
  for (size_t i = 0; i < b.size(); ++i) EXPECT_LT(b.force[i].norm(), 1e-6) << i;
}

TEST(TLSPH, HourglassForceVanishesForAffineAndResistsZeroEnergyMode) {
  WendlandC2 k;
  SolidBody b = block(k);
  const Mat3 A = sample_A();
  for (size_t i = 0; i < b.size(); ++i) b.x[i] = A * b.X[i];
  update_deformation(b, NeoHookean{});
  add_hourglass_control(b, 5.0, 1.5e6);
  for (size_t i = 0; i < b.size(); ++i) EXPECT_LT(b.force[i].norm(), 1e-8) << i;
  // checkerboard displacement of one particle: hourglass force pulls it back
  const size_t c = 2 + 6 * (2 + 5 * 2);
  std::fill(b.force.begin(), b.force.end(), Vec3::Zero());
  for (size_t i = 0; i < b.size(); ++i) b.x[i] = b.X[i];
  b.x[c] += Vec3(0.1 * kDp, 0, 0);
  update_deformation(b, NeoHookean{});
  add_hourglass_control(b, 5.0, 1.5e6);
  EXPECT_LT(b.force[c].x(), 0.0);
}

TEST(TLSPH, ArtificialViscosityOpposesCompressionOnly) {
  WendlandC2 k;
  SolidBody b = block(k);
  ArtificialViscosity av{1.0, 0.0, k.h, 50.0, 1100.0};
  for (size_t i = 0; i < b.size(); ++i) b.v[i] = Vec3(-100.0 * b.X[i].x(), 0, 0);  // converging
  update_deformation(b, NeoHookean{});
  add_artificial_viscosity(b, av);
  double work = 0.0;
  Vec3 f = Vec3::Zero();
  for (size_t i = 0; i < b.size(); ++i) {
    work += b.force[i].dot(b.v[i]);
    f += b.force[i];
  }
  EXPECT_LT(work, 0.0);  // dissipative
  EXPECT_LT(f.norm(), 1e-9);
  std::fill(b.force.begin(), b.force.end(), Vec3::Zero());
  for (size_t i = 0; i < b.size(); ++i) b.v[i] = -b.v[i];  // expanding: no viscosity
  add_artificial_viscosity(b, av);
  for (size_t i = 0; i < b.size(); ++i) EXPECT_EQ(b.force[i].norm(), 0.0);
}

// The per-step loops (SIMD registers, corrections factored out of the pair sums) against the
// textbook per-pair form of eq. (2) with the stored corrected gradients g_ij, g_ji, on a
// non-uniform deformation and velocity, with and without periodic images: equal to round-off
// (1e-12 of the largest force: the two differ only in the order of the floating-point sums).
// A box of nx x 5 x 4 particles; from 128 along x it has several force blocks (half_pairs.hpp).
// nz 2 with a period of 2 dp: each particle also neighbours its own image (2 dp < 2h).
SolidBody deformed_moving_box(int nx, bool periodic, const WendlandC2& k, int nz = 4) {
  SolidBody b;
  add_box(b, Vec3::Zero(), nx, 5, nz, kDp, 1100.0);
  if (periodic)
    build_reference(b, k, {Vec3(0, 0, nz * kDp), Vec3(0, 0, -nz * kDp)});
  else
    build_reference(b, k);
  for (size_t i = 0; i < b.size(); ++i) {
    const Vec3& X = b.X[i];
    b.x[i] = X + 0.1 * kDp * Vec3(std::sin(0.9 * X.y() / kDp), std::cos(1.3 * X.x() / kDp), 0.0);
    b.v[i] = Vec3(std::cos(2.1 * X.z() / kDp), -std::sin(0.5 * X.x() / kDp), X.y() / kDp);
  }
  return b;
}

void expect_internal_forces_match_pair_form(bool periodic, int nx = 6, int nz = 4) {
  const WendlandC2 k(1.3 * kDp);
  SolidBody b = deformed_moving_box(nx, periodic, k, nz);
  ASSERT_EQ(b.shifted, periodic);
  const NeoHookean m;
  const ArtificialViscosity av{1.0, 0.5, k.h, m.sound_speed(), m.density};
  update_deformation(b, m);
  add_internal_forces(b, av);
  double scale = 0.0;
  std::vector<Vec3> expected(b.size(), Vec3::Zero());
  for (size_t i = 0; i < b.size(); ++i) {
    for (int32_t q = b.offset[i]; q < b.offset[i + 1]; ++q) {
      const RefPair& p = b.pairs[q];
      const Vec3 xij = b.x[p.j] + p.shift - b.x[i], vij = b.v[p.j] - b.v[i];
      const double mu = k.h * std::min(vij.dot(xij), 0.0) / (xij.squaredNorm() + 0.01 * k.h * k.h);
      const double Pi = av.rho0 * (-av.alpha * av.c * mu + av.beta * mu * mu);
      expected[i] += b.volume[i] * b.volume[p.j] *
                     (first_piola(m, b.F[i]) * p.g_ij - first_piola(m, b.F[p.j]) * p.g_ji -
                      Pi * (cofactor(b.F[i]) * p.g_ij - cofactor(b.F[p.j]) * p.g_ji));
    }
    scale = std::max(scale, expected[i].norm());
  }
  ASSERT_GT(scale, 0.0);
  for (size_t i = 0; i < b.size(); ++i)
    EXPECT_LT((b.force[i] - expected[i]).norm(), 1e-12 * scale) << i;
}

TEST(TLSPH, InternalForcesEqualThePerPairCorrectedGradientForm) {
  expect_internal_forces_match_pair_form(false);
}

TEST(TLSPH, InternalForcesEqualThePerPairFormWithPeriodicImages) {
  expect_internal_forces_match_pair_form(true);
}

TEST(TLSPH, InternalForcesEqualThePerPairFormWithPeriodicSelfImages) {
  const WendlandC2 k(1.3 * kDp);
  const SolidBody b = deformed_moving_box(6, true, k, 2);
  size_t self = 0;
  for (size_t i = 0; i < b.size(); ++i)
    for (int32_t q = b.offset[i]; q < b.offset[i + 1]; ++q) self += size_t(b.pairs[q].j) == i;
  ASSERT_EQ(self, 2 * b.size());  // the images at +2 dp and -2 dp
  expect_internal_forces_match_pair_form(true, 6, 2);
}

TEST(TLSPH, InternalForcesEqualThePerPairFormAcrossForceBlocks) {
  const WendlandC2 k(1.3 * kDp);
  ASSERT_GE(deformed_moving_box(160, false, k).half.block.size(), 3u);  // >= 2 blocks
  expect_internal_forces_match_pair_form(false, 160);
  expect_internal_forces_match_pair_form(true, 160);
}

// Each block sums on one thread into its own accumulators, merged in block order: the forces
// are the same bits on 1 and 2 threads.
TEST(TLSPH, InternalForcesDoNotDependOnTheThreadCount) {
  const WendlandC2 k(1.3 * kDp);
  const NeoHookean m;
  const ArtificialViscosity av{1.0, 0.5, k.h, m.sound_speed(), m.density};
  std::vector<std::vector<Vec3>> forces;
  const int threads = omp_get_max_threads();
  for (int t : {1, 2}) {
    omp_set_num_threads(t);
    SolidBody b = deformed_moving_box(160, false, k);
    update_deformation(b, m);
    add_internal_forces(b, av);
    forces.push_back(b.force);
  }
  omp_set_num_threads(threads);
  for (size_t i = 0; i < forces[0].size(); ++i) ASSERT_EQ(forces[0][i], forces[1][i]) << i;
}

TEST(TLSPH, PaddedColumnsHoldTheMatrixExactly) {
  Mat3 A = sample_A();
  A(2, 1) = -1.0 / 3.0;
  const simd::Columns3 c = simd::columns(A);
  EXPECT_EQ(simd::matrix(c), A);
  for (int col = 0; col < 3; ++col) EXPECT_EQ(c.c[col][3], 0.0);
}

// The pair loops' register helpers do the scalar operations: the same bits.
TEST(TLSPH, RegisterSumsAndCrossProductsEqualTheScalarOnes) {
  simd::V4 p[4];
  for (int l = 0; l < 4; ++l)
    p[l] = simd::V4{std::sin(1.1 * l + 0.3), -std::cos(0.7 * l) / 3.0, 1e-3 * (l + 0.17), 0.0};
  const simd::V4 s = simd::sum4_by_lane(p);
  for (int l = 0; l < 4; ++l) {
    EXPECT_EQ(s[l], (p[l][0] + p[l][1]) + (p[l][2] + 0.0)) << l;
    EXPECT_EQ(s[l], simd::sum4(p[l])) << l;
  }
  const Vec3 a(0.3, -1.7, 2.9), b(-0.11, 0.5, 1.3);
  const simd::V4 c = simd::cross(simd::load3(a.data()), simd::load3(b.data()));
  const Vec3 e = a.cross(b);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(c[k], e[k]) << k;
  EXPECT_EQ(c[3], 0.0);
}

TEST(TLSPH, SurfaceNormalsAndPressureLoad) {
  WendlandC2 k;
  SolidBody b = block(k);
  estimate_reference_normals(b);
  // top face (z max) normals point +z, interior particles have none
  double area = 0.0;
  for (size_t i = 0; i < b.size(); ++i) {
    const Vec3& X = b.X[i];
    const bool top = X.z() > 3 * kDp, side = X.x() < kDp || X.x() > 5 * kDp || X.y() < kDp ||
                                             X.y() > 4 * kDp || X.z() < kDp;
    if (top && !side) {
      EXPECT_GT(b.normal0[i].z(), 0.99) << i;
      b.loaded[i] = 1;
      b.area0[i] = kDp * kDp;
      area += b.area0[i];
    }
    if (!top && !side) {
      EXPECT_TRUE(b.normal0[i].isZero()) << i;
    }
  }
  // stretch the body 2x in x: loaded area doubles, force stays along -z
  for (size_t i = 0; i < b.size(); ++i) b.x[i] = Vec3(2 * b.X[i].x(), b.X[i].y(), b.X[i].z());
  update_deformation(b, NeoHookean{});
  add_pressure_load(b, 1000.0);
  Vec3 f = Vec3::Zero();
  for (size_t i = 0; i < b.size(); ++i) f += b.force[i];
  EXPECT_NEAR(f.z(), -1000.0 * 2 * area, 1e-3 * 2000 * area);  // normals within 0.1 % of +z
  EXPECT_NEAR(f.x(), 0.0, 1e-3 * 2000 * area);
}

TEST(Chordae, TensionOnlyAbovePrestretch) {
  Chord c;
  c.rest_length = 0.02;
  c.slack = 1.05;
  c.stiffness = 300.0;
  EXPECT_EQ(chord_tension(c, 0.02), 0.0);
  EXPECT_EQ(chord_tension(c, 0.0209), 0.0);
  EXPECT_NEAR(chord_tension(c, 0.022), (0.022 - 0.021) * 300.0, 1e-12);
  SolidBody b;
  b.add(Vec3(0, 0, 0.022), 1e-9, 1e-6);
  b.resize_derived();
  c.anchor = 0;
  std::vector<double> t;
  add_chordae_forces(b, {c}, {Vec3::Zero()}, t);
  EXPECT_NEAR(b.force[0].z(), -0.3, 1e-12);  // pulls the anchor towards the tip
  EXPECT_NEAR(t[0], 0.3, 1e-12);
  c.anchor = 3;
  EXPECT_THROW(add_chordae_forces(b, {c}, {Vec3::Zero()}, t), vsph::Error);
}

TEST(Chordae, PreTensionIsLoadedByItsFraction) {
  Chord c;
  c.rest_length = 0.02;
  c.slack = 0.9;  // pre-tensioned: full onset at 0.018 m
  c.stiffness = 300.0;
  EXPECT_EQ(chord_tension(c, 0.02, 0.0), 0.0);  // unloaded: taut at its rest length
  EXPECT_NEAR(chord_tension(c, 0.02, 0.5), 0.001 * 300.0, 1e-12);
  EXPECT_NEAR(chord_tension(c, 0.02), 0.002 * 300.0, 1e-12);
  c.slack = 1.05;  // a slack chord is slack whatever the fraction
  EXPECT_EQ(chord_tension(c, 0.0209, 0.0), 0.0);
  EXPECT_NEAR(chord_tension(c, 0.022, 0.3), (0.022 - 0.021) * 300.0, 1e-12);
}

TEST(Chordae, InsertionSpreadsTheSameForceByVolume) {
  // Anchor at the origin plane z = 22 mm; two particles within 0.6 mm (volumes 1 and 2), one
  // at 1 mm (outside).
  SolidBody b;
  b.add(Vec3(0, 0, 0.022), 1e-9, 1e-6);
  b.add(Vec3(0.5e-3, 0, 0.022), 2e-9, 2e-6);
  b.add(Vec3(0, 0.3e-3, 0.022), 1e-9, 1e-6);
  b.add(Vec3(1e-3, 0, 0.022), 1e-9, 1e-6);
  b.resize_derived();
  Chord c;
  c.rest_length = 0.021, c.stiffness = 300.0, c.anchor = 0;
  const ChordInsertion alone = chord_insertion(b, 0, 0.0);
  ASSERT_EQ(alone.size(), 1u);
  EXPECT_EQ(alone[0].first, 0);
  const std::vector<ChordInsertion> ins{chord_insertion(b, 0, 0.6e-3)};
  ASSERT_EQ(ins[0].size(), 3u);
  std::vector<double> t;
  add_chordae_forces(b, {c}, {Vec3::Zero()}, t, &ins);
  EXPECT_NEAR(t[0], 0.3, 1e-12);  // the length is the anchor's
  EXPECT_NEAR(b.force[0].z(), -0.3 * 1 / 4, 1e-12);
  EXPECT_NEAR(b.force[1].z(), -0.3 * 2 / 4, 1e-12);
  EXPECT_NEAR(b.force[2].z(), -0.3 * 1 / 4, 1e-12);
  EXPECT_EQ(b.force[3].z(), 0.0);
  EXPECT_THROW(chord_insertion(b, 7, 1e-3), vsph::Error);
}

TEST(Contact, PlasticCollisionWithFrictionConservesMomentum) {
  SolidBody b;
  b.add(Vec3(0, 0, 0), 1e-9, 2e-6, 0);
  b.add(Vec3(0.9e-3, 0, 0), 1e-9, 1e-6, 1);
  b.resize_derived();
  b.v[0] = Vec3(1.0, 0.5, 0);
  b.v[1] = Vec3(-1.0, 0, 0);
  const Vec3 p0 = b.momentum();
  ContactSettings s;
  s.distance = 1e-3;
  s.friction = 0.05;
  std::vector<int32_t> flag;
  std::vector<double> pres;
  const ContactStats st = apply_contact(b, s, 1e-6, flag, pres);
  EXPECT_EQ(st.pairs, 1u);
  EXPECT_LT((b.momentum() - p0).norm(), 1e-15);
  EXPECT_NEAR(b.v[0].x() - b.v[1].x(), 0.0, 1e-12);  // normal approach cancelled, no bounce
  // tangential slip reduced by mu |v_n| (v_n = 2), not more: dvt = 0.1 shared by mass ratio
  EXPECT_NEAR((b.v[0].y() - b.v[1].y()), 0.5 - 0.05 * 2.0, 1e-12);
  EXPECT_EQ(flag[0] + flag[1], 2);
  EXPECT_GT(pres[0], 0.0);
  // separating particles are left alone
  b.v[0] = Vec3(-1, 0, 0);
  const Vec3 v0 = b.v[0];
  apply_contact(b, s, 1e-6, flag, pres);
  EXPECT_EQ(b.v[0], v0);
}

TEST(Contact, FloorMovesOverlappingPairApartKeepingVelocitiesAndCentreOfMass) {
  SolidBody b;
  b.add(Vec3(0, 0, 0), 1e-9, 2e-6, 0);
  b.add(Vec3(0.2e-3, 0, 0), 1e-9, 1e-6, 1);  // 0.2 delta_c apart
  b.resize_derived();
  b.v[0] = Vec3(0, 0.3, 0);  // sliding, not approaching
  const Vec3 c0 = (2e-6 * b.x[0] + 1e-6 * b.x[1]) / 3e-6, p0 = b.momentum();
  ContactSettings s;
  s.distance = 1e-3;
  std::vector<int32_t> flag;
  std::vector<double> pres;
  apply_contact(b, s, 1e-6, flag, pres);  // floor 0 (default): the plastic collision alone
  EXPECT_NEAR((b.x[1] - b.x[0]).norm(), 0.2e-3, 1e-15);
  s.floor = 0.6;
  const ContactStats st = apply_contact(b, s, 1e-6, flag, pres);
  EXPECT_EQ(st.pushed, 1u);
  EXPECT_NEAR((b.x[1] - b.x[0]).norm(), 0.6e-3, 1e-15);  // moved apart to the floor
  EXPECT_NEAR(b.x[0].x(), -0.4e-3 / 3, 1e-15);           // the heavier one moves half as far
  EXPECT_LT(((2e-6 * b.x[0] + 1e-6 * b.x[1]) / 3e-6 - c0).norm(), 1e-18);
  EXPECT_LT((b.momentum() - p0).norm(), 1e-18);  // velocities untouched
  // a pair beyond the floor, and a fixed partner: only the free particle moves
  s.floor = 0.5;
  EXPECT_EQ(apply_contact(b, s, 1e-6, flag, pres).pushed, 0u);
  b.fixed[0] = 1;
  b.x[1] = b.x[0] + Vec3(0.1e-3, 0, 0);
  const Vec3 fixed_at = b.x[0];
  apply_contact(b, s, 1e-6, flag, pres);
  EXPECT_EQ(b.x[0], fixed_at);
  EXPECT_NEAR((b.x[1] - b.x[0]).norm(), 0.5e-3, 1e-15);
}

TEST(Contact, ChordObstacleStopsLeafletParticleAndReportsImpulse) {
  SolidBody b;
  b.add(Vec3(0, 0, 0), 1e-9, 1e-6, 0);
  b.add(Vec3(5e-3, 0, 0), 1e-9, 1e-6, 0);  // the chord's anchor, far away
  b.resize_derived();
  b.v[0] = Vec3(0.5, 0, 0);
  ContactObstacles obs;
  obs.x = {Vec3(0.8e-3, 0, 0)};
  obs.v = {Vec3::Zero()};
  obs.mass = {1e-6};
  obs.group = {0};
  const std::vector<int32_t> anchor{1};
  ContactSettings s;
  s.distance = 1e-3;
  s.exclusion = 2e-3;
  s.between_bodies = s.self_contact = false;  // only leaflet-chordae contact
  std::vector<int32_t> flag;
  std::vector<double> pres;
  apply_contact(b, s, 1e-6, flag, pres, &obs, &anchor);
  EXPECT_NEAR(b.v[0].x(), obs.v[0].x(), 1e-12);     // plastic: common normal velocity
  EXPECT_NEAR(obs.impulse[0].x(), 0.25e-6, 1e-15);  // reduced mass 0.5e-6 x 0.5 m/s
  EXPECT_EQ(flag[0], 1);
  // a particle within the exclusion radius of the chord's own anchor ignores that chord
  b.X[1] = Vec3(1e-3, 0, 0);
  b.v[0] = Vec3(0.5, 0, 0);
  obs.v[0].setZero();
  apply_contact(b, s, 1e-6, flag, pres, &obs, &anchor);
  EXPECT_EQ(b.v[0].x(), 0.5);
}
