#include "valvesph/metrics/line_probe.hpp"

#include <algorithm>
#include <cmath>

#include "valvesph/core/check.hpp"
#include "valvesph/core/kernel.hpp"
#include "valvesph/core/point_grid.hpp"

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

LineValues interpolate(const FluidCloud& f, const std::vector<Vec3>& points, double h) {
  VSPH_CHECK(h > 0, "line sampling: smoothing length must be positive");
  const size_t n = f.volume.size();
  const bool has_p = !f.pressure.empty();
  const WendlandC2 kernel(h);
  std::vector<Vec3> xs(n);
  for (size_t j = 0; j < n; ++j)
    xs[j] = Vec3(f.position[3 * j], f.position[3 * j + 1], f.position[3 * j + 2]);
  const PointGrid grid(xs, kernel.support());
  LineValues out;
  for (const Vec3& x : points) {
    double w_sum = 0, p = 0;
    Vec3 u = Vec3::Zero();
    grid.for_each_within(x, kernel.support(), [&](int32_t j) {
      const double w = f.volume[j] * kernel.w((x - xs[j]).norm());
      w_sum += w;
      u += w * Vec3(f.velocity[3 * j], f.velocity[3 * j + 1], f.velocity[3 * j + 2]);
      if (has_p) p += w * f.pressure[j];
    });
    const bool any = w_sum > 0;
    out.velocity.push_back(any ? Vec3(u / w_sum) : Vec3::Constant(std::nan("")));
    out.pressure.push_back(any && has_p ? p / w_sum : std::nan(""));
    out.kernel_sum.push_back(w_sum);
  }
  return out;
}

}  // namespace vsph::metrics
