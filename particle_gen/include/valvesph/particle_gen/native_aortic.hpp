// Native aortic leaflets from surfaces: a closed thin sheet (such as the shared 0.5 mm
// simplified leaflets) is reduced to its mid-surface, one side's vertices moved half the
// measured thickness inwards along their normals (CGAL ray casts across the sheet).
#pragma once
#include <Eigen/Core>

#include "valvesph/particle_gen/geometry.hpp"

namespace vsph::pgen {

/// Mid-surface of a closed thin sheet with point thickness; an open surface is returned as is.
TriMesh sheet_mid_surface(const TriMesh& sheet);

/// x -> target + scale R (x - source), R turning source_axis onto target_axis.
void place_mesh(TriMesh& m, const Vec3& source, const Vec3& source_axis, const Vec3& target,
                const Vec3& target_axis, double scale);

}  // namespace vsph::pgen
