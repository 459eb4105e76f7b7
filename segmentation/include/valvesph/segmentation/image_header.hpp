// A label map's own header, read before ITK sees the file. ITK quietly repairs some bad files
// (voxel data cut short is read as zeros, zero or NaN spacing becomes 1 mm) and allocates
// whatever a header claims, so the header's sizes, spacing and geometry are checked here.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace vsph::seg {

/// Where the voxel data lies: in `file` from byte `offset` (and within `length` bytes of it
/// when that is not 0), raw or zlib/gzip-compressed; the data proper starts `skip` bytes into
/// that (decompressed) stream.
struct VoxelData {
  std::filesystem::path file;
  uint64_t offset = 0;
  bool compressed = false;
  uint64_t skip = 0;
  uint64_t length = 0;
};

/// A number of the header, named as the file spells it (e.g. "pixdim[1]").
struct HeaderValue {
  std::string key;
  double value;
};

struct ImageHeader {
  std::string format;                 // "NIfTI-1", "Analyze", "NRRD", "MetaImage"; empty: unknown
  std::vector<int64_t> sizes;         // values along each axis of the file, all axes
  int64_t value_bytes = 0;            // bytes per stored value; 0: not known (data not checked)
  int components = 1;                 // numbers ITK makes of one stored value (3 for RGB)
  std::vector<HeaderValue> spacings;  // must be finite and positive
  std::vector<HeaderValue> numbers;   // must be finite (origin, direction, quaternion)
  std::vector<std::pair<std::string, Eigen::Matrix3d>> frames;  // must be non-singular
  std::optional<VoxelData> data;  // unset where the layout is not checked (bzip2, file lists)

  /// Number of stored values (product of sizes); 0 for an unknown format.
  uint64_t values() const;
};

/// Reads the header of a NIfTI-1 or Analyze (.nii, .nii.gz, .hdr), NRRD (.nrrd, .nhdr) or
/// MetaImage (.mha, .mhd) file, by content where the format has a signature. Other files get
/// an empty format (and, gzip-compressed, `data` covering the whole stream). Throws
/// vsph::Error naming the file on a header it cannot parse.
ImageHeader read_image_header(const std::filesystem::path& path);

/// Bytes of memory reading the file needs: its values, ITK's float copy and the label
/// grid's int32 copy.
uint64_t read_memory_bytes(const ImageHeader& h);

/// Checks what ITK would not: spacing finite and positive, geometry finite and non-singular,
/// the memory a read needs within `available_bytes`, and voxel data (decompressed) as long
/// as the header says and not cut short. Throws vsph::Error naming `path` and the value.
void check_image_header(const ImageHeader& h, const std::filesystem::path& path,
                        uint64_t available_bytes);

}  // namespace vsph::seg
