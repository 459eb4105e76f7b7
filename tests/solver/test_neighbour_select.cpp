// select_within (the fluid's neighbour gather) against CellGrid::for_each_neighbour: the same
// neighbours in the same order, with the separations and r^2 of the grid rounded to the list's
// type, in open and periodic boxes, over runs longer than one 64-candidate block.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "valvesph/solver/cell_grid.hpp"
#include "valvesph/solver/neighbour_list.hpp"

using namespace vsph::solver;

namespace {

template <class T>
void check(std::array<bool, 3> periodic) {
  Domain d;
  d.lo = {-0.1, 0.0, 0.2};
  d.hi = {0.4, 0.37, 0.55};
  d.periodic = periodic;
  ParticleStore s;
  const int a = s.add_body("fluid", "fluid"), b = s.add_body("wall", "boundary");
  s.add_real("position", 3, "m");
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const size_t n = 4000;
  s.append(a, n / 2);
  s.append(b, n - n / 2);
  double* x = s.real("position");
  for (size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) x[3 * i + k] = d.lo[k] + u(rng) * d.length(k);
  CellGrid g(d, 0.11);
  ASSERT_EQ(g.sort(s), CellGrid::npos);
  const double* xs = s.real("position");
  SoaPositions soa;
  soa.assign(xs, n);
  const double r2max = g.radius() * g.radius();
  std::vector<uint32_t> J;
  std::vector<T> dx, dy, dz, r2;
  size_t total = 0, longest_run = 0;
  for (BodyMask mask : {kAllBodies, body_bit(b)})
    for (size_t i = 0; i < n; ++i) {
      struct Pair {
        size_t j;
        double dx, dy, dz, r2;
      };
      std::vector<Pair> want;
      g.for_each_neighbour(xs + 3 * i, xs, mask, i,
                           [&](size_t j, double ddx, double ddy, double ddz, double rr) {
                             want.push_back({j, ddx, ddy, ddz, rr});
                           });
      size_t c = 0;
      g.for_each_run(
          xs + 3 * i, mask, [&](uint32_t j0, uint32_t j1, double px, double py, double pz) {
            longest_run = std::max<size_t>(longest_run, j1 - j0);
            const size_t need = c + (j1 - j0);
            if (J.size() < need)
              J.resize(need), dx.resize(need), dy.resize(need), dz.resize(need), r2.resize(need);
            const double p[3] = {px, py, pz};
            c += select_within(soa, j0, j1, p, r2max, static_cast<uint32_t>(i), J.data() + c,
                               dx.data() + c, dy.data() + c, dz.data() + c, r2.data() + c);
          });
      ASSERT_EQ(c, want.size()) << "particle " << i;
      for (size_t k = 0; k < c; ++k) {
        ASSERT_EQ(J[k], want[k].j) << "particle " << i << ", neighbour " << k;
        EXPECT_EQ(dx[k], static_cast<T>(want[k].dx));
        EXPECT_EQ(dy[k], static_cast<T>(want[k].dy));
        EXPECT_EQ(dz[k], static_cast<T>(want[k].dz));
        EXPECT_EQ(r2[k], static_cast<T>(want[k].r2));
      }
      total += c;
    }
  EXPECT_GT(total, 20 * n);         // real neighbourhoods
  EXPECT_GT(longest_run, 2 * 64u);  // runs span several blocks
}

}  // namespace

TEST(NeighbourSelect, MatchesGridOpenBoxFloat) { check<float>({false, false, false}); }
TEST(NeighbourSelect, MatchesGridPeriodicFloat) { check<float>({true, false, true}); }
TEST(NeighbourSelect, MatchesGridOpenBoxDouble) { check<double>({false, false, false}); }
TEST(NeighbourSelect, MatchesGridPeriodicDouble) { check<double>({true, true, true}); }
