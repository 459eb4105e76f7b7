// Layered leaflet particles on a mid-surface (mitral leaflets, native aortic cusps): a regular
// distribution at the declared spacing (surface_sampler.hpp), then N layers through the
// thickness along the mid-surface normal; each particle represents area_i x thickness_i / N.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "valvesph/core/particles.hpp"
#include "valvesph/particle_gen/geometry.hpp"

namespace vsph::pgen {

struct LeafletOptions {
  double spacing = 0;
  int layers = 3;
  double thickness = 1e-3;  // declared thickness (m); <= 0: the mesh's point thickness
  double edge_band = 0;     // border band (m)
  int iterations = 30;
  int min_across = 4;
  Vec3 ventricle_dir = Vec3::Zero();  // the ventricular face's normal points this way on average
  /// Which edge a border point belongs to: kFlagFixed | kFlagAnnulus (attached), kFlagFreeEdge,
  /// or 0 (a commissural side border: neither).
  std::function<int(const Vec3& border_point)> classify;
};

/// One leaflet's particle columns; particle (c, k) is column c, layer k (0: ventricular).
struct LeafletSet {
  std::string name;
  int leaflet_id = 0;
  int layers = 3;
  double surface_area = 0;   // mid-surface area (m^2)
  std::vector<Vec3> mid;     // column points on the mid-surface
  std::vector<Vec3> normal;  // unit, towards the ventricle
  std::vector<double> area;  // represented mid-surface area per column
  std::vector<double> thickness;
  std::vector<int> region;
  std::vector<int> flags;  // kFlagFixed|kFlagAnnulus, kFlagFreeEdge per column

  size_t columns() const { return mid.size(); }
  Vec3 position(size_t c, int k) const;
  /// Keeps only the columns with keep[c] true.
  void keep_columns(const std::vector<bool>& keep);
  std::vector<Vec3> positions() const;
};

LeafletSet build_leaflet(const TriMesh& mid_surface, int leaflet_id, const LeafletOptions& opt);

/// Drops the columns of `set` with a particle closer than `distance` to any of `others`;
/// returns how many columns were dropped.
size_t trim_columns(LeafletSet& set, const std::vector<Vec3>& others, double distance);

/// The body "leaflets" (elastic_solid) from leaflet sets, in order; `offsets` receives the
/// index of each set's first particle.
Body leaflets_body(const std::vector<LeafletSet>& sets, double density,
                   std::vector<size_t>* offsets = nullptr);

}  // namespace vsph::pgen
