// Pressurised circular patch of leaflet thickness t clamped at its rim, quasi-static TL-SPH
// against thick-plate theory. Independent reference: the clamped circular plate under uniform
// load with transverse shear (Reissner-Mindlin; e.g. Wang, Reddy & Lee, Shear Deformable Beams
// and Plates, 2000, ch. 5): w0 = q a^4 / (64 D) + q a^2 / (4 kappa G t), D = E t^3 / (12 (1 -
// nu^2)), kappa = 5/6; its moments equal Kirchhoff's for this plate (the slope obeys the same
// equation and the same clamp), so the face stress is 6 M / t^2 with M_r = M_theta =
// (1 + nu) q a^2 / 16 at the centre. Small deflection (cubic sheets: w0 = 0.05 t by theory): the
// linear plate regime, so their relative errors hold at any load that keeps it small.
// Particles lie on rings (a clean circular clamp; the particle stage's Lloyd-relaxed sampling
// is not reproduced); the rim is fixed over the kernel support; the pressure acts on the top
// layer along its current normals (the leaflet load). Quasi-static: see run_patch.
//
// CentreDeflectionConvergesToThickPlateTheory (a/t = 4, E 1.5 MPa, nu 0.3, cubic lattice,
// h = 1.3 dp): 4, 5, 6 and 7 layers, +87.0 / +57.2 / +40.8 / +31.4 % on 22 Dec 2026 (3 layers,
// +162 %, do not settle in the run time), least-squares fit w0 = w_inf + C (dp/t)^p through
// the four (power_law_fit.hpp). Asserted: w_inf within 10 % of theory (issue 6; thick-plate
// theories differ by a few % of w0 at a/t = 4, where the shear term is 22 %; today +5.2 %),
// every run within 1 % of theory of the fitted law (a tenth of that tolerance; today 0.20 %),
// p in [1.5, 2.5] (around the order 2 of a kernel gradient corrected to first-order
// consistency, Bonet & Lok 1999; today 2.04), each finer run closer, each run settled (< 1 %).
//
// ProductionLeafletSheet: the sheets the mitral cases run (production_leaflet.hpp: 3 layers
// through 1 mm; examples/mitral_008 columns 0.5 mm, h 0.7 mm; examples/mitral_phantom 1 mm,
// h 1.4 mm; E 1.5 MPa, nu 0.49, artificial viscosity alpha 1, hourglass control off), a/t = 8
// (a 16 mm patch, shear term 10 %), q = 11.7 Pa (0.09 mmHg; theory w0 = 0.005 t). Measured on
// 22 Dec 2026, 008 / phantom:
//   centre deflection +668.1 / +3428 %; tracked bounds +690 / +3530 %;
//   bottom-centre max principal Cauchy stress against the theory's face stress +94.6 / +381 %
//   (against the theory at the particle's depth, t/3 from the mid-plane: +192 / +621 %);
//   tracked bounds +100 / +395 %; on the bottom ring at r = a/2 (printed) +131 / +394 %.
// Margins: 3 % of the measured ratio SPH / theory. Physical target 10 % (issue 6's patch
// tolerance) for both, not met. At 10 times the load (117 Pa) the same runs gave +483 / +808 %
// in deflection and +81 / +85 % in centre stress: the phantom's sheet deflects as q^0.4, a
// membrane's response, so it has next to no bending stiffness (its cantilever does not swing
// back, test_cantilever_plate.cpp), and its errors depend on the load; the 008 sheet is 7.7
// times too compliant and close to linear. Under a given pressure both report bending stresses
// about 2 (008) and 5 (phantom) times the plate's. The cubic 3-layer sheet (h/t 0.43) gave
// +139 % in w0 and -2 % in centre face stress at a/t = 8, 117 Pa (not settled to 1 %): the
// kernel, wide against the thickness (h/t 0.7 and 1.4), makes the difference. With hourglass
// control (off in the cases) the same runs gave, alpha 1: +214 % (008) / -11.5 % (phantom) in
// w0; alpha 10: -37 / -86 %: it sets the bending stiffness, uncalibrated.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "power_law_fit.hpp"
#include "production_leaflet.hpp"
#include "structure_fixtures.hpp"
#include "valvesph/structure/pressure_load.hpp"
#include "valvesph/structure/solid_stepper.hpp"
#include "valvesph/structure/tlsph_deformation.hpp"
#include "valvesph/structure/tlsph_reference.hpp"

using namespace vsph::structure;
using namespace vsph::structure::testing;

namespace {

constexpr double kPi = std::numbers::pi;

struct Plate {
  double t, a;  // thickness, clamped radius
  NeoHookean m;
  double D() const {
    const double nu = m.poisson_ratio;
    return m.youngs_modulus * t * t * t / (12.0 * (1.0 - nu * nu));
  }
  double kirchhoff_w0(double q) const { return q * std::pow(a, 4) / (64.0 * D()); }
  // Reissner-Mindlin centre deflection (header), kappa = 5/6.
  double w0(double q) const {
    return kirchhoff_w0(q) + q * a * a / (4.0 * (5.0 / 6.0) * m.shear_modulus() * t);
  }
  // Bending stress at the centre's faces, 6 M / t^2 with M_r = M_theta = (1 + nu) q a^2 / 16
  // (Kirchhoff; Mindlin's is the same for the clamped circular plate, header).
  double centre_stress(double q) const { return face_stress(q, 0.0); }
  // The same at radius r: the larger of M_r = q (a^2 (1 + nu) - r^2 (3 + nu)) / 16 and
  // M_theta = q (a^2 (1 + nu) - r^2 (1 + 3 nu)) / 16 (positive in the free span r < 0.6 a).
  double face_stress(double q, double r) const {
    const double nu = m.poisson_ratio;
    const double M = q * (a * a * (1 + nu) - r * r * (1 + 3 * nu)) / 16.0;
    return 6.0 * M / (t * t);
  }
  // First axisymmetric mode: omega = 10.216 / a^2 sqrt(D / (rho t)).
  double omega1() const { return 10.216 / (a * a) * std::sqrt(D() / (m.density * t)); }
};

struct PatchRun {
  double w0 = 0.0, drift = 0.0;           // centre deflection; its change over the last 0.3 T1
  double s_bottom = 0.0, z_bottom = 0.0;  // max principal stress, height of the bottom centre
  double s_ring = 0.0, r_ring = 0.0;      // the same averaged over the bottom ring nearest a / 2
  size_t particles = 0, steps = 0;
};

double max_principal(const NeoHookean& m, const Mat3& F) {
  const Mat3 s = first_piola(m, F) * F.transpose() / F.determinant();
  return Eigen::SelfAdjointEigenSolver<Mat3>(0.5 * (s + s.transpose())).eigenvalues().maxCoeff();
}

// Quasi-static: the load ramps over 0.4 T1 (T1 the theory's first mode) under mass-proportional
// damping `damping` x omega1, to 1.8 T1 and on in windows of 0.3 T1 until the centre deflection
// changes by less than `settle` over one (at most 30 T1); `drift` is that last change. Open
// (22 Dec 2026): on the cubic sheets the centre column creeps on after 2.1 T1 (5 layers: -25 %
// by 19.5 T1, while the ring at r = a/2 moves 2.7 %; kinetic energy decaying slowly), a slow
// mode that damping does not remove; their runs stop at the first window changing < 1 %, the
// protocol of the earlier 3-resolution test. The shipped sheets settle to < 0.1 %.
PatchRun run_patch(const SheetLattice& sheet, SolidModel model, double a, double q, double damping,
                   double settle) {
  const double ds = sheet.spacing, dz = sheet.layer_gap(), t = sheet.thickness;
  const int free_rings = int(std::lround(a / ds - 0.5));              // rings 0..free_rings: r < a
  const int clamp_rings = int(std::ceil(2.0 * sheet.h / ds - 1e-9));  // the kernel support
  SolidBody b;
  std::vector<size_t> centre;
  for (int l = 0; l < sheet.layers; ++l) {
    const double z = (l + 0.5) * dz - 0.5 * t;
    for (int k = 0; k <= free_rings + clamp_rings; ++k) {
      const int m = k == 0 ? 1 : int(std::lround(2.0 * kPi * k));
      const double area = k == 0 ? kPi * 0.25 * ds * ds : 2.0 * kPi * k * ds * ds / m;
      for (int s = 0; s < m; ++s) {
        const double phi = 2.0 * kPi * (s + 0.5 * (k % 2)) / m;
        const Vec3 X(k * ds * std::cos(phi), k * ds * std::sin(phi), z);
        if (k == 0) centre.push_back(b.size());
        b.add(X, area * dz, model.material.density * area * dz, 0, k > free_rings);
        if (l == sheet.layers - 1) {  // top face: the pressure acts here, along -z
          b.normal0.back() = Vec3::UnitZ();
          b.area0.back() = area;
          b.loaded.back() = k <= free_rings;
        }
      }
    }
  }
  model.kernel = WendlandC2(sheet.h);
  const Plate plate{t, a, model.material};
  const double omega = plate.omega1(), T1 = 2.0 * kPi / omega;
  model.damping = damping * omega;
  model.configure();
  build_reference(b, model.kernel);

  const double dt = sheet_dt(model, sheet), ramp = 0.4 * T1;
  StepHooks hooks;
  hooks.external = [&](SolidBody& body, double time) {
    const double s = std::min(time / ramp, 1.0);
    add_pressure_load(body, q * (0.5 - 0.5 * std::cos(kPi * s)));
  };
  auto deflection = [&] {
    double w = 0.0;
    for (size_t i : centre) w += b.X[i].z() - b.x[i].z();
    return w / double(centre.size());
  };
  PatchRun r;
  r.particles = b.size();
  StepState state;
  double time = 0.0, window_end = 1.8 * T1, w_prev = INFINITY;
  for (;;) {
    for (; time < window_end; time += dt, ++r.steps) step(b, model, hooks, time, dt, state);
    r.w0 = deflection();
    r.drift = std::abs(r.w0 - w_prev) / std::abs(r.w0);
    if (r.drift < settle || window_end > 30.0 * T1) break;
    w_prev = r.w0;
    window_end += 0.3 * T1;
  }
  r.s_bottom = max_principal(model.material, b.F[centre.front()]);
  r.z_bottom = b.X[centre.front()].z();
  const int k_half = int(std::lround(0.5 * a / ds));
  r.r_ring = k_half * ds;
  int n = 0;
  for (size_t i = 0; i < b.size(); ++i)
    if (b.X[i].z() < -0.5 * t + dz && std::abs(b.X[i].head<2>().norm() - r.r_ring) < 0.25 * ds) {
      r.s_ring += max_principal(model.material, b.F[i]);
      ++n;
    }
  r.s_ring /= n;
  return r;
}

}  // namespace

TEST(ClampedPatch, CentreDeflectionConvergesToThickPlateTheory) {
  SolidModel model;
  model.material = {1.5e6, 0.3, 1100.0};
  const Plate plate{1.0e-3, 4.0e-3, model.material};
  const double q = 0.05 * plate.t / plate.w0(1.0);  // w0 = 0.05 t: linear plate regime
  const double w_ref = plate.w0(q), s_ref = plate.centre_stress(q);
  std::vector<double> d, w;
  for (int layers : {4, 5, 6, 7}) {
    const SheetLattice sheet = SheetLattice::cubic(plate.t, layers, 1.3);
    // damping 1.2 omega1: about critical for sheets 1.3-1.9 times too compliant
    const PatchRun r = run_patch(sheet, model, plate.a, q, 1.2, 0.01);
    const double s_at_z = s_ref * std::abs(r.z_bottom) / (0.5 * plate.t);
    std::printf(
        "clamped patch a/t=4, %d layers: %zu particles, %zu steps, q=%.1f Pa, w0=%.4e m, theory "
        "%.4e m (Kirchhoff part %.4e), error %+.2f %%, change over the last 0.3 T1 %.3f %%; "
        "bottom-centre stress %+.2f %% against theory at its depth, %+.2f %% at the face\n",
        layers, r.particles, r.steps, q, r.w0, w_ref, plate.kirchhoff_w0(q),
        100 * (r.w0 / w_ref - 1), 100 * r.drift, 100 * (r.s_bottom / s_at_z - 1),
        100 * (r.s_bottom / s_ref - 1));
    EXPECT_LT(r.drift, 0.01) << layers << " layers: not settled (quasi-static)";
    if (!w.empty()) {
      EXPECT_LT(r.w0, w.back()) << layers << " layers: no closer to theory";
    }
    d.push_back(1.0 / layers);
    w.push_back(r.w0);
  }
  expect_power_law_convergence("clamped patch centre deflection (d = dp / t)", d, w, w_ref, 0.10,
                               0.01, 1.5, 2.5);
}

TEST(ClampedPatch, ProductionLeafletSheet) {
  struct Bound {
    const char* example;
    double deflection, stress;  // tracked bounds on |relative error| (header)
  };
  for (const Bound& bound : {Bound{"mitral_008", 6.9, 1.0}, Bound{"mitral_phantom", 35.3, 3.95}}) {
    const char* ex = bound.example;
    const ProductionLeaflet p = production_leaflet(ex);
    const SolidModel model = p.solid();
    const Plate plate{p.sheet.thickness, 8.0 * p.sheet.thickness, model.material};
    // w0 = 0.005 t by theory: the sheets deflecting up to 10 times more stay below 0.05 t
    const double q = 0.005 * plate.t / plate.w0(1.0);
    // damping 0.5 omega1: 0.6-0.8 of critical for sheets 6-9 times too compliant
    const PatchRun r = run_patch(p.sheet, model, plate.a, q, 0.5, 1e-3);
    const double s_ref = plate.centre_stress(q);
    const double w_err = r.w0 / plate.w0(q) - 1, s_err = r.s_bottom / s_ref - 1;
    std::printf(
        "clamped patch a/t=8, %s sheet: %zu particles, %zu steps, q=%.1f Pa, w0 error %+.1f %% "
        "(change over the last 0.3 T1 %.3f %%); bottom-centre max principal stress %.4g Pa, "
        "%+.1f %% against the face stress %.4g Pa (%+.1f %% against theory at its depth); "
        "bottom ring at r/a=%.2f %+.1f %% against the face; physical target 10 %% not met\n",
        ex, r.particles, r.steps, q, 100 * w_err, 100 * r.drift, r.s_bottom, 100 * s_err, s_ref,
        100 * (r.s_bottom / (s_ref * std::abs(r.z_bottom) / (0.5 * plate.t)) - 1),
        r.r_ring / plate.a, 100 * (r.s_ring / plate.face_stress(q, r.r_ring) - 1));
    EXPECT_LT(r.drift, 1e-3) << ex << ": not settled";
    EXPECT_LT(std::abs(w_err), bound.deflection) << ex << ": tracked bound (header)";
    EXPECT_LT(std::abs(s_err), bound.stress) << ex << ": tracked bound (header)";
  }
}
