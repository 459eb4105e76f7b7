#include "valvesph/particle_gen/cell_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vsph::pgen {

CellList::CellList(const std::vector<Vec3>& points, double cell) : points_(points), cell_(cell) {
  std::vector<std::pair<uint64_t, uint32_t>> keyed(points.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < long(points.size()); ++i)
    keyed[i] = {key(coord(points[i].x()), coord(points[i].y()), coord(points[i].z())), uint32_t(i)};
  std::sort(keyed.begin(), keyed.end());
  order_.resize(points.size());
  cells_.reserve(points.size() / 8 + 16);
  for (size_t q = 0; q < keyed.size(); ++q) {
    order_[q] = keyed[q].second;
    if (q == 0 || keyed[q].first != keyed[q - 1].first)
      cells_[keyed[q].first] = {uint32_t(q), uint32_t(q)};
    cells_[keyed[q].first].second = uint32_t(q + 1);
  }
}

double CellList::nearest_distance(const Vec3& p, long self) const {
  double best = cell_ * cell_;
  bool found = false;
  for_neighbours(p, cell_, [&](uint32_t j, double d2) {
    if (static_cast<long>(j) == self) return;
    if (d2 < best || !found) best = std::min(best, d2);
    found = true;
  });
  return found ? std::sqrt(best) : std::numeric_limits<double>::infinity();
}

double smallest_distance(const std::vector<Vec3>& points, double cap) {
  if (points.size() < 2) return std::numeric_limits<double>::infinity();
  CellList cl(points, cap);
  double best = std::numeric_limits<double>::infinity();
#pragma omp parallel for reduction(min : best) schedule(static)
  for (long i = 0; i < static_cast<long>(points.size()); ++i)
    best = std::min(best, cl.nearest_distance(points[i], i));
  return best;
}

double smallest_distance(const std::vector<Vec3>& a, const std::vector<Vec3>& b, double cap) {
  if (a.empty() || b.empty()) return std::numeric_limits<double>::infinity();
  CellList cl(b, cap);
  double best = std::numeric_limits<double>::infinity();
#pragma omp parallel for reduction(min : best) schedule(static)
  for (long i = 0; i < static_cast<long>(a.size()); ++i)
    best = std::min(best, cl.nearest_distance(a[i]));
  return best;
}

}  // namespace vsph::pgen
