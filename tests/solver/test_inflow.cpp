#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "valvesph/core/check.hpp"
#include "valvesph/solver/inflow/waveform.hpp"
#include "valvesph/solver/inflow/windkessel_rcr.hpp"

using namespace vsph::solver::inflow;

TEST(Waveform, AorticPeaksAtPeakTimeAndRepeats) {
  Waveform w = Waveform::aortic(1.2, 0.8, 0.1, 0.3);
  EXPECT_NEAR(w(0.1), 1.2, 1e-12);
  EXPECT_NEAR(w(0.0), 0.0, 1e-12);
  EXPECT_EQ(w(0.5), 0.0);  // diastole
  EXPECT_NEAR(w(0.9), w(0.1), 1e-12);
  for (double t = 0; t < 0.8; t += 0.001) EXPECT_LE(w(t), 1.2 + 1e-12);
  EXPECT_THROW(Waveform::aortic(1, 0.8, 0.4, 0.3), vsph::Error);
}

TEST(Waveform, CsvInterpolatesWrapsAndRejectsBadRows) {
  std::string f = testing::TempDir() + "/wave.csv";
  std::ofstream(f) << "time_s,velocity_m_s\n0,0\n0.1,1\n0.4,0.5\n";
  Waveform w = Waveform::csv(f, 0.8);
  EXPECT_NEAR(w(0.05), 0.5, 1e-12);
  EXPECT_NEAR(w(0.25), 0.75, 1e-12);
  EXPECT_NEAR(w(0.6), 0.25, 1e-12);  // back to the first row over the cycle end
  EXPECT_NEAR(w(0.85), 0.5, 1e-12);
  std::ofstream(f) << "time_s,velocity_m_s\n0,0\n0.1,1\n0.05,0.5\n";
  EXPECT_THROW(Waveform::csv(f, 0.8), vsph::Error);
  EXPECT_THROW(Waveform::csv(f + ".missing", 0.8), vsph::Error);
}

TEST(Profile, ParabolicHasUnitMeanOverTheDisc) {
  double sum = 0, area = 0;
  for (double s = 0.0005; s < 1; s += 0.001) sum += profile_factor("parabolic", s) * s, area += s;
  EXPECT_NEAR(sum / area, 1.0, 1e-3);
  EXPECT_EQ(profile_factor("plug", 0.7), 1.0);
  EXPECT_THROW(profile_factor("square", 0.1), vsph::Error);
}

TEST(WindkesselRcr, SteadyFlowAndTimeConstant) {
  auto w = split_by_area({1e-4, 3e-4}, 1.2e8, 1e-8, 0.1, 0.0);
  ASSERT_EQ(w.size(), 2u);
  // Parallel resistances add up to the total; compliances add up.
  double R0 = w[0].Rp + w[0].Rd, R1 = w[1].Rp + w[1].Rd;
  EXPECT_NEAR(1 / (1 / R0 + 1 / R1), 1.2e8, 1.0);
  EXPECT_NEAR(w[0].C + w[1].C, 1e-8, 1e-20);
  const double Q = 1e-5, tau = w[0].Rd * w[0].C;
  WindkesselRcr a = w[0];
  a.advance(Q, tau);
  EXPECT_NEAR(a.pc, Q * a.Rd * (1 - std::exp(-1.0)), 1e-9 * Q * a.Rd);
  for (int k = 0; k < 100; ++k) a.advance(Q, tau);
  EXPECT_NEAR(a.pressure(Q), Q * R0, 1e-6 * Q * R0);
}
