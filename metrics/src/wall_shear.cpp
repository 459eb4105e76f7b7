#include "valvesph/metrics/wall_shear.hpp"

#include <cmath>
#include <limits>

namespace vsph::metrics {

WssIndices wss_indices(const std::vector<Node>& nodes, const std::vector<Vec3>& history) {
  const double T = nodes.back().t - nodes.front().t;
  double int_mag = 0.0;
  Vec3 int_vec = Vec3::Zero();
  for (size_t i = 0; i + 1 < nodes.size(); ++i) {
    auto value = [&](const Node& n) {
      return Vec3((1.0 - n.a) * history[n.k0] + n.a * history[n.k1]);
    };
    Vec3 a = value(nodes[i]), b = value(nodes[i + 1]);
    double dt = nodes[i + 1].t - nodes[i].t;
    int_mag += 0.5 * dt * (a.norm() + b.norm());
    int_vec += 0.5 * dt * (a + b);
  }
  WssIndices r;
  // TAWSS = (1/T) int_0^T |tau_w| dt (aortic SPH-FSI paper, seeds/001, eq. 18).
  r.tawss = int_mag / T;
  // OSI = 1/2 (1 - |int tau_w dt| / int |tau_w| dt) (seeds/001 eq. 19; Ku et al. 1985).
  r.osi = int_mag > 0.0 ? 0.5 * (1.0 - int_vec.norm() / int_mag) : 0.0;
  const double inf = std::numeric_limits<double>::infinity();
  // ECAP = OSI / TAWSS (seeds/001 eq. 20; Di Achille et al. 2014).
  r.ecap = r.tawss > 0.0 ? r.osi / r.tawss : inf;
  // RRT = 1 / ((1 - 2 OSI) TAWSS) (Himburg et al. 2004).
  double d = (1.0 - 2.0 * r.osi) * r.tawss;
  r.rrt = d > 0.0 ? 1.0 / d : inf;
  return r;
}

}  // namespace vsph::metrics
