// Anatomical plausibility of measured sizes: a size outside the range anatomy allows stops
// the stage with one line naming the likely unit mistake (a cm surface declared as mm).
#pragma once
#include <string>
#include <vector>

#include "valvesph/core/config.hpp"
#include "valvesph/segmentation/aorta.hpp"

namespace vsph::seg {

/// Where the lengths came from, for the advice: a file read in `unit` (inputs.unit), or a
/// label map (unit empty: its voxel spacing sets the size).
struct LengthOrigin {
  std::string source;  // file named in the message
  std::string unit;    // declared unit of the file, "" for a label map or a phantom
};

/// Stops when `value_mm` lies outside [lo_mm, hi_mm]: "<source>: <what> is <v> mm,
/// implausible (anatomical range lo-hi mm); <advice>", the advice naming the unit
/// (mm, cm, m) that would bring it nearest typical_mm, or the voxel spacing of a label map.
void check_anatomical_size(double value_mm, const std::string& what, double lo_mm, double hi_mm,
                           double typical_mm, const LengthOrigin& origin);

/// The aortic lumen's extent (largest side of its bounding box; bounds next to the code).
void check_aorta_size(const TriMesh& lumen, const LengthOrigin& origin);

/// The aortic lumen's largest opening diameter (bounds next to the code).
void check_aorta_openings(const std::vector<Opening>& openings, const LengthOrigin& origin);

/// Mitral annulus AP diameter, commissural width and leaflet lengths from the stage's
/// measurements.json object (bounds next to the code).
void check_mitral_sizes(const json& measurements, const LengthOrigin& origin);

}  // namespace vsph::seg
