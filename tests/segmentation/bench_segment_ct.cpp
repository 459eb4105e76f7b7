// Benchmark (label bench, run on demand): a 512 x 512 x 250 CT-sized lumen label map through
// valvesph-segment. Target from the issue: under a minute on 2 cores.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>

#include "seg_test_util.hpp"

using namespace segtest;

TEST(SegmentBench, Ct512x512x250LumenUnderAMinute) {
  const int nx = 512, ny = 512, nz = 250;
  const double sx = 0.7, sz = 1.0;  // mm, a typical chest CT grid
  fs::path d = tmp_dir("bench");
  fs::path img = d / "ct_lumen.mha";
  {
    // A thoracic-aorta-like lumen: ascending and descending tubes joined by an arch, three
    // branches leaving through the top slice; ascending/descending leave through the bottom.
    std::ofstream f(img, std::ios::binary);
    f << "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
      << "ElementSpacing = " << sx << " " << sx << " " << sz << "\nDimSize = " << nx << " " << ny
      << " " << nz << "\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n";
    std::vector<char> slice(static_cast<size_t>(nx) * ny);
    const double cx = 180, cy = 180, R = 50, za = 150;  // mm; arch top at z = 213.5 < 249
    for (int k = 0; k < nz; ++k) {
      const double z = k * sz;
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          const double x = i * sx, y = j * sx;
          bool in = false;
          // Ascending (y = cy - R, radius 15) and descending (y = cy + R, radius 12) below za.
          if (z <= za)
            in = std::hypot(x - cx, y - (cy - R)) < 15 || std::hypot(x - cx, y - (cy + R)) < 12;
          // Arch: torus of radius R in the x = cx plane above za.
          if (!in && z > za) {
            double rho = std::hypot(y - cy, z - za);
            in = std::hypot(x - cx, rho - R) < 13.5;
          }
          // Branches: vertical tubes from the arch top to the top slice.
          for (double bx : {-10.0, 0.0, 10.0})
            in = in || (z > za + R - 5 && std::hypot(x - cx - bx, y - cy + 0.3 * bx) < 4);
          slice[i + static_cast<size_t>(nx) * j] = in ? 1 : 0;
        }
      f.write(slice.data(), static_cast<std::streamsize>(slice.size()));
    }
  }
  json kase = {
      {"id", "bench"}, {"scenario", "aortic_fsi"}, {"inputs", {{"label_map", img.string()}}}};
  auto t0 = std::chrono::steady_clock::now();
  std::ofstream(d / "case.json") << kase.dump(2);
  std::string cmd = std::string(VALVESPH_BIN_DIR) + "/valvesph-segment --threads 2 --case " +
                    (d / "case.json").string() + " --out " + (d / "out").string();
  int rc = std::system((cmd + " > " + (d / "log.txt").string() + " 2>&1").c_str());
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(rc, 0);
  json L = read_json(d / "out" / "landmarks.json");
  std::cout << "bench: 512x512x250 label map segmented in " << s << " s (target < 60 s), "
            << L["openings"].size() << " openings\n";
  EXPECT_EQ(L["openings"].size(), 5u);
  EXPECT_LT(s, 60.0);
}
