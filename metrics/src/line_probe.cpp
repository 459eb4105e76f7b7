#include "valvesph/metrics/line_probe.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "valvesph/core/check.hpp"

namespace vsph::metrics {

std::vector<Vec3> line_points(const Line& line) {
  VSPH_CHECK(line.vertices.size() >= 2, "line " << line.name << ": needs at least two points");
  VSPH_CHECK(line.samples >= 2, "line " << line.name << ": needs at least two samples");
  std::vector<double> arc{0.0};
  for (size_t i = 1; i < line.vertices.size(); ++i)
    arc.push_back(arc.back() + (line.vertices[i] - line.vertices[i - 1]).norm());
  VSPH_CHECK(arc.back() > 0, "line " << line.name << ": its points coincide (zero length)");
  std::vector<Vec3> out;
  size_t seg = 1;
  for (long k = 0; k < line.samples; ++k) {
    const double s = arc.back() * double(k) / double(line.samples - 1);
    while (seg + 1 < arc.size() && arc[seg] < s) ++seg;
    const double len = arc[seg] - arc[seg - 1];
    const double t = len > 0 ? std::clamp((s - arc[seg - 1]) / len, 0.0, 1.0) : 0.0;
    out.push_back(line.vertices[seg - 1] + t * (line.vertices[seg] - line.vertices[seg - 1]));
  }
  return out;
}

namespace {

// Wendland C2 in 3-D (Wendland 1995; Dehnen & Aly 2012 normalisation for support 2h):
// W = 21 / (16 pi h^3) (1 - q/2)^4 (2q + 1), q = r / h < 2.
double wendland(double r, double h) {
  const double q = r / h;
  if (q >= 2.0) return 0.0;
  const double a = 1.0 - 0.5 * q;
  return 21.0 / (16.0 * M_PI * h * h * h) * a * a * a * a * (2.0 * q + 1.0);
}

struct CellHash {
  double cell;
  std::unordered_map<long long, std::vector<size_t>> cells;
  long long key(long i, long j, long k) const {
    return ((long long)(i & 0x1FFFFF) << 42) | ((long long)(j & 0x1FFFFF) << 21) | (k & 0x1FFFFF);
  }
  long idx(double x) const { return long(std::floor(x / cell)); }
};

}  // namespace

LineValues interpolate(const FluidCloud& f, const std::vector<Vec3>& points, double h) {
  VSPH_CHECK(h > 0, "line sampling: smoothing length must be positive");
  const size_t n = f.volume.size();
  const bool has_p = !f.pressure.empty();
  CellHash grid{2.0 * h, {}};
  for (size_t j = 0; j < n; ++j)
    grid.cells[grid.key(grid.idx(f.position[3 * j]), grid.idx(f.position[3 * j + 1]),
                        grid.idx(f.position[3 * j + 2]))]
        .push_back(j);
  LineValues out;
  for (const Vec3& x : points) {
    double w_sum = 0, p = 0;
    Vec3 u = Vec3::Zero();
    const long ci = grid.idx(x.x()), cj = grid.idx(x.y()), ck = grid.idx(x.z());
    for (long a = ci - 1; a <= ci + 1; ++a)
      for (long b = cj - 1; b <= cj + 1; ++b)
        for (long c = ck - 1; c <= ck + 1; ++c) {
          auto it = grid.cells.find(grid.key(a, b, c));
          if (it == grid.cells.end()) continue;
          for (size_t j : it->second) {
            const Vec3 xj(f.position[3 * j], f.position[3 * j + 1], f.position[3 * j + 2]);
            const double w = f.volume[j] * wendland((x - xj).norm(), h);
            if (w == 0.0) continue;
            w_sum += w;
            u += w * Vec3(f.velocity[3 * j], f.velocity[3 * j + 1], f.velocity[3 * j + 2]);
            if (has_p) p += w * f.pressure[j];
          }
        }
    const bool any = w_sum > 0;
    out.velocity.push_back(any ? Vec3(u / w_sum) : Vec3::Constant(std::nan("")));
    out.pressure.push_back(any && has_p ? p / w_sum : std::nan(""));
    out.kernel_sum.push_back(w_sum);
  }
  return out;
}

}  // namespace vsph::metrics
