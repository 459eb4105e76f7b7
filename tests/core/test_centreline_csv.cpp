// centreline.csv (written by the segmentation, read by the metrics): round trip, and each
// fault named with the file, line and column.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "valvesph/core/centreline.hpp"
#include "valvesph/core/check.hpp"

namespace fs = std::filesystem;

namespace {

// The error read_centreline_csv throws for this text ("" when it reads).
std::string error_for(const std::string& text) {
  const fs::path f = fs::temp_directory_path() / ("vsph_centreline_" + std::to_string(::getpid()));
  std::ofstream(f) << text;
  std::string what;
  try {
    vsph::read_centreline_csv(f);
  } catch (const vsph::Error& e) {
    what = e.what();
  }
  fs::remove(f);
  return what;
}

const std::string kHead =
    "s_mm,x_mm,y_mm,z_mm,tx,ty,tz,section_min_radius_mm,section_area_mm2,section_max_radius_mm\n";

}  // namespace

TEST(CentrelineCsv, RoundTripAndFaultsNamed) {
  std::vector<vsph::CentrelineRow> rows{{0, {1, 2, 3}, {0, 0, 1}, 9.5, 300, 10.5},
                                        {1.25, {1, 2, 4.25}, {0, -0.6, 0.8}, 9.25, 290, 10}};
  const std::string text = vsph::centreline_csv(rows);
  EXPECT_EQ(text.substr(0, kHead.size()), kHead);
  EXPECT_EQ(error_for(text), "");
  const fs::path f = fs::temp_directory_path() / "vsph_centreline_roundtrip.csv";
  std::ofstream(f) << text;
  const auto back = vsph::read_centreline_csv(f);
  fs::remove(f);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_DOUBLE_EQ(back[1].s_mm, 1.25);
  EXPECT_DOUBLE_EQ(back[1].tangent.y(), -0.6);
  EXPECT_DOUBLE_EQ(back[1].section_area_mm2, 290);

  const std::string row0 = "0,0,0,0,0,0,1,3,30,4\n";
  EXPECT_NE(error_for("s,x\n" + row0).find("line 1: header is not s_mm,x_mm"), std::string::npos);
  EXPECT_NE(error_for(kHead + row0 + "1,0,0,1,0,0,1,3,30\n").find("line 3: 9 cells, expected 10"),
            std::string::npos);
  EXPECT_NE(error_for(kHead + row0 + "1,0,0,nan,0,0,1,3,30,4\n")
                .find("line 3, column z_mm: 'nan' is not a finite number"),
            std::string::npos);
  EXPECT_NE(error_for(kHead + "0.5,0,0,0,0,0,1,3,30,4\n" + row0).find("must be 0"),
            std::string::npos);
  EXPECT_NE(error_for(kHead + row0 + row0).find("line 3, column s_mm: 0 does not increase"),
            std::string::npos);
  EXPECT_NE(error_for(kHead + row0 + "1,0,0,1,0,0,2,3,30,4\n").find("tangent's length is 2"),
            std::string::npos);
  EXPECT_NE(error_for(kHead + row0 + "1,0,0,1,0,0,1,5,30,4\n").find("section sizes"),
            std::string::npos);
  EXPECT_NE(error_for(kHead + row0).find("1 centreline points; at least 2"), std::string::npos);
}
