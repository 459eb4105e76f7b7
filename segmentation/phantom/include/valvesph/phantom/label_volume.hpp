// A voxel label map in memory (LPS, mm at the boundary) and its NIfTI reader/writer.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace vsph::phantom {

/// Labels on a regular grid with identity direction: voxel (i,j,k) centre is
/// origin_mm + spacing_mm * (i,j,k).
struct LabelVolume {
  Eigen::Vector3i size{0, 0, 0};
  Eigen::Vector3d origin_mm{0, 0, 0};
  double spacing_mm = 1.0;
  std::vector<uint8_t> labels;  // x fastest

  LabelVolume(Eigen::Vector3d lo_mm, Eigen::Vector3d hi_mm, double spacing);
  LabelVolume() = default;
  size_t index(int i, int j, int k) const {
    return static_cast<size_t>(i) + static_cast<size_t>(size.x()) *
                                        (static_cast<size_t>(j) + static_cast<size_t>(size.y()) * k);
  }
  Eigen::Vector3d centre_mm(int i, int j, int k) const {
    return origin_mm + spacing_mm * Eigen::Vector3d(i, j, k);
  }
  /// Sets `label` in every voxel whose centre lies within `radius_mm` of `p_mm`.
  void stamp_sphere(const Eigen::Vector3d& p_mm, double radius_mm, uint8_t label);
  size_t count(uint8_t label) const;
};

/// Writes .nii or .nii.gz (atomically: temporary name, then rename).
void write_nifti(const LabelVolume& v, const std::filesystem::path& path);
/// Reads a label map written by write_nifti or any axis-aligned NIfTI label map.
LabelVolume read_nifti(const std::filesystem::path& path);

}  // namespace vsph::phantom
