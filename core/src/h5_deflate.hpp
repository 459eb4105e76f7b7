// HDF5's shuffle + deflate filter pipeline applied to a dataset's chunks outside the library,
// on all threads (the library filters one chunk at a time on the calling thread). The chunks
// are then written as they are (H5Dwrite_chunk), so any HDF5 reader decodes them as usual.
#pragma once
#include <cstddef>
#include <vector>

namespace vsph::h5::detail {

/// The filtered chunks of a (rows x row_bytes) array of elements of elem_size bytes, one per
/// block of chunk_rows rows, the last one padded with zero bytes to full size (HDF5 stores
/// edge chunks whole): each shuffled as the H5Z shuffle filter does (byte k of every element,
/// then byte k + 1) and compressed as the H5Z deflate filter does (zlib compress2 at `level`).
std::vector<std::vector<unsigned char>> shuffle_deflate_chunks(const void* data, size_t rows,
                                                               size_t row_bytes, size_t elem_size,
                                                               size_t chunk_rows, int level);

}  // namespace vsph::h5::detail
