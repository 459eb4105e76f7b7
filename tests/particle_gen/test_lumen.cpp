// Fluid, wall and buffer particles in a capped tube; the mechanical valve's mass properties (unit).
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <set>

#include "synth.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/particle_gen/cell_list.hpp"
#include "valvesph/particle_gen/diagnostics.hpp"
#include "valvesph/particle_gen/geometry.hpp"
#include "valvesph/particle_gen/inputs.hpp"
#include "valvesph/particle_gen/lumen.hpp"
#include "valvesph/particle_gen/lumen_caps.hpp"
#include "valvesph/particle_gen/mechanical_valve.hpp"
#include "valvesph/particle_gen/native_aortic.hpp"

using namespace vsph;
using namespace vsph::pgen;
using namespace vsph::pgen::test;

namespace {

std::vector<Opening> tube_openings(double R, double L) {
  const fs::path d = temp_dir("open");
  std::ofstream(d / "landmarks.json") << tube_landmarks(R, L).dump();
  auto lm = read_landmarks(d / "landmarks.json");
  fs::remove_all(d);
  return lm.openings;
}

}  // namespace

TEST(Geometry, TubeVolumeInsideAndCrossings) {
  const TriMesh t = tube(4e-3, 16e-3, 64, 32);
  SurfaceIndex s(t);
  ASSERT_TRUE(s.closed());
  const double poly = 0.5 * 64 * std::sin(2 * M_PI / 64) * 16e-6 * 16e-3;  // polygon prism
  EXPECT_NEAR(std::abs(s.volume()), poly, 1e-9 * poly);
  EXPECT_TRUE(s.inside(Vec3(0, 0, 8e-3)));
  EXPECT_FALSE(s.inside(Vec3(5e-3, 0, 8e-3)));
  EXPECT_EQ(s.line_crossings(Vec3(-1e-2, 1e-4, 8e-3), Vec3::UnitX()).size(), 2u);
}

TEST(Lumen, FluidWallBuffersKernelSupportAndVolume) {
  const double R = 4e-3, L = 16e-3, dp = 0.4e-3, h = 1.4 * dp;
  const TriMesh t = tube(R, L, 64, 32);
  LumenOptions o;
  o.spacing = dp;
  o.h = h;
  LumenParticles lp = build_lumen(t, tube_openings(R, L), o);
  SurfaceIndex s(t);
  const auto fl = body_positions(lp.fluid), wl = body_positions(lp.wall);
  const auto ib = body_positions(lp.inlet_buffer), ob = body_positions(lp.outlet_buffer);
  ASSERT_GT(fl.size(), 5000u);
  // No fluid particle outside the lumen.
  for (const auto* v : {&fl, &ib, &ob})
    for (const auto& p : *v) ASSERT_TRUE(s.inside(p)) << p.transpose();
  // None closer than half a spacing to a wall particle.
  EXPECT_GE(smallest_distance(fl, wl, 2 * dp), 0.5 * dp);
  // Wall: enough layers for 2h, each following the surface at (k + 1/2) dp.
  EXPECT_GE(lp.wall_layers * dp, 2 * h);
  const auto& lay = lp.wall.at("layer").ints;
  for (size_t i = 0; i < wl.size(); ++i)
    EXPECT_NEAR(s.closest(wl[i]).distance, (lay[i] + 0.5) * dp, 0.02 * dp) << i;
  // Buffers: the first 5 dp (>= 2h) inside each opening, tagged with the opening.
  for (const auto& p : ib) EXPECT_LT(p.z(), 5 * dp);
  for (const auto& p : ob) EXPECT_GT(p.z(), L - 5 * dp);
  for (const auto& p : fl) EXPECT_TRUE(p.z() > 5 * dp - 1e-12 && p.z() < L - 5 * dp + 1e-12);
  for (int id : lp.inlet_buffer.at("opening_id").ints) EXPECT_EQ(id, 0);
  for (int id : lp.outlet_buffer.at("opening_id").ints) EXPECT_EQ(id, 1);
  // Fluid volume (fluid + buffers) against the lumen volume: within 2 % (issue 4).
  const double vf = double(fl.size() + ib.size() + ob.size()) * dp * dp * dp;
  EXPECT_NEAR(vf / lp.lumen_volume, 1.0, 0.02);
  // Full kernel support next to the wall: Shepard sum within 5 % of 1 (Wendland C2, h = 1.4dp).
  const NearWallSums nw = near_wall_kernel_sums(lp, h);
  ASSERT_GT(nw.at.size(), 1000u);
  const KernelSums k = summarise(nw.sum);
  EXPECT_GT(k.min, 0.95);
  EXPECT_LT(k.max, 1.05);
  std::cout << "near-wall kernel sum: min " << k.min << " max " << k.max << " mean " << k.mean
            << " over " << k.count << " particles\n";
}

TEST(Lumen, WallLayerVolumesFollowTheOffsetShell) {
  // A thin tube: layer k of a regular n-gon prism offset along its vertex normals is the prism
  // scaled to circumradius R + t, so its shell holds A dp (1 + (k + 1/2) dp / R) (A: wall area).
  const double R = 2e-3, L = 8e-3, dp = 0.4e-3;
  const int n = 48;
  const TriMesh t = tube(R, L, n, 16);
  LumenOptions o;
  o.spacing = dp;
  o.h = 1.4 * dp;
  // Issue 33: an undeclared NOCURV variable once dropped the curvature term (outside the
  // configuration and the manifest hash); the environment must change nothing.
  setenv("NOCURV", "1", 1);
  const LumenParticles lp = build_lumen(t, tube_openings(R, L), o);
  unsetenv("NOCURV");
  const double A = n * 2 * R * std::sin(M_PI / n) * L;
  EXPECT_NEAR(lp.lumen_area, A, 1e-9 * A);
  std::vector<double> v(lp.wall_layers, 0.0);
  for (size_t i = 0; i < lp.wall.count; ++i)
    v[lp.wall.at("layer").ints[i]] += lp.wall.at("volume").real[i];
  for (int k = 0; k < lp.wall_layers; ++k) {
    const double exact = A * dp * (1 + (k + 0.5) * dp / R);
    EXPECT_NEAR(v[k], exact, 1e-6 * exact) << "layer " << k;
  }
}

TEST(Lumen, CapTagsOutOfTheOpeningPlaneAreWall) {
  // Like the shared arch's segmentation at outlet_1: the outlet cap untagged and the last ring
  // of wall triangles tagged as the outlet. The tags are checked against the opening plane.
  const double R = 4e-3, L = 16e-3;
  const int n = 64, m = 32;
  TriMesh good = tube(R, L, n, m), bad = good;
  std::vector<int>& go = good.cell_data["opening_id"];
  std::vector<int>& bo = bad.cell_data["opening_id"];
  go.assign(good.tris.size(), -1);
  bo.assign(bad.tris.size(), -1);
  for (int i = 0; i < n; ++i) {
    go[2 * n * m + 2 * i] = bo[2 * n * m + 2 * i] = 0;
    go[2 * n * m + 2 * i + 1] = 1;
    bo[2 * n * (m - 1) + 2 * i] = bo[2 * n * (m - 1) + 2 * i + 1] = 1;
  }
  LumenOptions o;
  o.spacing = 0.5e-3;
  o.h = 0.7e-3;
  o.fluid_relaxation_iterations = 0;
  const LumenParticles a = build_lumen(good, tube_openings(R, L), o);
  const LumenParticles b = build_lumen(bad, tube_openings(R, L), o);
  EXPECT_EQ(a.cap_faces, size_t(2 * n));
  EXPECT_EQ(b.cap_faces, a.cap_faces);
  EXPECT_DOUBLE_EQ(b.lumen_area, a.lumen_area);
  EXPECT_EQ(b.wall.count, a.wall.count);
}

// A clean flat cap with a sliver (a point 1e-10 m in from the rim, 1e-9 m off the plane: float
// rounding of an STL) is all cap: no triangle "does not lie in its plane".
TEST(Lumen, SliverOfAFlatCapIsCap) {
  const double R = 4e-3, L = 16e-3;
  const int n = 64, m = 32;
  TriMesh t = tube(R, L, n, m);
  const size_t fan = 2 * n * m + 1;  // the first triangle of the outlet fan (c1, a, b)
  const auto [c1, a, b] = t.tris[fan];
  const int q = int(t.points.size());
  const Vec3 mid = 0.5 * (t.points[a] + t.points[b]);
  t.points.push_back(mid - 1e-10 * Vec3(mid.x(), mid.y(), 0).normalized() + Vec3(0, 0, 1e-9));
  t.tris[fan] = {c1, a, q};
  t.tris.push_back({a, b, q});
  t.tris.push_back({b, c1, q});
  std::vector<int>& id = t.cell_data["opening_id"];
  id.assign(t.tris.size(), -1);
  for (int i = 0; i < n; ++i) id[2 * n * m + 2 * i] = 0, id[2 * n * m + 2 * i + 1] = 1;
  id[t.tris.size() - 2] = id[t.tris.size() - 1] = 1;
  const SurfaceIndex S(t);
  const LumenCaps caps = find_caps(S, tube_openings(R, L), 0.5e-3);
  EXPECT_EQ(caps.mistagged[0], 0u);
  EXPECT_EQ(caps.mistagged[1], 0u);
  EXPECT_EQ(caps.faces[1], size_t(n + 2));
}

// Finer spacing is advised only where the nearest opening is thin (a 40 mm inlet at 1 mm
// is 40 spacings across: the spacing is not why its kernel sums are off).
TEST(Lumen, KernelSumAdviceOnlyBlamesSpacingForThinBranches) {
  EXPECT_NE(near_wall_sum_advice(5.3, 40).find("finer particles.spacing_mm"), std::string::npos);
  const std::string wide = near_wall_sum_advice(40, 40);
  EXPECT_EQ(wide.find("finer"), std::string::npos) << wide;
  EXPECT_NE(wide.find("fluid_relaxation_iterations, now 40"), std::string::npos) << wide;
}

TEST(Lumen, LatticePastTheOpeningPlaneUpToTheCapIsBuffer) {
  // The declared outlet plane 1 mm short of the cap (real caps sit off the landmark planes):
  // the lattice out to the cap is outlet buffer, so no fluid particle lacks kernel support.
  const double R = 4e-3, L = 16e-3, dp = 0.4e-3, h = 1.4 * dp, short_by = 1e-3;
  auto op = tube_openings(R, L);
  op[1].centre.z() -= short_by;
  LumenOptions o;
  o.spacing = dp;
  o.h = h;
  const LumenParticles lp = build_lumen(tube(R, L, 64, 32), op, o);
  for (const auto& p : body_positions(lp.fluid)) ASSERT_LT(p.z(), L - short_by - 5 * dp + 1e-12);
  size_t past = 0;
  for (const auto& p : body_positions(lp.outlet_buffer)) past += p.z() > L - short_by;
  EXPECT_GT(past, 100u);
  const KernelSums k = summarise(near_wall_kernel_sums(lp, h).sum);
  EXPECT_GT(k.min, 0.95);
  EXPECT_LT(k.max, 1.05);
}

TEST(Lumen, SameInputSameParticlesForAnyThreadCount) {
  const double R = 3e-3, L = 8e-3, dp = 0.4e-3;
  const TriMesh t = tube(R, L, 48, 16);
  LumenOptions o;
  o.spacing = dp;
  o.h = 1.4 * dp;
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const LumenParticles a = build_lumen(t, tube_openings(R, L), o);
  omp_set_num_threads(std::max(2, threads));
  const LumenParticles b = build_lumen(t, tube_openings(R, L), o);
  omp_set_num_threads(threads);
  ASSERT_GT(a.relaxation.mobile, 0u);
  for (auto pick : {&LumenParticles::fluid, &LumenParticles::wall, &LumenParticles::inlet_buffer,
                    &LumenParticles::outlet_buffer}) {
    ASSERT_EQ((a.*pick).count, (b.*pick).count);
    for (const Field& f : (a.*pick).fields) {
      EXPECT_EQ(f.real, (b.*pick).at(f.name).real) << (a.*pick).name << "/" << f.name;
      EXPECT_EQ(f.ints, (b.*pick).at(f.name).ints) << (a.*pick).name << "/" << f.name;
    }
  }
}

TEST(Lumen, OpeningPlaneThatMissesTheLumenIsAnError) {
  const double R = 4e-3, L = 16e-3;
  auto op = tube_openings(R, L);
  op[1].centre.z() += 5e-3;
  LumenOptions o;
  o.spacing = 0.5e-3;
  o.h = 0.7e-3;
  try {
    build_lumen(tube(R, L, 48, 24), op, o);
    FAIL() << "accepted";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'outlet'"), std::string::npos) << m;
    EXPECT_NE(m.find("plane does not cut"), std::string::npos) << m;
  }
  o.spacing = 3e-3;
  o.h = 4.2e-3;
  EXPECT_THROW(build_lumen(tube(R, L, 48, 24), tube_openings(R, L), o), Error);
}

namespace {
// Integrals over the circular segment y >= g of the disc of radius R.
double seg_area(double R, double g) {
  return R * R * std::acos(g / R) - g * std::sqrt(R * R - g * g);
}
double seg_y(double R, double g) { return 2.0 / 3.0 * std::pow(R * R - g * g, 1.5); }
double seg_x2(double R, double g) {
  auto F = [R](double y) {
    return y * (5 * R * R - 2 * y * y) * std::sqrt(std::max(0.0, R * R - y * y)) / 8 +
           3 * std::pow(R, 4) / 8 * std::asin(y / R);
  };
  return 2.0 / 3.0 * (F(R) - F(g));
}
double seg_y2(double R, double g) {
  auto G = [R](double y) {
    return y * (2 * y * y - R * R) * std::sqrt(std::max(0.0, R * R - y * y)) / 8 +
           std::pow(R, 4) / 8 * std::asin(y / R);
  };
  return 2 * (G(R) - G(g));
}
}  // namespace

TEST(Landmarks, WrongTypesNameTheFileAndKey) {
  const fs::path d = temp_dir("landmarks_types");
  const fs::path f = d / "landmarks.json";
  auto error = [&](const json& opening) {
    std::ofstream(f) << json{{"units", "mm"}, {"openings", {opening}}}.dump();
    try {
      read_landmarks(f);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const json ok{{"name", "inlet"},
                {"kind", "inlet"},
                {"centre", {0, 0, 0}},
                {"normal", {0, 0, -1}},
                {"diameter_mm", 20}};
  EXPECT_EQ(error(ok), "accepted");
  json bad = ok;
  bad["normal"] = {"a", 0, -1};
  EXPECT_EQ(error(bad), f.string() + ": openings[0].normal: expected [x, y, z]");
  bad = ok;
  bad["name"] = 5;
  EXPECT_EQ(error(bad), f.string() + ": openings[0].name: expected a string");
  fs::remove_all(d);
}

TEST(MechanicalValve, MassCentreAndInertiaAgainstTheParametricShape) {
  MechanicalValveOptions o;
  o.spacing = 0.2e-3;
  const MechanicalValve mv = build_mechanical_valve(o);
  ASSERT_EQ(mv.parts.size(), 3u);
  const double rho = o.density, Ro = o.diameter / 2, Ri = Ro - o.housing_thickness;
  const double H = o.housing_height;
  // Housing ring: m = rho pi (Ro^2 - Ri^2) H; Izz = m (Ro^2 + Ri^2) / 2;
  // Ixx = m (3 (Ro^2 + Ri^2) + H^2) / 12.
  const double mh = rho * M_PI * (Ro * Ro - Ri * Ri) * H;
  const RigidPart& hp = mv.parts[0];
  EXPECT_NEAR(hp.mass, mh, 0.005 * mh);
  EXPECT_NEAR(hp.inertia(2, 2), mh * (Ro * Ro + Ri * Ri) / 2, 0.01 * mh * Ro * Ro);
  EXPECT_NEAR(hp.inertia(0, 0), mh * (3 * (Ro * Ro + Ri * Ri) + H * H) / 12, 0.01 * mh * Ro * Ro);
  EXPECT_LT(hp.com.norm(), 1e-9);
  // Leaflet 1: a plate whose projection at the closed angle is the segment y >= g of radius Rl.
  const double Rl = Ri - o.clearance, g = o.clearance / 2, yh = o.hinge_offset * Ri;
  const double c = std::cos(o.closed_angle), th = o.closed_angle, tau = o.leaflet_thickness;
  const double As = seg_area(Rl, g), ybar = seg_y(Rl, g) / As;
  const double M = rho * tau * As / c;
  const RigidPart& lp = mv.parts[1];
  EXPECT_NEAR(lp.mass, M, 0.015 * M);
  const Vec3 ex = Vec3::UnitX(), ey = Vec3::UnitY(), ez = Vec3::UnitZ();
  const Vec3 d = -std::cos(th) * ey + std::sin(th) * ez, m = ex.cross(d);
  const Vec3 com = yh * ey + (yh - ybar) / c * d;
  EXPECT_LT((lp.com - com).norm(), 0.1e-3);
  const double sig = rho * tau;
  const double ix2 = seg_x2(Rl, g) / c, iu2 = (seg_y2(Rl, g) - ybar * ybar * As) / (c * c * c);
  Eigen::Matrix3d Rm;
  Rm << ex, d, m;
  const Eigen::Vector3d diag(sig * iu2 + M * tau * tau / 12, sig * ix2 + M * tau * tau / 12,
                             sig * (ix2 + iu2));
  const Eigen::Matrix3d I = Rm * diag.asDiagonal() * Rm.transpose();
  const double scale = I.norm();
  for (int r = 0; r < 3; ++r)
    for (int q = 0; q < 3; ++q) EXPECT_NEAR(lp.inertia(r, q), I(r, q), 0.03 * scale) << r << q;
  // Leaflet 2 mirrors leaflet 1: same mass, hinge axes opposite (positive rotation opens both).
  EXPECT_NEAR(mv.parts[2].mass, lp.mass, 1e-12 * M);
  EXPECT_NEAR(mv.parts[2].hinge_axis.dot(lp.hinge_axis), -1.0, 1e-12);
  EXPECT_DOUBLE_EQ(mv.body.attributes["angle_closed_deg"].get<double>(), 30.0);
  EXPECT_DOUBLE_EQ(mv.body.attributes["angle_open_deg"].get<double>(), 85.0);
}

TEST(NativeAortic, ThinSheetMidSurfaceAndThickness) {
  const TriMesh sheet = thin_sheet(10e-3, 8e-3, 0.5e-3, 20);
  const TriMesh mid = sheet_mid_surface(sheet);
  ASSERT_FALSE(mid.tris.empty());
  double area = 0;
  for (const auto& t : mid.tris)
    area += 0.5 *
            (mid.points[t[1]] - mid.points[t[0]]).cross(mid.points[t[2]] - mid.points[t[0]]).norm();
  EXPECT_NEAR(area, 80e-6, 1e-9);
  for (size_t v = 0; v < mid.points.size(); ++v) {
    EXPECT_NEAR(mid.points[v].y(), 0.0, 1e-9);
    EXPECT_NEAR(mid.point_data.at(kThicknessField)[v], 0.5e-3, 1e-9);
  }
}
