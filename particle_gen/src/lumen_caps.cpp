#include "valvesph/particle_gen/lumen_caps.hpp"

#include <algorithm>
#include <cmath>

#include "valvesph/core/check.hpp"

namespace vsph::pgen {

LumenCaps find_caps(const SurfaceIndex& S, const std::vector<Opening>& openings, double dp) {
  const TriMesh& mesh = S.mesh();
  const size_t nf = mesh.tris.size(), no = openings.size();
  LumenCaps c;
  c.wall_face.assign(nf, true);
  c.faces.assign(no, 0);
  c.beyond.assign(no, 0.0);
  c.mistagged.assign(no, 0);
  std::vector<int> cap_of(nf, -1);
  auto centroid = [&](size_t f) {
    return Vec3((mesh.points[mesh.tris[f][0]] + mesh.points[mesh.tris[f][1]] +
                 mesh.points[mesh.tris[f][2]]) /
                3.0);
  };
  // Tagged by the segmentation, where the tag agrees with the opening's plane.
  const auto tag = mesh.cell_data.find("opening_id");
  for (size_t f = 0; f < nf && tag != mesh.cell_data.end(); ++f) {
    const int o = tag->second[f];
    if (o < 0) continue;
    VSPH_CHECK(size_t(o) < no, mesh.name << ": opening_id " << o << " of triangle " << f
                                         << " names no opening in landmarks.json");
    // In the plane: its normal within 25 degrees of the opening's, or its corners within
    // dp / 10 of the plane (a sliver of a flat cap has no trustworthy normal).
    double off = 0;
    for (int v = 0; v < 3; ++v)
      off = std::max(
          off,
          std::abs((mesh.points[mesh.tris[f][v]] - openings[o].centre).dot(openings[o].normal)));
    if (std::abs(S.face_normal(int(f)).dot(openings[o].normal)) > std::cos(25 * M_PI / 180) ||
        off <= 0.1 * dp)
      cap_of[f] = o;
    else
      ++c.mistagged[o];
  }
  for (size_t f = 0; f < nf; ++f)
    if (cap_of[f] >= 0) ++c.faces[cap_of[f]];
  // Openings without (usable) tags: the flat triangles in and near the opening plane.
  for (size_t o = 0; o < no; ++o) {
    if (c.faces[o] > 0) continue;
    const Opening& op = openings[o];
    for (size_t f = 0; f < nf; ++f) {
      if (cap_of[f] >= 0) continue;
      const Vec3 r = centroid(f) - op.centre;
      const double off = r.dot(op.normal);
      if (std::abs(off) < std::max(0.25 * dp, 0.25 * op.diameter) &&
          std::abs(S.face_normal(int(f)).dot(op.normal)) > std::cos(18 * M_PI / 180) &&
          (r - off * op.normal).norm() < 0.75 * op.diameter) {
        cap_of[f] = int(o);
        ++c.faces[o];
      }
    }
    VSPH_CHECK(c.faces[o] > 0, "landmarks.json: openings["
                                   << o << "] '" << op.name << "': plane does not cut " << mesh.name
                                   << " (no flat cap triangles in the opening plane)");
  }
  for (size_t f = 0; f < nf; ++f) {
    const int o = cap_of[f];
    if (o < 0) continue;
    c.wall_face[f] = false;
    for (int v = 0; v < 3; ++v)
      c.beyond[o] = std::max(
          c.beyond[o], (mesh.points[mesh.tris[f][v]] - openings[o].centre).dot(openings[o].normal));
  }
  return c;
}

}  // namespace vsph::pgen
