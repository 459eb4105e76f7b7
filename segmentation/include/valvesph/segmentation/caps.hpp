// Cap surfaces of aortic openings: their plane, area and diameter, splitting a multi-region
// cap file, closing an open lumen with them, and the caps of a closed lumen as one surface.
#pragma once
#include <string>
#include <vector>

#include "valvesph/segmentation/aorta.hpp"
#include "valvesph/segmentation/mesh.hpp"

namespace vsph::seg {

struct Cap {
  std::string name, kind;  // kind: inlet or outlet
  TriMesh mesh;            // mm, LPS
  std::string source;      // file it came from (for error messages)
};

/// Plane of a cap: area-weighted centroid, unit normal of its summed area vector (sign as
/// the cap's triangles give it), area, equivalent diameter sqrt(4 A / pi), and the largest
/// distance of a cap point from that plane.
struct CapPlane {
  Vector3d centre, normal;
  double area_mm2 = 0, diameter_mm = 0, out_of_plane_mm = 0;
};
CapPlane cap_plane(const Cap& cap);

/// The caps in one file: one per value of cell array `array` when the file has it (only the
/// values in `only`, when given: the rest, a wall for instance, is ignored), else one per
/// connected piece; named inlet (largest area) and outlet_1, outlet_2, ... by area.
std::vector<Cap> split_cap_file(const TriMesh& m, const std::string& array,
                                const std::string& source, const std::vector<int>& only = {});

/// Closes an open lumen with its caps: every boundary loop of the lumen must lie on exactly
/// one cap's plane and within its disc, and every cap must close one loop. A cap whose
/// border points coincide with its loop's points is stitched in as given; otherwise the loop
/// is closed by a fan around its centroid. Cap triangles carry `opening_id` = index of the cap.
void close_with_caps(TriMesh& lumen, const std::vector<Cap>& caps, const std::string& source);

/// Openings measured on their caps (centre, area, diameter from the cap; the normal's
/// outward sign from an inside test at +-probe_mm). On a lumen closed by close_with_caps the
/// cap triangles are already tagged; on a lumen that was closed already, each cap must sit at
/// one of its ends (checked as measure_openings does, and its area within a factor 2 of the
/// lumen's cross-section there) and the lumen's own end patch is tagged.
std::vector<Opening> openings_from_caps(TriMesh& lumen, const std::vector<Cap>& caps,
                                        bool lumen_closed_by_caps, double probe_mm,
                                        const std::string& source);

/// The triangles of the lumen tagged as opening caps (opening_id >= 0), as one surface with
/// cell data opening_id.
TriMesh caps_of(const TriMesh& lumen);

}  // namespace vsph::seg
