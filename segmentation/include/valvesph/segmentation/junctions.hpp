// Aortic openings at a junction of the lumen label with a neighbouring label (the aortic
// inlet where a whole-heart label map's aorta touches its left ventricle), and the structure
// names of whole-heart label maps.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "valvesph/segmentation/aorta.hpp"
#include "valvesph/segmentation/label_grid.hpp"

namespace vsph::seg {

/// Openings where voxels of `lumen` share a face with voxels of `neighbour`: one per patch of
/// shared faces (faces whose lumen voxels lie within 2 voxels of each other join), each with
/// the plane through the faces' area-weighted centroid along their summed area vector
/// (pointing into the neighbour). Patches of fewer than 4 faces are dropped. Named `name`
/// with `kind`; several patches are an error (one junction, one opening).
std::vector<OpeningSpec> openings_at_label(const LabelGrid& g, int32_t lumen, int32_t neighbour,
                                           const std::string& name, const std::string& kind,
                                           const std::string& what);

/// Label value of a whole-heart structure name in the MM-WHS order the issue tracker and
/// TotalSegmentator's heartchambers_highres task share (1 myocardium, 2 left atrium, 3 left
/// ventricle, 4 right atrium, 5 right ventricle, 6 aorta, 7 pulmonary artery). Accepts our
/// names (left_ventricle), TotalSegmentator's (heart_ventricle_left) and 3D Slicer's
/// terminology names (Left ventricle of heart), case and space/underscore insensitive.
std::optional<int32_t> whole_heart_label(const std::string& name);

/// The segment of a 3D Slicer segmentation named `name` or a synonym of it (as
/// whole_heart_label accepts them); nullopt when none.
std::optional<Segment> find_segment(const LabelGrid& g, const std::string& name);

}  // namespace vsph::seg
