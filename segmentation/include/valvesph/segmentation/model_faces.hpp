// Openings of a surface whose triangles are tagged by face (a SimVascular model: cell array
// ModelFaceID, face names and types in the project's .mdl file beside the .vtp).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "valvesph/segmentation/caps.hpp"

namespace vsph::seg {

struct ModelFace {
  int id = 0;
  std::string name, type;  // type: "wall", "cap" or "" when the file gives none
};

/// The <face id=".." name=".." type=".."/> elements of a SimVascular .mdl (XML) file.
std::vector<ModelFace> read_mdl_faces(const std::filesystem::path& mdl);

/// The caps of a closed surface tagged by cell array `array`: the faces listed in `cap_ids`,
/// else those the .mdl beside the surface (same name, extension .mdl) types as cap (or, with
/// no type, names cap_*). Each cap is named from the .mdl (else cap_<id>); the inlet is the
/// face named `inlet_face`, else the largest cap; the rest are outlets. Cap triangles get
/// `opening_id` (index of the cap). Every face must be known to the .mdl; no .mdl and no
/// cap_ids is an error saying so.
std::vector<Cap> caps_from_model_faces(TriMesh& lumen, const std::string& array,
                                       const std::vector<int>& cap_ids,
                                       const std::string& inlet_face,
                                       const std::filesystem::path& surface);

}  // namespace vsph::seg
