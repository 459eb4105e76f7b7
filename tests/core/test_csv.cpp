// The one CSV writer and reader (RFC 4180) every stage uses.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "valvesph/core/check.hpp"
#include "valvesph/core/csv.hpp"

using namespace vsph;

TEST(Csv, QuotedCellsRoundTrip) {
  std::vector<std::string> cells{"plain", "a,b", "say \"hi\"", "two\nlines", "cr\rhere", ""};
  EXPECT_EQ(csv_cell("a,\"b\""), "\"a,\"\"b\"\"\"");
  auto rows = parse_csv(csv_line(cells) + "\n" + csv_line({"x", "y"}) + "\r\n", "mem");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0], cells);
  EXPECT_EQ(rows[1], (std::vector<std::string>{"x", "y"}));
  EXPECT_THROW(parse_csv("\"open", "mem"), vsph::Error);
}

TEST(Csv, NumbersReadBackExactly) {
  for (double v : {0.1, 1.0 / 3.0, 6.02214076e23, -2.5e-300, 127.7})
    EXPECT_EQ(std::stod(csv_number(v)), v);
  EXPECT_EQ(csv_number(0.4), "0.4");  // shortest form, not 0.40000000000000002
  EXPECT_EQ(csv_number(std::nan("")), "");
}

TEST(Csv, RowsKnowTheirLines) {
  auto rows = parse_csv_rows("a,b\n\n\"two\nlines\", \"x\"\nc\n", "mem");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].line, 1u);
  EXPECT_EQ(rows[1].line, 3u);
  EXPECT_EQ(rows[1].cells, (std::vector<std::string>{"two\nlines", "x"}));
  EXPECT_EQ(rows[2].line, 5u);
  EXPECT_THROW(parse_csv("a, b\"c\"", "mem"), vsph::Error);
}

namespace {

std::filesystem::path write_tmp(const std::string& text) {
  auto p = std::filesystem::path(testing::TempDir()) / "vsph_numbers.csv";
  std::ofstream(p) << text;
  return p;
}

std::string error_of(const std::string& text) {
  try {
    read_number_csv(write_tmp(text), 2, "time_s,value");
  } catch (const vsph::Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Csv, NumberTablesSkipHeaderCommentsAndBlanks) {
  auto p = write_tmp("# comment, with a comma\ntime_s,value\n\n0, 1.5\r\n0.1;+2e-3\n 0.2\t3 ,4\n");
  auto rows = read_number_csv(p, 2, "time_s,value");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].line, 4u);
  EXPECT_EQ(rows[0].values, (std::vector<double>{0.0, 1.5}));
  EXPECT_EQ(rows[1].values, (std::vector<double>{0.1, 2e-3}));
  EXPECT_EQ(rows[2].values, (std::vector<double>{0.2, 3.0, 4.0}));
  // Without a header the first row is data.
  EXPECT_EQ(read_number_csv(write_tmp("1,2\n3,4\n"), 2, "a,b").size(), 2u);
}

TEST(Csv, BadNumberTablesNameFileLineAndColumn) {
  const std::string f = write_tmp("").string();
  EXPECT_EQ(error_of("t,v\n0,1\n0.1,five\n"),
            f + ":3: column 2: 'five' is not a number (expected time_s,value)");
  EXPECT_EQ(error_of("t,v\n0,,1\n"),
            f + ":2: column 2: '' is not a number (expected time_s,value)");
  EXPECT_EQ(error_of("0,1\nt,v\n"),
            f + ":2: column 1: 't' is not a number (expected time_s,value)");
  EXPECT_EQ(error_of("0,nan\n"), f + ":1: column 2: non-finite value 'nan'");
  EXPECT_EQ(error_of("t,v\n0.5\n"), f + ":2: expected 2 numbers (time_s,value), got 1");
  EXPECT_EQ(error_of("0,1x\n"), f + ":1: column 2: '1x' is not a number (expected time_s,value)");
  EXPECT_THROW(read_number_csv(f + ".missing", 2, "a,b"), vsph::Error);
}
