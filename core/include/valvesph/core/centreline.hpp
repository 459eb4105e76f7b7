// centreline.csv: the lumen centreline the segmentation stage writes and the metrics stage
// places its planes along (format in docs/contracts.md, "segmentation/").
#pragma once
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

namespace vsph {

/// One row: LPS mm. The cross-section is the lumen's in the plane normal to the tangent.
struct CentrelineRow {
  double s_mm = 0;                   // arc length from the first point (the inlet)
  Eigen::Vector3d point{0, 0, 0};    // on the centreline
  Eigen::Vector3d tangent{0, 0, 1};  // unit, along the flow
  double section_min_radius_mm = 0;  // nearest wall point of the section from the point
  double section_area_mm2 = 0;       // area of the section
  double section_max_radius_mm = 0;  // farthest wall point of the section from the point
};

/// The header line's column names, in order.
const std::vector<std::string>& centreline_columns();

/// The file's text: the header line, then one line per row.
std::string centreline_csv(const std::vector<CentrelineRow>& rows);

/// Reads and checks a centreline file: the header as written, at least two rows of finite
/// numbers, s_mm starting at 0 and increasing, unit tangents, positive sizes. Throws
/// vsph::Error naming the file, line and column of the first fault.
std::vector<CentrelineRow> read_centreline_csv(const std::filesystem::path& file);

}  // namespace vsph
