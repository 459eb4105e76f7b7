#include "valvesph/reports/leaflet_surface.hpp"

#include <cmath>
#include <map>

namespace vsph::reports {

namespace {

using V3 = std::array<double, 3>;

double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

V3 unit(V3 v) {
  double n = std::sqrt(dot(v, v));
  return n > 0 ? V3{v[0] / n, v[1] / n, v[2] / n} : V3{0, 0, 1};
}

// Two unit vectors completing `a` to an orthonormal frame.
std::pair<V3, V3> plane_of(const V3& a) {
  V3 t = std::fabs(a[0]) < 0.9 ? V3{1, 0, 0} : V3{0, 1, 0};
  double d = dot(t, a);
  V3 e1 = unit({t[0] - d * a[0], t[1] - d * a[1], t[2] - d * a[2]});
  V3 e2{a[1] * e1[2] - a[2] * e1[1], a[2] * e1[0] - a[0] * e1[2], a[0] * e1[1] - a[1] * e1[0]};
  return {e1, e2};
}

// Cylindrical chart about the valve axis: (azimuth from the leaflet's mean direction x mean
// radius, axial position), or (.., radius) for a leaflet spread more radially than axially.
void chart(SheetPart& p, const V3& centre, const V3& axis) {
  auto [e1, e2] = plane_of(axis);
  const size_t n = p.value.size();
  std::vector<double> th(n), r(n), z(n);
  double sx = 0, sy = 0;
  for (size_t i = 0; i < n; ++i) {
    V3 d{p.reference_mm[3 * i] - centre[0], p.reference_mm[3 * i + 1] - centre[1],
         p.reference_mm[3 * i + 2] - centre[2]};
    double x = dot(d, e1), y = dot(d, e2);
    th[i] = std::atan2(y, x), r[i] = std::hypot(x, y), z[i] = dot(d, axis);
    sx += std::cos(th[i]), sy += std::sin(th[i]);
  }
  const double mid = std::atan2(sy, sx);
  double rmean = 0, rlo = 1e300, rhi = -1e300, zlo = 1e300, zhi = -1e300;
  for (size_t i = 0; i < n; ++i) {
    rmean += r[i] / n;
    rlo = std::min(rlo, r[i]), rhi = std::max(rhi, r[i]);
    zlo = std::min(zlo, z[i]), zhi = std::max(zhi, z[i]);
  }
  const bool axial = zhi - zlo >= rhi - rlo;
  p.chart.resize(2 * n);
  for (size_t i = 0; i < n; ++i) {
    double a = std::atan2(std::sin(th[i] - mid), std::cos(th[i] - mid));
    p.chart[2 * i] = rmean * a;
    p.chart[2 * i + 1] = axial ? z[i] : r[i];
  }
}

}  // namespace

std::optional<Sheets> leaflet_sheets(const LeafletState& s, const Body& pb, const V3& valve_axis,
                                     double spacing_m, std::string& why) {
  const size_t n = s.sigma1.size();
  if (!pb.has("reference_position") || !pb.has("layer") || !pb.has("leaflet_id"))
    return why = "particles.h5 leaflets lack reference_position, layer or leaflet_id", std::nullopt;
  if (pb.count != n)
    return why = "particles.h5 has " + std::to_string(pb.count) + " leaflet particles, the " +
                 "picture's state " + std::to_string(n),
           std::nullopt;
  const auto& layer = pb.at("layer").ints;
  const auto& lid = pb.at("leaflet_id").ints;
  const auto& ref = pb.at("reference_position").real;
  const int layers = pb.attributes.value("layers", 0);
  if (layers < 1 || n % layers != 0)
    return why = "particles.h5 leaflets record no layer count that divides the particles",
           std::nullopt;
  for (size_t i = 0; i < n; ++i)
    if (layer[i] != static_cast<int>(i % layers) || lid[i] != s.leaflet_id[i] ||
        lid[i] != lid[i - i % layers])
      return why = "the leaflet particles are not in the particles stage's column order",
             std::nullopt;
  Sheets out;
  out.layers = layers;
  out.columns = n / layers;
  out.max_edge_mm = 2.5 * spacing_m * 1e3;
  std::map<int, SheetPart> parts;
  V3 centre{0, 0, 0};
  for (size_t c = 0; c < out.columns; ++c) {
    SheetPart& p = parts[lid[c * layers]];
    p.leaflet_id = lid[c * layers];
    double v = 0, q[3] = {0, 0, 0}, rq[3] = {0, 0, 0};
    for (int k = 0; k < layers; ++k) {
      size_t i = c * layers + k;
      v += s.sigma1[i] / 1e3 / layers;
      for (int d = 0; d < 3; ++d) {
        q[d] += s.position[3 * i + d] * 1e3 / layers;
        rq[d] += ref[3 * i + d] * 1e3 / layers;
      }
    }
    p.value.push_back(v);
    p.column.push_back(c);
    for (int d = 0; d < 3; ++d) {
      p.points_mm.push_back(q[d]);
      p.reference_mm.push_back(rq[d]);
      centre[d] += rq[d] / out.columns;
    }
  }
  const V3 axis = unit(valve_axis);
  for (auto& [id, p] : parts) {
    chart(p, centre, axis);
    out.parts.push_back(std::move(p));
  }
  return out;
}

}  // namespace vsph::reports
