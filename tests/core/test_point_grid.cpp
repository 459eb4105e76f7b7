// Cell list against brute force.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "valvesph/core/point_grid.hpp"

using vsph::PointGrid;
using Vec3 = PointGrid::Vec3;

TEST(PointGrid, MatchesBruteForce) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 2.0);
  std::vector<Vec3> pts(2000);
  for (Vec3& p : pts) p = Vec3(u(rng), u(rng), 0.3 * u(rng));
  const double r = 0.17;
  PointGrid grid(pts, r);
  for (size_t i = 0; i < pts.size(); i += 7) {
    std::vector<int> a, b, above, b_above;
    grid.for_each_within(pts[i], r, [&](int j) { a.push_back(j); });
    grid.for_each_within(
        pts[i], r, [&](int j) { above.push_back(j); }, int32_t(i));
    for (size_t j = 0; j < pts.size(); ++j)
      if ((pts[j] - pts[i]).norm() < r) {
        b.push_back(int(j));
        if (j > i) b_above.push_back(int(j));
      }
    std::sort(a.begin(), a.end());
    std::sort(above.begin(), above.end());
    EXPECT_EQ(a, b) << i;
    EXPECT_EQ(above, b_above) << i;  // only the points after i (a self-search's pairs once)
  }
  // a query outside the cloud is fine
  int hits = 0;
  grid.for_each_within(Vec3(10, 10, 10), r, [&](int) { ++hits; });
  EXPECT_EQ(hits, 0);
}
