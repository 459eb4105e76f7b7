// Tiny label maps written byte by byte (NIfTI-1, NRRD, MetaImage), so that tests can spoil
// any header field: a 16^3 grid with a rod of 1024 voxels of label 1 leaving it at both ends. Needs
// zlib.
#pragma once
#include <zlib.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace tiny {

const int kN = 16;

/// kN^3 bytes, x fastest: a rod of label 1 along z (3 < i, j < 12, all k), else 0.
inline std::string block() {
  std::string v;
  for (int k = 0; k < kN; ++k)
    for (int j = 0; j < kN; ++j)
      for (int i = 0; i < kN; ++i) v.push_back(i > 3 && i < 12 && j > 3 && j < 12);
  return v;
}

/// One gzip member holding `data`.
inline std::string gzip(const std::string& data) {
  z_stream z{};
  deflateInit2(&z, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY);
  std::string out(deflateBound(&z, data.size()) + 64, '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  z.avail_in = static_cast<uInt>(data.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

/// The zlib stream (no gzip wrapper) MetaImage's CompressedData uses.
inline std::string zlib_stream(const std::string& data) {
  std::string out(compressBound(data.size()), '\0');
  uLongf n = out.size();
  compress(reinterpret_cast<Bytef*>(out.data()), &n, reinterpret_cast<const Bytef*>(data.data()),
           data.size());
  out.resize(n);
  return out;
}

/// MetaImage header fields of a compressed payload `z`.
inline std::string compressed_fields(const std::string& z) {
  return "CompressedData = True\nCompressedDataSize = " + std::to_string(z.size()) + "\n";
}

inline void write(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
}

/// NIfTI-1 header fields a test may spoil (uint8 voxels, data at byte 352).
struct Nifti {
  std::array<int16_t, 3> dims{kN, kN, kN};
  std::array<float, 3> pixdim{0.5f, 0.6f, 2.0f};
  std::optional<std::array<float, 6>> quatern;  // b, c, d, qoffset x, y, z (qform_code 1)
  std::optional<std::array<float, 12>> srow;    // srow_x, srow_y, srow_z (sform_code 1)
  bool big_endian = false;
  bool pair = false;  // the header of a .hdr/.img pair (magic ni1, data at byte 0 of the .img)
};

/// A single-file NIfTI-1 (.nii) holding `voxels` after its header; for a pair, the .hdr alone.
inline std::string nifti(const Nifti& n, const std::string& voxels) {
  std::string h(n.pair ? 348 : 352, '\0');
  auto put = [&](size_t off, auto v) {
    char b[sizeof v];
    std::memcpy(b, &v, sizeof v);
    if (n.big_endian) std::reverse(b, b + sizeof v);
    std::memcpy(&h[off], b, sizeof v);
  };
  put(0, int32_t{348});
  put(40, int16_t{3});
  for (int a = 0; a < 3; ++a) put(42 + 2 * a, n.dims[a]);
  for (int a = 3; a < 7; ++a) put(42 + 2 * a, int16_t{1});
  put(70, int16_t{2});  // NIFTI_TYPE_UINT8
  put(72, int16_t{8});
  put(76, 1.0f);
  for (int a = 0; a < 3; ++a) put(80 + 4 * a, n.pixdim[a]);
  put(108, n.pair ? 0.0f : 352.0f);
  put(112, 1.0f);  // scl_slope
  h[123] = 2;      // xyzt_units: mm
  if (n.quatern) {
    put(252, int16_t{1});
    for (int i = 0; i < 6; ++i) put(256 + 4 * i, (*n.quatern)[i]);
  }
  if (n.srow) {
    put(254, int16_t{1});
    for (int i = 0; i < 12; ++i) put(280 + 4 * i, (*n.srow)[i]);
  }
  std::memcpy(&h[344], n.pair ? "ni1" : "n+1", 4);
  return n.pair ? h : h + voxels;
}

/// A NRRD header (uchar, 16^3, little endian) with `fields` ("key: value\n" lines), ending
/// in the blank line; attached data follows it.
inline std::string nrrd_header(const std::string& fields) {
  return "NRRD0004\ntype: unsigned char\ndimension: 3\nsizes: 16 16 16\nendian: little\n" + fields +
         "\n";
}

/// A MetaImage header (uchar, 16^3) with `fields` ("Key = Value\n" lines) and data file.
inline std::string mha_header(const std::string& fields, const std::string& data_file = "LOCAL") {
  return "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n" +
         fields + "DimSize = 16 16 16\nElementType = MET_UCHAR\nElementDataFile = " + data_file +
         "\n";
}

}  // namespace tiny
