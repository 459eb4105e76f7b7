// Small helpers shared by the mitral and aortic halves of the stage body (not installed).
#pragma once
#include <string>
#include <vector>

#include "valvesph/core/atomic.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/core/stage.hpp"
#include "valvesph/phantom/phantoms.hpp"
#include "valvesph/segmentation/label_grid.hpp"
#include "valvesph/segmentation/mesh.hpp"

namespace vsph::seg {

inline LabelGrid from_phantom(const phantom::LabelVolume& v, const std::string& name) {
  LabelGrid g;
  g.size = v.size;
  g.spacing.setConstant(v.spacing_mm);
  g.origin = v.origin_mm;
  g.labels.assign(v.labels.begin(), v.labels.end());
  g.source = name;
  return g;
}

inline Vector3d vec3(const json& j, const std::string& what) {
  VSPH_CHECK(j.is_array() && j.size() == 3, what << ": expected [x, y, z], got " << j.dump());
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

// RAS -> LPS: x and y change sign.
inline Vector3d to_lps(Vector3d p, bool ras) {
  if (ras) p.x() = -p.x(), p.y() = -p.y();
  return p;
}

inline void write_json(const fs::path& p, const json& j) { write_file_atomic(p, j.dump(2) + "\n"); }

/// The case's label map (inputs.label_map), reduced to the segments inputs.segments names;
/// `junctions` (when given) gets the label value of each inputs.junctions entry.
LabelGrid read_case_label_map(const Case& c, const Config& in,
                              std::vector<int32_t>* junctions = nullptr);

/// Millimetres per unit of inputs.unit (mm 1, cm 10, m 1000).
double unit_mm(const Config& in);

/// A surface file in the case's unit and frame (inputs.unit, inputs.frame), in LPS mm.
TriMesh read_case_surface(const fs::path& f, const Config& in);

/// The aortic half of the stage (segment_aorta.cpp).
void run_aorta(StageContext& ctx, const Config& in, const Config& sc);

}  // namespace vsph::seg
