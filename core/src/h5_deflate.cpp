#include "h5_deflate.hpp"

#include <zlib.h>

#include <cstring>

#include "valvesph/core/check.hpp"

namespace vsph::h5::detail {

std::vector<std::vector<unsigned char>> shuffle_deflate_chunks(const void* data, size_t rows,
                                                               size_t row_bytes, size_t elem_size,
                                                               size_t chunk_rows, int level) {
  VSPH_CHECK(chunk_rows > 0 && elem_size > 0 && row_bytes % elem_size == 0,
             "HDF5 chunks: bad layout (" << chunk_rows << " rows of " << row_bytes << " bytes, "
                                         << elem_size << "-byte elements)");
  const size_t chunks = (rows + chunk_rows - 1) / chunk_rows;
  const size_t chunk_bytes = chunk_rows * row_bytes, n = chunk_bytes / elem_size;
  const auto* bytes = static_cast<const unsigned char*>(data);
  std::vector<std::vector<unsigned char>> out(chunks);
  bool failed = false;
#pragma omp parallel for schedule(dynamic, 1)
  for (long c = 0; c < long(chunks); ++c) {
    const size_t r0 = size_t(c) * chunk_rows, nr = std::min(chunk_rows, rows - r0);
    std::vector<unsigned char> raw(chunk_bytes, 0), shuffled(chunk_bytes);
    std::memcpy(raw.data(), bytes + r0 * row_bytes, nr * row_bytes);
    for (size_t k = 0; k < elem_size; ++k)
      for (size_t e = 0; e < n; ++e) shuffled[k * n + e] = raw[e * elem_size + k];
    uLongf size = compressBound(uLong(chunk_bytes));
    out[size_t(c)].resize(size);
    if (compress2(out[size_t(c)].data(), &size, shuffled.data(), uLong(chunk_bytes), level) !=
        Z_OK) {
#pragma omp atomic write
      failed = true;
    }
    out[size_t(c)].resize(size);
  }
  VSPH_CHECK(!failed, "HDF5 chunks: zlib compression failed");
  return out;
}

}  // namespace vsph::h5::detail
