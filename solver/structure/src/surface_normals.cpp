#include "valvesph/structure/surface_normals.hpp"

#include "valvesph/solver/parallel.hpp"

namespace vsph::structure {

void estimate_reference_normals(SolidBody& body, double threshold) {
  const long n = long(body.size());
  solver::parallel_for(0, size_t(n), [&](size_t i) {
    Vec3 s = Vec3::Zero();
    for (int32_t k = body.offset[i]; k < body.offset[i + 1]; ++k) {
      const RefPair& p = body.pairs[k];
      s += body.volume[p.j] * p.w * p.X.normalized();
    }
    const double len = s.norm();  // s points towards the neighbours, i.e. into the body
    body.normal0[i] = len >= threshold ? Vec3(-s / len) : Vec3::Zero();
  });
}

}  // namespace vsph::structure
