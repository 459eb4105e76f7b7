// Womersley inlet profile: complex Bessel functions, mean flow, wall, low / high alpha limits.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "valvesph/core/check.hpp"
#include "valvesph/core/config.hpp"
#include "valvesph/solver/boundary/case_conditions.hpp"
#include "valvesph/solver/boundary/open_boundary_model.hpp"
#include "valvesph/solver/inflow/bessel.hpp"
#include "valvesph/solver/inflow/womersley.hpp"
#include "valvesph/solver/run/scenario.hpp"

using namespace vsph::solver::inflow;
using cd = std::complex<double>;

namespace {

const double kPi = 3.14159265358979323846;
const cd kI32 = cd(-1.0, 1.0) / std::sqrt(2.0);  // i^{3/2}

// Area mean 2 int_0^1 u(s) s ds (midpoint rule, 20000 rings).
template <class F>
double disc_mean(F u) {
  const int n = 20000;
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const double s = (k + 0.5) / n;
    sum += u(s) * s;
  }
  return 2.0 * sum / n;
}

}  // namespace

TEST(Bessel, KelvinFunctionsMatchTables) {
  // J0(i^{3/2} x) = ber x + i bei x (Abramowitz & Stegun table 9.12, 5 decimals).
  cd a = bessel_j0(kI32 * 1.0), b = bessel_j0(kI32 * 5.0);
  EXPECT_NEAR(a.real(), 0.98438, 1e-5);
  EXPECT_NEAR(a.imag(), 0.24957, 1e-5);
  EXPECT_NEAR(b.real(), -6.23008, 1e-5);
  EXPECT_NEAR(b.imag(), 0.11603, 1e-5);
  const cd c = bessel_j0(kI32 * 10.0);  // ber 10 = 138.8404659, bei 10 = 56.3704590
  EXPECT_NEAR(c.real(), 138.8404659, 1e-6);
  EXPECT_NEAR(c.imag(), 56.3704590, 1e-6);
  // Real axis: J0(1) = 0.7651976866, J1(1) = 0.4400505857, J0(30) = -0.0863679835.
  EXPECT_NEAR(bessel_j0(1.0).real(), 0.7651976866, 1e-9);
  EXPECT_NEAR(bessel_j1(1.0).real(), 0.4400505857, 1e-9);
  EXPECT_NEAR(bessel_j0(30.0).real(), -0.0863679835, 1e-9);
  EXPECT_NEAR(bessel_j1(-30.0).real(), 0.1187510626, 1e-9);  // J1(30) = -0.1187510626
}

TEST(Bessel, AsymptoticFormContinuesTheSeries) {
  // Just above |z| = 25 the Hankel expansion takes over; the series (still accurate there to
  // ~1e-11 relative) and the expansion must agree.
  for (double x : {25.5, 30.0}) {
    const cd z = kI32 * x;
    cd j0 = 0.0, j1 = 0.0, term0 = 1.0, term1 = 0.5 * z;
    j0 = term0, j1 = term1;
    for (int k = 1; k < 200; ++k) {
      term0 *= -0.25 * z * z / (double(k) * k);
      term1 *= -0.25 * z * z / (double(k) * (k + 1));
      j0 += term0, j1 += term1;
    }
    EXPECT_LT(std::abs(bessel_j0(z) - j0) / std::abs(j0), 1e-9) << x;
    EXPECT_LT(std::abs(bessel_j1(z) - j1) / std::abs(j1), 1e-9) << x;
  }
  EXPECT_THROW(bessel_j0(kI32 * 1000.0), vsph::Error);
}

TEST(WomersleyProfile, ShapeHasUnitMeanAndVanishesAtTheWall) {
  for (double alpha : {0.0, 0.3, 3.0, 12.0, 24.9, 25.1, 40.0, 80.0}) {
    const double re = disc_mean([&](double s) { return WomersleyProfile::shape(alpha, s).real(); });
    const double im = disc_mean([&](double s) { return WomersleyProfile::shape(alpha, s).imag(); });
    EXPECT_NEAR(re, 1.0, 2e-6) << alpha;
    EXPECT_NEAR(im, 0.0, 2e-6) << alpha;
    EXPECT_LT(std::abs(WomersleyProfile::shape(alpha, 1.0)), 1e-12) << alpha;
  }
}

TEST(WomersleyProfile, SingleHarmonicCarriesTheWaveformsMean) {
  // U(t) = 0.3 + 0.5 cos(w t - 0.4): aorta-like R = 12.5 mm, blood, T = 0.8 s (alpha_1 ~ 20.8).
  const double T = 0.8, w = 2 * kPi / T;
  auto U = [&](double t) { return 0.3 + 0.5 * std::cos(w * t - 0.4); };
  WomersleyProfile p(U, T, 0.0125, 1060.0, 3e-3, 4);
  EXPECT_NEAR(p.alpha(1), 0.0125 * std::sqrt(w * 1060.0 / 3e-3), 1e-12);
  EXPECT_NEAR(p.coefficient(0).real(), 0.3, 1e-12);
  EXPECT_NEAR(std::abs(p.coefficient(1)), 0.25, 1e-12);
  EXPECT_LT(std::abs(p.coefficient(2)), 1e-12);
  for (double t : {0.0, 0.13, 0.31, 0.55, 0.79, 1.7}) {
    EXPECT_NEAR(p.mean(t), U(t), 1e-12) << t;
    EXPECT_NEAR(disc_mean([&](double s) { return p.velocity(s, t); }), U(t), 1e-6) << t;
    EXPECT_NEAR(p.velocity(1.0, t), 0.0, 1e-12) << t;
  }
}

TEST(WomersleyProfile, LowAlphaIsPoiseuilleInPhase) {
  // The departure from the parabola is O(alpha^2) (-i alpha^2 / 24 on the axis): it falls
  // 4-fold when alpha halves.
  for (double s : {0.0, 0.3, 0.7, 0.95}) {
    const cd d1 = WomersleyProfile::shape(0.1, s) - 2.0 * (1 - s * s);
    const cd d2 = WomersleyProfile::shape(0.05, s) - 2.0 * (1 - s * s);
    EXPECT_LT(std::abs(d1), 0.1 * 0.1 / 10) << s;
    EXPECT_NEAR(std::abs(d1) / std::abs(d2), 4.0, 0.01) << s;
  }
  EXPECT_NEAR(WomersleyProfile::shape(0.05, 0.0).imag(), -0.05 * 0.05 / 24, 1e-8);
  // A slow cycle in a thin tube: the profile at every time is the parabola times U(t).
  const double T = 1000.0, w = 2 * kPi / T;
  WomersleyProfile p([&](double t) { return std::sin(w * t); }, T, 1e-3, 1000.0, 1e-3, 3);
  EXPECT_LT(p.alpha(1), 0.1);
  for (double t : {100.0, 370.0})
    for (double s : {0.0, 0.5, 0.9})
      EXPECT_NEAR(p.velocity(s, t), std::sin(w * t) * 2.0 * (1 - s * s), 5e-4) << t << " " << s;
}

TEST(WomersleyProfile, HighAlphaIsFlatInTheCoreWithAWallLayerLeading45Degrees) {
  const double alpha = 60.0;
  const cd core = WomersleyProfile::shape(alpha, 0.0);
  // Flat core of magnitude ~ 1 / (1 - 2 sqrt(2)/alpha) ... close to the plug 1.
  EXPECT_NEAR(std::abs(core), 1.0, 0.06);
  for (double s : {0.2, 0.5, 0.8})
    EXPECT_LT(std::abs(WomersleyProfile::shape(alpha, s) - core), 1e-3);
  // Stokes layer 1 - exp(-(1 + i) eta), eta = (1 - s) alpha / sqrt(2): the wall layer leads
  // the core by pi/4 as eta -> 0 (and the wall shear with it).
  for (double eta : {0.01, 0.05}) {
    const double s = 1.0 - eta * std::sqrt(2.0) / alpha;
    const double lead = std::arg(WomersleyProfile::shape(alpha, s) / core);
    const double stokes = std::arg(1.0 - std::exp(-cd(1.0, 1.0) * eta));
    EXPECT_NEAR(lead, stokes, 0.02) << eta;
    EXPECT_NEAR(lead, kPi / 4, 0.05) << eta;
  }
}

TEST(WomersleyProfile, DiscreteNormalisationAndBadInputs) {
  const double T = 0.8, w = 2 * kPi / T;
  auto U = [&](double t) { return 1.0 + std::cos(w * t); };
  WomersleyProfile p(U, T, 0.01, 1060.0, 3e-3, 2);
  std::vector<double> s{0.1, 0.35, 0.6, 0.8, 0.97};
  p.normalise(s);
  for (double t : {0.0, 0.2, 0.5}) {
    double sum = 0.0;
    for (double v : s) sum += p.velocity(v, t);
    EXPECT_NEAR(sum / s.size(), U(t), 1e-12) << t;
  }
  EXPECT_THROW(p.normalise({}), vsph::Error);
  EXPECT_THROW(WomersleyProfile(U, T, 0.01, 1060.0, 0.0, 2), vsph::Error);
  EXPECT_THROW(WomersleyProfile(U, T, 0.01, 1060.0, 3e-3, -1), vsph::Error);
  EXPECT_THROW(WomersleyProfile(U, 0.0, 0.01, 1060.0, 3e-3, 2), vsph::Error);
  EXPECT_THROW(WomersleyProfile(U, T, 0.5, 1060.0, 3e-3, 100), vsph::Error);  // alpha > 600
}

TEST(WomersleyProfile, CaseInletBuildsItFromTheSchema) {
  auto schema = vsph::Schema::make();
  vsph::solver::declare_fluid(*schema);
  const double radius = 0.0125;
  vsph::solver::boundary::Opening in, out;
  in.name = "in", in.kind = "inlet", in.area = kPi * radius * radius;
  out.name = "out", out.kind = "outlet", out.area = in.area;
  auto conditions = [&](const vsph::json& inlet, double viscosity) {
    const vsph::Config c = schema->load({{"inlet", inlet}}, "solver");
    return vsph::solver::boundary::case_conditions(c.section("inlet"), c.section("outlets"),
                                                   {in, out}, {}, 0.8, 1060.0, viscosity);
  };
  const auto cond = conditions({{"profile", "womersley"}, {"womersley_harmonics", 6}}, 3e-3);
  const auto& w = cond.at("in").womersley;
  ASSERT_TRUE(w);
  EXPECT_EQ(w->harmonics(), 6);
  EXPECT_NEAR(w->alpha(1), radius * std::sqrt(2 * kPi / 0.8 * 1060.0 / 3e-3), 1e-9);
  // Aortic default (peak 1 m/s, systole 0.3 s of 0.8 s; sin^2 / cos^2 halves): mean 0.1875.
  EXPECT_NEAR(w->coefficient(0).real(), 0.1875, 1e-6);
  EXPECT_FALSE(cond.at("out").womersley);
  EXPECT_FALSE(conditions({{"profile", "parabolic"}}, 3e-3).at("in").womersley);
  EXPECT_THROW(conditions({{"profile", "square"}}, 3e-3), vsph::Error);
  EXPECT_THROW(conditions({{"profile", "womersley"}, {"womersley_harmonics", 51}}, 3e-3),
               vsph::Error);
  EXPECT_THROW(conditions({{"profile", "womersley"}}, 0.0), vsph::Error);
  try {
    conditions({{"profile", "womersley"}}, 0.0);
  } catch (const vsph::Error& e) {
    EXPECT_NE(std::string(e.what()).find("solver.inlet.profile womersley"), std::string::npos)
        << e.what();
  }
}

TEST(WomersleyProfile, InletBufferCarriesTheWaveformsSeries) {
  // A round inlet (R = 6 dp, normal -z) with its buffer slab z in [0, 4 dp) and fluid above:
  // the buffer particles' mean imposed velocity is the waveform's series at every time.
  using namespace vsph::solver;
  const double dp = 1e-3, radius = 6 * dp, T = 0.8, w = 2 * kPi / T;
  System s;
  s.store.add_body("fluid", "fluid");
  s.store.add_body("inlet_buffer", "fluid", {{"depth", 4 * dp}});
  s.store.add_real("position", 3, "m");
  std::vector<std::array<double, 3>> pts;
  for (int i = -6; i < 6; ++i)
    for (int j = -6; j < 6; ++j)
      for (int k = 0; k < 10; ++k) {
        const double x = (i + 0.5) * dp, y = (j + 0.5) * dp;
        if (x * x + y * y < radius * radius) pts.push_back({x, y, (k + 0.5) * dp});
      }
  for (int b = 0; b < 2; ++b) {
    size_t n = 0, at;
    for (const auto& q : pts) n += (q[2] < 4 * dp) == (b == 1);
    at = s.store.append(b, n);
    double* x = s.store.real("position");
    for (const auto& q : pts)
      if ((q[2] < 4 * dp) == (b == 1)) {
        for (int a = 0; a < 3; ++a) x[3 * at + a] = q[static_cast<size_t>(a)];
        ++at;
      }
  }
  s.store.add_real("velocity", 3, "m/s");
  s.store.add_real("density", 1, "kg/m^3");
  s.store.add_real("mass", 1, "kg");
  s.store.add_int("opening_id", 1, "1");
  s.store.attributes["openings"] = {{{"name", "in"},
                                     {"kind", "inlet"},
                                     {"centre", {0, 0, 0}},
                                     {"normal", {0, 0, -1}},
                                     {"area", kPi * radius * radius},
                                     {"diameter", 2 * radius}}};
  Domain dom;
  dom.lo = {-8 * dp, -8 * dp, -4 * dp};
  dom.hi = {8 * dp, 8 * dp, 14 * dp};
  s.spacing = dp;
  s.configure(dom, 1.4 * dp, 3);
  s.grid.sort(s.store);
  std::fill_n(s.store.real("density"), s.store.size(), 1000.0);
  std::fill_n(s.store.real("mass"), s.store.size(), 1000.0 * dp * dp * dp);
  std::fill_n(s.store.ints("opening_id"), s.store.size(), 0);
  boundary::OpenBoundaryParams p;
  p.eos.rho0 = 1000, p.eos.c0 = 10;
  boundary::OpeningCondition in;
  in.type = boundary::OpeningCondition::Type::Velocity;
  auto U = [&](double t) { return 0.4 + 0.3 * std::sin(w * t) - 0.1 * std::cos(2 * w * t); };
  in.velocity = U;
  in.profile = "womersley";
  in.womersley = std::make_shared<WomersleyProfile>(U, T, radius, 1000.0, 3e-3, 3);
  p.conditions = {{"in", in}};
  boundary::OpenBoundaryModel ob(p);
  ob.setup(s);
  const BodyRange& br = s.store.body("inlet_buffer");
  for (double t : {0.0, 0.15, 0.42}) {
    s.eval_time = t;
    ob.compute(s);
    const double* v = s.store.real("velocity");
    double sum = 0.0;
    for (size_t i = br.begin; i < br.end; ++i) {
      EXPECT_EQ(v[3 * i], 0.0);
      sum += v[3 * i + 2];
    }
    EXPECT_NEAR(sum / static_cast<double>(br.end - br.begin), U(t), 1e-12) << t;
  }
  in.womersley.reset();
  p.conditions = {{"in", in}};
  EXPECT_THROW(boundary::OpenBoundaryModel(p).setup(s), vsph::Error);  // no harmonics
}
