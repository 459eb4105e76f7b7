#include <gtest/gtest.h>
#include <omp.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "valvesph/core/h5.hpp"

using namespace vsph;
namespace fs = std::filesystem;

namespace {

// The raw (filtered) bytes of each chunk of a dataset, as stored in the file.
std::vector<std::vector<unsigned char>> stored_chunks(hid_t ds, hsize_t rows, hsize_t chunk_rows) {
  std::vector<std::vector<unsigned char>> out;
  for (hsize_t r = 0; r < rows; r += chunk_rows) {
    const hsize_t offset[2] = {r, 0};
    hsize_t bytes = 0;
    EXPECT_GE(H5Dget_chunk_storage_size(ds, offset, &bytes), 0);
    std::vector<unsigned char> buf(bytes);
    uint32_t mask = 1;
    EXPECT_GE(H5Dread_chunk(ds, H5P_DEFAULT, offset, &mask, buf.data()), 0);
    EXPECT_EQ(mask, 0u) << "a filter was skipped";
    out.push_back(buf);
  }
  return out;
}

}  // namespace

TEST(H5, WriterDeflatesChunksAsTheLibraryFilterDoesOnAnyThreadCount) {
  const fs::path p = fs::temp_directory_path() / ("vsph_h5_" + std::to_string(::getpid()) + ".h5");
  const size_t rows = 10001, cols = 9;  // three chunks of 4096 rows, the last one partial
  std::vector<double> d(rows * cols);
  for (size_t k = 0; k < d.size(); ++k) d[k] = std::sin(0.37 * double(k)) * 1e5 + double(k % 7);
  std::vector<int32_t> ints(rows);
  for (size_t k = 0; k < rows; ++k) ints[k] = int32_t(k % 5);
  const int threads = omp_get_max_threads();
  {
    h5::Handle f = h5::create_file(p);
    omp_set_num_threads(1);
    h5::write(f.id(), "one_thread", d, cols, "Pa");
    omp_set_num_threads(2);
    h5::write(f.id(), "two_threads", d, cols, "Pa");
    h5::write(f.id(), "ints", ints, 0);
    omp_set_num_threads(threads);
    // the same data through HDF5's own shuffle + deflate filters, for comparison
    hsize_t dims[2] = {rows, cols}, chunk[2] = {4096, cols};
    h5::Handle space(H5Screate_simple(2, dims, nullptr));
    h5::Handle plist(H5Pcreate(H5P_DATASET_CREATE));
    H5Pset_chunk(plist.id(), 2, chunk);
    H5Pset_shuffle(plist.id());
    H5Pset_deflate(plist.id(), 1);
    h5::Handle ds(H5Dcreate2(f.id(), "library", H5T_NATIVE_DOUBLE, space.id(), H5P_DEFAULT,
                             plist.id(), H5P_DEFAULT));
    ASSERT_GE(H5Dwrite(ds.id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, d.data()), 0);
  }
  h5::Handle f = h5::open_file(p);
  EXPECT_EQ(h5::read_double(f.id(), "one_thread"), d);
  EXPECT_EQ(h5::read_double(f.id(), "two_threads"), d);
  EXPECT_EQ(h5::read_int(f.id(), "ints"), ints);
  EXPECT_EQ(h5::shape(f.id(), "one_thread"), (std::vector<size_t>{rows, cols}));
  h5::Handle a(H5Dopen2(f.id(), "one_thread", H5P_DEFAULT)),
      b(H5Dopen2(f.id(), "two_threads", H5P_DEFAULT)),
      lib(H5Dopen2(f.id(), "library", H5P_DEFAULT));
  h5::Handle plist(H5Dget_create_plist(a.id()));
  EXPECT_EQ(H5Pget_nfilters(plist.id()), 2);
  hsize_t chunk[2] = {0, 0};
  EXPECT_EQ(H5Pget_chunk(plist.id(), 2, chunk), 2);
  EXPECT_EQ(chunk[0], 4096u);
  const auto ca = stored_chunks(a.id(), rows, 4096), cb = stored_chunks(b.id(), rows, 4096),
             cl = stored_chunks(lib.id(), rows, 4096);
  ASSERT_EQ(ca.size(), 3u);
  EXPECT_EQ(ca, cb);  // the same bytes on 1 and 2 threads
  EXPECT_EQ(ca, cl);  // and the bytes HDF5's filters write
  EXPECT_LT(H5Dget_storage_size(a.id()), rows * cols * sizeof(double));
  fs::remove(p);
}

TEST(H5, EmptyAndSmallDatasetsRoundTrip) {
  const fs::path p = fs::temp_directory_path() / ("vsph_h5s_" + std::to_string(::getpid()) + ".h5");
  {
    h5::Handle f = h5::create_file(p);
    h5::write(f.id(), "empty", std::vector<double>{}, 3);
    h5::write(f.id(), "small", std::vector<float>{1.5f, -2.0f, 3.25f}, 3);
  }
  h5::Handle f = h5::open_file(p);
  EXPECT_TRUE(h5::read_double(f.id(), "empty").empty());
  EXPECT_EQ(h5::shape(f.id(), "small"), (std::vector<size_t>{1, 3}));
  EXPECT_EQ(h5::read_double(f.id(), "small"), (std::vector<double>{1.5, -2.0, 3.25}));
  fs::remove(p);
}
