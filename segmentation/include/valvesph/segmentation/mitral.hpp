// Mitral valve from a label map: annulus curve, leaflet mid-surfaces, landmarks (axis,
// commissures, saddle horn, free edges, papillary tips), Carpentier scallops, measurements.
#pragma once
#include <optional>
#include <string>

#include "valvesph/core/config.hpp"
#include "valvesph/segmentation/leaflet_surface.hpp"
#include "valvesph/segmentation/papillary.hpp"

namespace vsph::seg {

struct MitralLabels {
  int32_t annulus = 1, anterior = 2, posterior = 3;
  std::optional<int32_t> papillary_anterolateral, papillary_posteromedial;
};

struct MitralOptions {
  double mesh_spacing_mm = 1.0;  // chart column width at the annulus and row height
  int smoothing_iterations = 10;
  int annulus_harmonics = 8;
  int annulus_points = 180;
  Vector3d anterolateral_direction{1, 0, 0};  // LPS: patient left
  bool flip_axis = false;
  std::string phase = "open";
  bool quality_stop = true;  // mid-surface quality past a stop threshold: throw (else warn)
  PapillaryRule papillary;
};

struct MitralExtras {
  std::vector<Vector3d> annulus_points;    // from a landmark file (empty: from the label)
  std::vector<Vector3d> papillary_points;  // from a landmark file (empty: labels or rule)
  std::string annulus_source, papillary_source_file;
};

struct MitralResult {
  LeafletSurface anterior, posterior;
  Polyline annulus;
  json landmarks, measurements;
  json quality;  // mid-surface quality numbers (check_mitral_quality)
  double inside_fraction_anterior = 0, inside_fraction_posterior = 0;  // mid-surface QA
};

MitralResult analyse_mitral(const LabelGrid& g, const MitralLabels& labels, const MitralOptions& o,
                            const MitralExtras& extras);

}  // namespace vsph::seg
