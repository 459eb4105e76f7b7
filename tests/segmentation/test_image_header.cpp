// The label-map header checks made before ITK reads a file: voxel data as long as the header
// says (ITK reads short data as zeros), spacing and geometry finite and positive (ITK turns
// zero or NaN spacing into 1 mm; a NaN sform aborts inside ITK), memory within reach (ITK
// allocates what any header claims). Each file is written byte by byte here.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "seg_test_util.hpp"
#include "tiny_images.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/core/memory.hpp"
#include "valvesph/segmentation/image_header.hpp"
#include "valvesph/segmentation/label_grid.hpp"

using namespace segtest;
using vsph::seg::read_label_map;

namespace {

const float kNan = std::numeric_limits<float>::quiet_NaN();
const float kInf = std::numeric_limits<float>::infinity();

// The message read_label_map throws for p (empty when it reads).
std::string read_error(const fs::path& p) {
  try {
    read_label_map(p);
  } catch (const vsph::Error& e) {
    return e.what();
  }
  return "";
}

// read_label_map(p) fails, naming the file and containing `part`.
void expect_refused(const fs::path& p, const std::string& part) {
  const std::string e = read_error(p);
  EXPECT_NE(e.find(p.string()), std::string::npos) << p << ": " << e;
  EXPECT_NE(e.find(part), std::string::npos) << p << ": " << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

void expect_block(const fs::path& p, const Eigen::Vector3d& spacing) {
  const auto g = read_label_map(p);
  EXPECT_EQ(g.size, Eigen::Vector3i(tiny::kN, tiny::kN, tiny::kN)) << p;
  EXPECT_LT((g.spacing - spacing).norm(), 1e-6) << p;
  EXPECT_EQ(g.count_label(1), 1024u) << p;
}

const Eigen::Vector3d kNiftiSpacing(0.5, 0.6, 2.0);

}  // namespace

TEST(ImageHeader, GoodFilesOfEachFormatRead) {
  fs::path d = tmp_dir("header_good");
  const std::string v = tiny::block();
  tiny::write(d / "le.nii", tiny::nifti({}, v));
  tiny::Nifti be;
  be.big_endian = true;
  tiny::write(d / "be.nii", tiny::nifti(be, v));
  tiny::write(d / "a.nii.gz", tiny::gzip(tiny::nifti({}, v)));
  // Two gzip members: zlib (and so ITK) reads them as one stream.
  const std::string whole = tiny::nifti({}, v);
  tiny::write(d / "two.nii.gz", tiny::gzip(whole.substr(0, 1000)) + tiny::gzip(whole.substr(1000)));
  tiny::Nifti pair;
  pair.pair = true;
  tiny::write(d / "p.hdr", tiny::nifti(pair, ""));
  tiny::write(d / "p.img", v);
  for (const char* f : {"le.nii", "be.nii", "a.nii.gz", "two.nii.gz", "p.hdr"})
    expect_block(d / f, kNiftiSpacing);

  const auto h = vsph::seg::read_image_header(d / "be.nii");
  EXPECT_EQ(h.format, "NIfTI-1");
  EXPECT_EQ(h.sizes, std::vector<int64_t>({16, 16, 16}));
  ASSERT_TRUE(h.data.has_value());
  EXPECT_EQ(h.data->skip, 352u);

  const std::string dirs =
      "space: left-posterior-superior\nspace directions: (0.5,0,0) (0,0.5,0) (0,0,0.5)\n";
  tiny::write(d / "a.nrrd", tiny::nrrd_header(dirs + "encoding: raw\n") + v);
  tiny::write(d / "z.nrrd", tiny::nrrd_header(dirs + "encoding: gzip\n") + tiny::gzip(v));
  tiny::write(d / "sp.nrrd", tiny::nrrd_header("spacings: 0.5 0.5 0.5\nencoding: raw\n") + v);
  tiny::write(d / "d.raw", "skip me\n" + v);
  tiny::write(d / "d.nhdr",
              tiny::nrrd_header(dirs + "encoding: raw\nline skip: 1\ndata file: d.raw\n"));
  const std::string sp = "ElementSpacing = 0.5 0.5 0.5\n";
  tiny::write(d / "a.mha", tiny::mha_header(sp) + v);
  const std::string z = tiny::zlib_stream(v);
  tiny::write(d / "z.mha", tiny::mha_header(sp + tiny::compressed_fields(z)) + z);
  tiny::write(d / "m.raw", v);
  tiny::write(d / "m.mhd", tiny::mha_header(sp, "m.raw"));
  for (const char* f : {"a.nrrd", "z.nrrd", "sp.nrrd", "d.nhdr", "a.mha", "z.mha", "m.mhd"})
    expect_block(d / f, Eigen::Vector3d(0.5, 0.5, 0.5));
}

// Voxel data shorter than the header says: an uncompressed file cut short, and a complete
// gzip stream whose payload is short (ITK read both as zeros).
TEST(ImageHeader, ShortVoxelDataIsRefused) {
  fs::path d = tmp_dir("header_short");
  const std::string v = tiny::block(), nii = tiny::nifti({}, v);
  for (size_t cut : {1, 100, 4096}) {
    const fs::path p = d / ("cut" + std::to_string(cut) + ".nii");
    tiny::write(p, nii.substr(0, nii.size() - cut));
    expect_refused(p,
                   "voxel data is cut short: the header describes 16 x 16 x 16 values of 1 "
                   "byte(s) (4096 bytes) but the file holds " +
                       std::to_string(4096 - cut) + " from byte 352");
  }
  tiny::write(d / "short.nii.gz", tiny::gzip(nii.substr(0, nii.size() - 100)));
  expect_refused(d / "short.nii.gz", "the decompressed data holds 3996 after its first 352 bytes");
  tiny::Nifti pair;
  pair.pair = true;
  tiny::write(d / "p.hdr", tiny::nifti(pair, ""));
  tiny::write(d / "p.img", v.substr(10));
  expect_refused(d / "p.hdr", "(in " + (d / "p.img").string() + ")");
  // A gzip stream itself cut short.
  const std::string gz = tiny::gzip(nii);
  tiny::write(d / "cut.nii.gz", gz.substr(0, gz.size() - 30));
  expect_refused(d / "cut.nii.gz", "compressed data is truncated");

  const std::string dirs =
      "space: left-posterior-superior\nspace directions: (0.5,0,0) (0,0.5,0) (0,0,0.5)\n";
  tiny::write(d / "raw.nrrd", tiny::nrrd_header(dirs + "encoding: raw\n") + v.substr(1));
  expect_refused(d / "raw.nrrd", "the file holds 4095");
  tiny::write(d / "gz.nrrd",
              tiny::nrrd_header(dirs + "encoding: gzip\n") + tiny::gzip(v.substr(9)));
  expect_refused(d / "gz.nrrd", "the decompressed data holds 4087");
  tiny::write(d / "d.raw", v.substr(5));
  tiny::write(d / "d.nhdr", tiny::nrrd_header(dirs + "encoding: raw\ndata file: d.raw\n"));
  expect_refused(d / "d.nhdr", "(in " + (d / "d.raw").string() + ")");

  const std::string sp = "ElementSpacing = 0.5 0.5 0.5\n";
  tiny::write(d / "a.mha", tiny::mha_header(sp) + v.substr(7));
  expect_refused(d / "a.mha", "the file holds 4089");
  const std::string z_short = tiny::zlib_stream(v.substr(2)), z = tiny::zlib_stream(v);
  tiny::write(d / "z.mha", tiny::mha_header(sp + tiny::compressed_fields(z_short)) + z_short);
  expect_refused(d / "z.mha", "the decompressed data holds 4094");
  tiny::write(d / "zcut.mha", tiny::mha_header(sp + tiny::compressed_fields(z)) + z.substr(0, 20));
  expect_refused(d / "zcut.mha", "compressed data is truncated");
  // A CompressedDataSize that ends the stream early; none at all (ITK reads garbage then).
  tiny::write(d / "zsize.mha", tiny::mha_header(sp + tiny::compressed_fields(z.substr(0, 20))) + z);
  expect_refused(d / "zsize.mha", "compressed data is truncated");
  tiny::write(d / "nosize.mha", tiny::mha_header(sp + "CompressedData = True\n") + z);
  expect_refused(d / "nosize.mha", "CompressedData = True needs CompressedDataSize");
  tiny::write(d / "m.raw", v.substr(3));
  tiny::write(d / "m.mhd", tiny::mha_header(sp, "m.raw"));
  expect_refused(d / "m.mhd", "the file holds 4093");
}

// Spacing ITK would quietly turn into 1 mm (or its absolute value), and a frame it cannot use.
TEST(ImageHeader, BadSpacingAndGeometryAreRefused) {
  fs::path d = tmp_dir("header_spacing");
  const std::string v = tiny::block();
  int i = 0;
  for (float bad : {0.0f, kNan, kInf, -0.6f}) {
    tiny::Nifti n;
    n.pixdim[1] = bad;
    const fs::path p = d / ("pixdim" + std::to_string(i++) + ".nii");
    tiny::write(p, tiny::nifti(n, v));
    std::ostringstream want;
    want << "pixdim[2] is " << bad << "; voxel spacing must be a positive finite number";
    expect_refused(p, want.str());
  }
  tiny::Nifti s;
  s.srow = std::array<float, 12>{kNan, 0, 0, 0, 0, 0.6f, 0, 0, 0, 0, 2.0f, 0};
  tiny::write(d / "sform_nan.nii", tiny::nifti(s, v));
  expect_refused(d / "sform_nan.nii", "srow_x[0] is nan, not a finite number");
  s.srow = std::array<float, 12>{0.5f, 0, 0, 0, 0.5f, 0, 0, 0, 0, 0, 2.0f, 0};
  tiny::write(d / "sform_flat.nii", tiny::nifti(s, v));
  expect_refused(d / "sform_flat.nii", "the sform (srow_x, srow_y, srow_z) matrix is singular");
  tiny::Nifti q;
  q.quatern = std::array<float, 6>{0, 0, 0, 1, kInf, 0};
  tiny::write(d / "qoffset_inf.nii", tiny::nifti(q, v));
  expect_refused(d / "qoffset_inf.nii", "qoffset_y is inf");

  tiny::write(d / "nan.nrrd", tiny::nrrd_header("spacings: 0.5 nan 0.5\nencoding: raw\n") + v);
  expect_refused(d / "nan.nrrd", "spacings axis 1 is nan");
  tiny::write(d / "none.nrrd", tiny::nrrd_header("encoding: raw\n") + v);
  expect_refused(d / "none.nrrd", "neither space directions nor spacings");
  tiny::write(
      d / "flat.nrrd",
      tiny::nrrd_header("space: left-posterior-superior\nspace directions: (0.5,0,0) (0,0.5,0) "
                        "(0.5,0.5,0)\nencoding: raw\n") +
          v);
  expect_refused(d / "flat.nrrd", "the space directions matrix is singular");
  // A list axis (the layers of a .seg.nrrd) has no spacing; the spatial ones must.
  tiny::write(d / "list.nrrd",
              "NRRD0004\ntype: unsigned char\ndimension: 4\nsizes: 1 16 16 16\n"
              "kinds: list domain domain domain\nspacings: nan 0.5 0.5 0\n"
              "endian: little\nencoding: raw\n\n" +
                  v);
  expect_refused(d / "list.nrrd", "spacings axis 3 is 0");

  tiny::write(d / "neg.mha", tiny::mha_header("ElementSpacing = 0.5 -1 0.5\n") + v);
  expect_refused(d / "neg.mha", "ElementSpacing[1] is -1");
  tiny::write(d / "none.mha", tiny::mha_header("") + v);
  expect_refused(d / "none.mha", "gives no ElementSpacing");
  tiny::write(d / "tm.mha", tiny::mha_header("ElementSpacing = 1 1 1\nTransformMatrix = 1 0 0 0 "
                                             "nan 0 0 0 1\n") +
                                v);
  expect_refused(d / "tm.mha", "TransformMatrix[4] is nan");
}

// Memory: the estimate against what is available, before anything is allocated.
TEST(ImageHeader, MemoryBeyondReachIsRefused) {
  fs::path d = tmp_dir("header_memory");
  tiny::Nifti n;
  n.dims = {800, 800, 800};
  tiny::write(d / "big.nii.gz", tiny::gzip(tiny::nifti(n, "")));
  EXPECT_LT(fs::file_size(d / "big.nii.gz"), 100u);
  const auto h = vsph::seg::read_image_header(d / "big.nii.gz");
  // One byte a voxel in the file, a float in ITK's image, an int32 in the label grid.
  EXPECT_EQ(vsph::seg::read_memory_bytes(h), 512000000ull * 9);
  try {
    vsph::seg::check_image_header(h, d / "big.nii.gz", 2000000000);
    ADD_FAILURE() << "not refused";
  } catch (const vsph::Error& e) {
    EXPECT_NE(std::string(e.what()).find("needs about 4.6 GB of memory (800 x 800 x 800 values), "
                                         "more than the 2.0 GB available"),
              std::string::npos)
        << e.what();
  }
  // With memory enough, the data is found missing; either way nothing is allocated.
  expect_refused(d / "big.nii.gz", "big.nii.gz");
  n.dims = {32767, 32767, 32767};
  tiny::write(d / "huge.nii.gz", tiny::gzip(tiny::nifti(n, "")));
  expect_refused(d / "huge.nii.gz", "32767 x 32767 x 32767 values), more than the");
  EXPECT_GT(vsph::available_memory_bytes(), 0u);
}
