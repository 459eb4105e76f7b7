#include "valvesph/metrics/separation.hpp"

#include <algorithm>
#include <cmath>

#include "valvesph/core/check.hpp"
#include "valvesph/core/point_grid.hpp"

namespace vsph::metrics {

double point_segment_distance(const Vec3& q, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0 ? std::clamp((q - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (q - (a + s * ab)).norm();
}

Separation separation(const SeparationInput& in, const SeparationParams& p) {
  const size_t n = in.x.size();
  VSPH_CHECK(in.x_ref.size() == n && in.leaflet.size() == n,
             "separation: positions, reference positions and leaflet ids differ in length");
  VSPH_CHECK(in.fixed.empty() || in.fixed.size() == n,
             "separation: fixed flags and positions differ in length");
  VSPH_CHECK(in.chord_tip.size() == in.chord_anchor.size(),
             "separation: chord tips and anchors differ in length");
  VSPH_CHECK(p.contact_distance > 0 && p.exclusion >= 0 && p.search >= p.contact_distance,
             "separation: need contact distance > 0 and search >= contact distance, got "
                 << p.contact_distance << " and " << p.search);
  const double inside = p.inside_fraction * p.contact_distance, ex2 = p.exclusion * p.exclusion;
  Separation r;
  r.leaflets = r.self = r.chords = p.search;
  std::vector<char> in_other(n, 0), in_self(n, 0), in_chord(n, 0);
  if (n == 0) return r;

  const PointGrid grid(in.x, p.search);
  for (size_t i = 0; i < n; ++i)
    grid.for_each_within(
        in.x[i], p.search,
        [&](int32_t j) {
          const double d = (in.x[i] - in.x[j]).norm();
          if (in.leaflet[i] != in.leaflet[j]) {
            // at the commissures the leaflets meet on the prescribed annulus
            if (!in.fixed.empty() && (in.fixed[i] || in.fixed[j])) return;
            r.leaflets = std::min(r.leaflets, d);
            if (d < inside) in_other[i] = in_other[j] = 1;
          } else if ((in.x_ref[i] - in.x_ref[j]).squaredNorm() > ex2) {
            r.self = std::min(r.self, d);
            if (d < inside) in_self[i] = in_self[j] = 1;
          }
        },
        int32_t(i));

  // Along each chord, samples `search` apart: a particle within `search` of the segment lies
  // within 1.12 search of a sample, so the grid is queried at 1.2 search.
  const double reach = 1.2 * p.search;
  const PointGrid coarse(in.x, reach);
  for (size_t c = 0; c < in.chord_tip.size(); ++c) {
    const int a = in.chord_anchor[c];
    VSPH_CHECK(a >= 0 && size_t(a) < n,
               "separation: chord " << c << " anchor " << a << " is not a leaflet particle");
    const Vec3 tip = in.chord_tip[c], end = in.x[a];
    const int samples = int(std::ceil((end - tip).norm() / p.search)) + 1;
    for (int k = 0; k <= samples; ++k) {
      const Vec3 q = tip + (end - tip) * (double(k) / samples);
      coarse.for_each_within(q, reach, [&](int32_t j) {
        if ((in.x_ref[j] - in.x_ref[a]).squaredNorm() < ex2) return;  // the chord's insertion
        const double d = point_segment_distance(in.x[j], tip, end);
        r.chords = std::min(r.chords, d);
        if (d < inside) in_chord[j] = 1;
      });
    }
  }
  for (size_t i = 0; i < n; ++i) {
    r.leaflets_inside += in_other[i];
    r.self_inside += in_self[i];
    r.chords_inside += in_chord[i];
  }
  return r;
}

}  // namespace vsph::metrics
