// Blind ends of a lumen label (a branch that stops inside the image, as whole-heart label
// maps end the supra-aortic branches): found, cut square and made outlets.
#pragma once
#include <string>
#include <vector>

#include "valvesph/segmentation/aorta.hpp"
#include "valvesph/segmentation/label_grid.hpp"

namespace vsph::seg {

/// Distances along the label from `seeds` (voxel indices where the lumen opens: image border,
/// junctions; 6-connected steps of the voxel spacing) are cut into bands two voxels thick;
/// each band's 26-connected pieces form a tree from the seeds outwards. A piece with no
/// piece beyond it ends a branch; walking back while each piece has one child gives the
/// branch's length. A branch longer than 1.5 equivalent diameters (sqrt(4 A / pi), A = piece
/// volume / band thickness, at its middle) is cut half a diameter (at least two bands) back
/// from its end: plane through that piece's centroid, normal along the centreline (centroids
/// one diameter further back to the cut). Lumen voxels of the branch beyond the plane become
/// 0 in `g`; the planes are returned as outlets named branch_end_1, ... (longest first).
std::vector<OpeningSpec> cut_branch_ends(LabelGrid& g, int32_t lumen,
                                         const std::vector<size_t>& seeds);

/// Lumen voxels where the lumen opens: on an image face, or sharing a face with `neighbours`.
std::vector<size_t> opening_voxels(const LabelGrid& g, int32_t lumen,
                                   const std::vector<int32_t>& neighbours);

}  // namespace vsph::seg
