#include "valvesph/structure/solid_body.hpp"

namespace vsph::structure {

void SolidBody::add(const Vec3& X0, double vol, double m, int32_t body, bool is_fixed,
                    int32_t bond_group) {
  X.push_back(X0);
  x.push_back(X0);
  v.push_back(Vec3::Zero());
  volume.push_back(vol);
  mass.push_back(m);
  fixed.push_back(is_fixed ? 1 : 0);
  body_id.push_back(body);
  bond.push_back(bond_group);
  normal0.push_back(Vec3::Zero());
  area0.push_back(0.0);
  loaded.push_back(0);
}

void SolidBody::resize_derived() {
  const size_t n = size();
  force.assign(n, Vec3::Zero());
  F.assign(n, Mat3::Identity());
  PB.assign(n, simd::Columns3{});
  CB.assign(n, simd::Columns3{});
}

Vec3 SolidBody::momentum() const {
  Vec3 p = Vec3::Zero();
  for (size_t i = 0; i < size(); ++i) p += mass[i] * v[i];
  return p;
}

double SolidBody::kinetic_energy() const {
  double e = 0.0;
  for (size_t i = 0; i < size(); ++i) e += 0.5 * mass[i] * v[i].squaredNorm();
  return e;
}

}  // namespace vsph::structure
