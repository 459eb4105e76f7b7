// check_image_header: spacing, geometry, memory and voxel-data length against the header.
#include <zlib.h>

#include <Eigen/LU>
#include <algorithm>
#include <climits>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "valvesph/core/check.hpp"
#include "valvesph/segmentation/image_header.hpp"

namespace vsph::seg {

namespace fs = std::filesystem;

namespace {

std::string gigabytes(double bytes) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << bytes / 1e9 << " GB";
  return s.str();
}

std::string sizes_text(const ImageHeader& h) {
  std::ostringstream s;
  for (size_t a = 0; a < h.sizes.size(); ++a) s << (a ? " x " : "") << h.sizes[a];
  return s.str();
}

// Bytes of voxel data d.file holds (after d.offset, decompressed when d.compressed, less
// d.skip); stops counting once `enough` are decompressed. Throws on a compressed stream that ends
// early or is corrupt (ITK would fill the rest with zeros).
uint64_t stream_bytes(const VoxelData& d, uint64_t enough, const std::string& f) {
  uint64_t size = fs::file_size(d.file);
  if (d.length) size = std::min(size, d.offset + d.length);
  if (!d.compressed) return size > d.offset + d.skip ? size - d.offset - d.skip : 0;
  uint64_t left = size > d.offset ? size - d.offset : 0;
  std::ifstream in(d.file, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(d.offset));
  z_stream z{};
  VSPH_CHECK(inflateInit2(&z, 15 + 32) == Z_OK, f << ": cannot start zlib");
  std::vector<unsigned char> src(1 << 16), dst(1 << 18);
  uint64_t out = 0;
  int rc = Z_OK;
  bool ended = false;
  while (out < enough && !ended) {
    if (z.avail_in == 0) {
      in.read(reinterpret_cast<char*>(src.data()),
              static_cast<std::streamsize>(std::min<uint64_t>(src.size(), left)));
      z.next_in = src.data();
      z.avail_in = static_cast<uInt>(in.gcount());
      left -= z.avail_in;
      if (z.avail_in == 0) break;  // the stream ended early
    }
    z.next_out = dst.data();
    z.avail_out = static_cast<uInt>(dst.size());
    rc = inflate(&z, Z_NO_FLUSH);
    out += dst.size() - z.avail_out;
    if (rc == Z_STREAM_END) {
      // Another gzip member may follow (zlib's gzread reads them on); anything else is ignored.
      if (z.avail_in == 0 && left > 0 && in.peek() != EOF) {
        in.read(reinterpret_cast<char*>(src.data()), 1);
        z.next_in = src.data();
        z.avail_in = 1;
        --left;
      }
      ended = z.avail_in == 0 || z.next_in[0] != 0x1f || inflateReset(&z) != Z_OK;
    } else if (rc != Z_OK && rc != Z_BUF_ERROR) {
      break;
    }
  }
  const std::string why = z.msg ? z.msg : "the stream ends early";
  inflateEnd(&z);
  VSPH_CHECK(ended || out >= enough,
             f << ": compressed data is truncated or corrupt (" << why << ")");
  return out > d.skip ? out - d.skip : 0;
}

}  // namespace

uint64_t read_memory_bytes(const ImageHeader& h) {
  return h.values() * (static_cast<uint64_t>(h.value_bytes) + 8ull * h.components);
}

void check_image_header(const ImageHeader& h, const fs::path& path, uint64_t available_bytes) {
  const std::string f = path.string();
  for (const auto& [key, v] : h.spacings)
    VSPH_CHECK(std::isfinite(v) && v > 0, f << ": " << key << " is " << v
                                            << "; voxel spacing must be a positive finite number");
  for (const auto& [key, v] : h.numbers)
    VSPH_CHECK(std::isfinite(v), f << ": " << key << " is " << v << ", not a finite number");
  for (const auto& [what, m] : h.frames) {
    const double scale = m.col(0).norm() * m.col(1).norm() * m.col(2).norm();
    VSPH_CHECK(scale > 0 && std::abs(m.determinant()) > 1e-6 * scale,
               f << ": the " << what << " matrix is singular (its axes are not independent)");
  }
  if (h.format.empty()) {
    if (h.data) stream_bytes(*h.data, UINT64_MAX, f);
    return;
  }

  // Sizes a label grid (int indices) can hold, and the memory reading them takes.
  uint64_t n = 1;
  for (int64_t s : h.sizes)
    VSPH_CHECK(s <= INT_MAX && !__builtin_mul_overflow(n, static_cast<uint64_t>(s), &n),
               f << ": the header's sizes " << sizes_text(h) << " are too large to read");
  const uint64_t per_value = static_cast<uint64_t>(h.value_bytes) + 8ull * h.components;
  uint64_t need = 0;
  VSPH_CHECK(!__builtin_mul_overflow(n, per_value, &need) && need <= available_bytes,
             f << ": reading it needs about " << gigabytes(n * static_cast<double>(per_value))
               << " of memory (" << sizes_text(h) << " values), more than the "
               << gigabytes(static_cast<double>(available_bytes)) << " available");
  if (!h.data || h.value_bytes == 0) return;

  const VoxelData& d = *h.data;
  const uint64_t want = n * static_cast<uint64_t>(h.value_bytes);
  const uint64_t have = stream_bytes(d, d.skip + want, f);
  const std::string where = d.file == path ? "" : " (in " + d.file.string() + ")";
  std::ostringstream held;
  if (d.compressed)
    held << "the decompressed data holds " << have << (d.skip ? " after its first " : "")
         << (d.skip ? std::to_string(d.skip) + " bytes" : "");
  else
    held << "the file holds " << have << " from byte " << d.offset + d.skip << " on";
  VSPH_CHECK(have >= want, f << ": voxel data is cut short" << where << ": the header describes "
                             << sizes_text(h) << " values of " << h.value_bytes << " byte(s) ("
                             << want << " bytes) but " << held.str());
}

}  // namespace vsph::seg
