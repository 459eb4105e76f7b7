// Aortic lumen: openings (centre, outward normal, area, equivalent diameter) measured on the
// closed lumen surface, openings where a label leaves the image, and lumen measurements.
#pragma once
#include <string>
#include <vector>

#include "valvesph/core/config.hpp"
#include "valvesph/segmentation/label_grid.hpp"
#include "valvesph/segmentation/mesh.hpp"

namespace vsph::seg {

struct OpeningSpec {
  std::string name, kind;   // kind: inlet or outlet
  Vector3d centre, normal;  // mm; the normal's sign is found from the surface
};

struct Opening {
  std::string name, kind;
  Vector3d centre, normal;  // normal: unit, out of the lumen
  double area_mm2 = 0, diameter_mm = 0;
};

/// One opening per piece of `label` touching a face of the image (the lumen leaves the image
/// there): fragments on the face that join within 3 voxels of it (26-connected) are one
/// piece, so a cut on a ragged slice is one opening. The largest is named the inlet.
std::vector<OpeningSpec> openings_at_image_border(const LabelGrid& g, int32_t label);

/// Measures each opening on the closed lumen: the outward side by an inside test at
/// +-probe_mm along the normal, the cross-section `probe_mm` inside for area and centroid.
/// Tags the cap triangles of each opening in cell data `opening_id` (-1: wall). Two openings
/// on the same cross-section (centres within a quarter diameter, normals within 25 degrees)
/// are an error naming both.
std::vector<Opening> measure_openings(TriMesh& lumen, const std::vector<OpeningSpec>& specs,
                                      double probe_mm, const std::string& source);

json opening_json(const Opening& o);
/// Lumen volume, surface and wall area (surface less the caps), in measurements.json form.
json lumen_measurements(const TriMesh& lumen, const std::vector<Opening>& openings);

}  // namespace vsph::seg
