// The binary NIfTI-1 / Analyze 7.5 header (nifti1.h): sizes, type, pixdim, qform, sform.
#include <algorithm>
#include <cstring>
#include <map>

#include "image_header_formats.hpp"
#include "valvesph/core/check.hpp"

namespace vsph::seg::detail {

namespace fs = std::filesystem;

namespace {

// Fields of the NIfTI-1 header (nifti1.h), read in the file's byte order.
struct Fields {
  const std::string& b;
  bool swap;
  template <class T>
  T at(size_t off) const {
    char raw[sizeof(T)];
    std::memcpy(raw, b.data() + off, sizeof(T));
    if (swap) std::reverse(raw, raw + sizeof(T));
    T v;
    std::memcpy(&v, raw, sizeof(T));
    return v;
  }
};

// NIfTI datatype code -> (bytes per voxel, numbers ITK makes of it).
const std::map<int, std::pair<int, int>> kNiftiTypes = {
    {2, {1, 1}},   {4, {2, 1}},    {8, {4, 1}},   {16, {4, 1}},   {64, {8, 1}},
    {256, {1, 1}}, {512, {2, 1}},  {768, {4, 1}}, {1024, {8, 1}}, {1280, {8, 1}},
    {128, {3, 3}}, {2304, {4, 4}}, {32, {8, 2}},  {1792, {16, 2}}};

// The .img (or .img.gz) beside a .hdr; empty when there is none.
fs::path image_file_of(const fs::path& hdr) {
  std::string s = hdr.string();
  for (const char* ext : {".hdr", ".hdr.gz"})
    if (s.size() > std::strlen(ext) &&
        s.compare(s.size() - std::strlen(ext), std::string::npos, ext) == 0) {
      s.resize(s.size() - std::strlen(ext));
      for (const char* img : {".img", ".img.gz"})
        if (fs::is_regular_file(s + img)) return s + img;
    }
  return {};
}

}  // namespace

ImageHeader nifti1_header(const std::string& head, bool swap, bool gz, const fs::path& path) {
  const std::string f = path.string();
  const Fields r{head, swap};
  ImageHeader h;
  const std::string magic = head.substr(344, 4);
  const bool one_file = magic == std::string("n+1\0", 4);
  h.format = one_file || magic == std::string("ni1\0", 4) ? "NIfTI-1" : "Analyze";
  const int ndim = r.at<int16_t>(40);
  VSPH_CHECK(ndim >= 1 && ndim <= 7, f << ": dim[0] is " << ndim << " (must be 1 to 7)");
  for (int i = 1; i <= ndim; ++i) {
    const int d = r.at<int16_t>(40 + 2 * i);
    VSPH_CHECK(d >= 1, f << ": dim[" << i << "] is " << d << " (must be at least 1)");
    h.sizes.push_back(d);
  }
  const int type = r.at<int16_t>(70);
  const auto t = kNiftiTypes.find(type);
  VSPH_CHECK(t != kNiftiTypes.end(), f << ": datatype " << type << " is not a label map type");
  h.value_bytes = t->second.first;
  h.components = t->second.second;
  for (int i = 1; i <= std::min(ndim, 3); ++i)
    h.spacings.push_back({"pixdim[" + std::to_string(i) + "]", r.at<float>(76 + 4 * i)});
  if (h.format == "NIfTI-1" && r.at<int16_t>(252) > 0)
    for (int i = 0; i < 6; ++i)
      h.numbers.push_back(
          {i < 3 ? std::string("quatern_") + "bcd"[i] : std::string("qoffset_") + "xyz"[i - 3],
           r.at<float>(256 + 4 * i)});
  if (h.format == "NIfTI-1" && r.at<int16_t>(254) > 0) {
    Eigen::Matrix3d m;
    for (int row = 0; row < 3; ++row)
      for (int col = 0; col < 4; ++col) {
        const double v = r.at<float>(280 + 16 * row + 4 * col);
        h.numbers.push_back(
            {std::string("srow_") + "xyz"[row] + "[" + std::to_string(col) + "]", v});
        if (col < 3) m(row, col) = v;
      }
    h.frames.push_back({"sform (srow_x, srow_y, srow_z)", m});
  }
  const double vox_offset = r.at<float>(108);
  VSPH_CHECK(vox_offset >= 0 && vox_offset < 1e12,
             f << ": vox_offset is " << vox_offset << " (not a byte offset)");
  const fs::path data = one_file ? path : image_file_of(path);
  if (!data.empty()) {
    const bool data_gz = one_file ? gz : data.extension() == ".gz";
    h.data = VoxelData{data, 0, data_gz, static_cast<uint64_t>(vox_offset)};
  }
  return h;
}

}  // namespace vsph::seg::detail
