// Quality of the leaflet mid-surfaces extracted from a label map, so a noisy label (holes,
// islands, bridges, one leaflet's label bleeding into the other's) that bends the chart is
// told, with numbers, instead of giving plausible-looking wrong measurements.
#pragma once
#include <string>

#include "valvesph/core/config.hpp"
#include "valvesph/segmentation/curve.hpp"
#include "valvesph/segmentation/label_grid.hpp"
#include "valvesph/segmentation/leaflet_surface.hpp"

namespace vsph::seg {

struct LeafletQuality {
  double label_footprint_mm2 = 0;    // label, annulus voxels and curve projected on its plane
  double surface_footprint_mm2 = 0;  // mid-surface projected on the annulus plane
  double outside_fraction = 0;       // of the surface's projection, outside the label's
  double unused_fraction = 0;        // label voxels not in the surface (islands, off its arc)
  double hole_fraction = 0;          // chart cells without voxels (label holes, bridged)
  double length_ratio = 0;           // (area / attachment arc length) / central length
  double near_other_fraction = 0;    // surface nodes within near_mm of the other leaflet's
};

/// `annulus_label`: < 0 when the annulus is not in the label map; `annulus`: the fitted
/// annulus curve (its cells count as the label's too); `plane`: the annulus plane;
/// `arc_mm`: length of the leaflet's attachment arc (commissure to commissure); `central_mm`: the
/// leaflet length at its middle; `near_mm`: the distance under which a node counts as lying on the
/// other leaflet.
LeafletQuality leaflet_quality(const LabelGrid& g, int32_t label, int32_t annulus_label,
                               const Polyline& annulus, const LeafletSurface& L,
                               const PlaneFrame& plane, double arc_mm, double central_mm,
                               const TriMesh& other, double near_mm);

/// The numbers as JSON, after checking them against the thresholds (mitral_quality.cpp):
/// past a stop threshold it throws (one line: file, leaflet, number, limit, what to do) when
/// `stop`, else warns; past a warn threshold it warns.
json check_mitral_quality(const std::string& file, const LeafletQuality& anterior,
                          const LeafletQuality& posterior, double near_mm, bool stop);

}  // namespace vsph::seg
