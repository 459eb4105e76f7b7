// Windows on saved times, trapezoid, crossings, statistics.
#include <gtest/gtest.h>

#include "valvesph/core/check.hpp"
#include "valvesph/metrics/statistics.hpp"
#include "valvesph/metrics/time_series.hpp"

using namespace vsph::metrics;

TEST(TimeSeries, CycleLongerThanSimulatedTimeNamesBoth) {
  std::vector<double> t{0.0, 0.1, 0.5};
  try {
    window_nodes(t, 0.0, 0.8);
    FAIL() << "no error";
  } catch (const vsph::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "cycle [0, 0.8] s is not inside the simulated time [0, 0.5] s");
  }
}

TEST(TimeSeries, NodesTrapezoidAndCrossing) {
  std::vector<double> t{0.0, 0.2, 0.6, 1.0};
  std::vector<double> v{0.0, 2.0, 2.0, 0.0};
  auto nodes = window_nodes(t, 0.1, 0.8);
  ASSERT_EQ(nodes.size(), 4u);
  auto nv = at_nodes(nodes, v);
  EXPECT_DOUBLE_EQ(nv.front(), 1.0);
  EXPECT_DOUBLE_EQ(nv.back(), 1.0);
  // Piecewise-linear integral over [0.1, 0.8]: 0.15 + 0.8 + 0.3 = 1.25.
  EXPECT_NEAR(trapezoid(node_times(nodes), nv), 1.25, 1e-12);
  EXPECT_NEAR(*first_crossing(t, v, 1.0, true), 0.1, 1e-12);
  EXPECT_NEAR(*first_crossing(t, v, 1.0, false), 0.8, 1e-12);
  EXPECT_FALSE(first_crossing(t, v, 3.0, true));
  EXPECT_EQ(nearest_index(t, 0.45), 2u);
}

TEST(Statistics, SummaryAndPercentile) {
  std::vector<double> v{5, 1, 4, 2, 3};
  Summary s = summarize(v);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_DOUBLE_EQ(s.median, 3.0);
  EXPECT_DOUBLE_EQ(s.max, 5.0);
  EXPECT_EQ(s.argmax, 0u);
  EXPECT_DOUBLE_EQ(s.p95, 4.8);  // type 7: 1 + 0.95 * 4 = 4.8 -> between 4 and 5
  EXPECT_DOUBLE_EQ(weighted_mean({1, 3}, {3, 1}), 1.5);
  EXPECT_THROW(summarize({}), vsph::Error);
}

// A series crossing zero between samples: its positive and negative parts integrate exactly
// (triangles cut at the crossing), and a kept window counts only its pieces.
TEST(TimeSeries, PartIntegralsSplitAtCrossingsAndBreaks) {
  std::vector<double> t{0.0, 1.0, 2.0, 4.0};
  std::vector<double> v{2.0, -2.0, -2.0, 2.0};
  // Crossings at 0.5 and 3.0; positive part 0.5 + 1, negative 0.5 + 2 + 1.
  EXPECT_EQ(crossings(t, v, 0.0), (std::vector<double>{0.5, 3.0}));
  EXPECT_NEAR(part_integral(t, v, +1), 1.5, 1e-12);
  EXPECT_NEAR(part_integral(t, v, -1), 3.5, 1e-12);
  EXPECT_NEAR(value_at(t, v, 3.5), 1.0, 1e-12);
  // Only t > 1.5 kept: the negative part is 1 on [1.5, 2] and 1 on [2, 3].
  EXPECT_NEAR(part_integral(t, v, -1, {1.5}, [](double m) { return m > 1.5; }), 2.0, 1e-12);
  EXPECT_NEAR(part_integral(t, v, -1, {}, [](double) { return false; }), 0.0, 1e-12);
}
