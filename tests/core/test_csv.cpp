// The one CSV writer and reader (RFC 4180) every stage uses.
#include <gtest/gtest.h>

#include <cmath>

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
