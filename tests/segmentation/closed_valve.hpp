// A closed mitral valve label map with known geometry, where the anterior leaflet reaches far
// past the valve centre, as in a network's prediction of the shared 008 valve: a flat
// elliptic annulus (44 by 36 mm, label 1, a 2 mm tube), an anterior leaflet (2) attached along
// 200 degrees of it whose middle runs 8 mm past the centre and 12 mm deep, and a short posterior
// leaflet (3) hanging inwards; leaflets are ruled sheets 2 mm thick, voxels 0.5 mm.
#pragma once
#include <Eigen/Geometry>
#include <cmath>

#include "valvesph/segmentation/label_grid.hpp"

namespace segtest {

struct ClosedValve {
  vsph::seg::LabelGrid grid;
  double anterior_length = 0;  // of the anterior sheet's middle line
  double anterior_area = 0;    // of the sheet, with the 1 mm the label runs on past its free edge
};

inline ClosedValve closed_valve() {
  using Eigen::Vector3d;
  const double a = 22, b = 18, t0 = -0.17, past = 8, depth = 12, h = 0.5;
  const double pi = std::acos(-1.0);
  auto ring = [&](double t) { return Vector3d(a * std::cos(t), b * std::sin(t), 0); };
  auto w = [&](double t) { return std::sin((t - t0) / (pi - 2 * t0) * pi); };  // 0 at ends
  // Anterior sheet: from the ring at t in [t0, pi - t0] to its free edge, fraction v.
  auto anterior = [&](double t, double v) {
    const Vector3d A = ring(t);
    const Vector3d Q(A.x() * (1 - 0.3 * w(t)), A.y() - (A.y() + past) * w(t), depth * w(t));
    return Vector3d((1 - v) * A + v * Q);
  };
  auto posterior = [&](double t, double v) {  // t in [pi - t0, 2 pi + t0]
    const Vector3d B = ring(t);
    return Vector3d((1 - v) * B + v * (0.75 * B + Vector3d(0, 0, 8)));
  };
  ClosedValve cv;
  auto& g = cv.grid;
  g.spacing.setConstant(h);
  g.origin = Vector3d(-a - 4, -b - 4, -4);
  g.size = Eigen::Vector3i(static_cast<int>((2 * a + 8) / h), static_cast<int>((2 * b + 8) / h),
                           static_cast<int>((depth + 8) / h));
  g.labels.assign(static_cast<size_t>(g.size.prod()), 0);
  g.source = "closed valve";
  auto stamp = [&](const Vector3d& p, double r, int32_t label) {
    const Vector3d c = g.to_index(p);
    for (int k = static_cast<int>(c.z() - r / h) - 1; k <= c.z() + r / h + 1; ++k)
      for (int j = static_cast<int>(c.y() - r / h) - 1; j <= c.y() + r / h + 1; ++j)
        for (int i = static_cast<int>(c.x() - r / h) - 1; i <= c.x() + r / h + 1; ++i)
          if (g.inside(i, j, k) && (g.world(Vector3d(i, j, k)) - p).norm() <= r)
            g.labels[g.index(i, j, k)] = label;
  };
  const int nt = 1200, nv = 160;
  for (int it = 0; it <= nt; ++it)
    for (int iv = 0; iv <= nv; ++iv) {
      const double v = double(iv) / nv, s = double(it) / nt;
      stamp(anterior(t0 + s * (pi - 2 * t0), v), 1.0, 2);
      stamp(posterior(pi - t0 + s * (pi + 2 * t0), v), 1.0, 3);
    }
  for (int it = 0; it < 2 * nt; ++it) stamp(ring(2 * pi * it / (2 * nt)), 1.0, 1);
  cv.anterior_length = (anterior(pi / 2, 1) - anterior(pi / 2, 0)).norm();
  for (int it = 0; it < nt; ++it)  // the free edge's length x the 1 mm stamp radius
    cv.anterior_area += (anterior(t0 + (it + 1) * (pi - 2 * t0) / nt, 1) -
                         anterior(t0 + it * (pi - 2 * t0) / nt, 1))
                            .norm();
  const double dt = (pi - 2 * t0) / nt, dv = 1.0 / nv;  // area: |dP/dt x dP/dv| dt dv
  for (int it = 0; it < nt; ++it)
    for (int iv = 0; iv < nv; ++iv) {
      const double t = t0 + (it + 0.5) * dt, v = (iv + 0.5) * dv;
      const Vector3d pt = (anterior(t + 1e-4, v) - anterior(t - 1e-4, v)) / 2e-4;
      const Vector3d pv = (anterior(t, v + 1e-4) - anterior(t, v - 1e-4)) / 2e-4;
      cv.anterior_area += pt.cross(pv).norm() * dt * dv;
    }
  return cv;
}

}  // namespace segtest
