// RFC 4180 CSV: quoting on write, a parser that reads quoted cells back.
#pragma once
#include <string>
#include <vector>

namespace vsph {

/// A cell as written: quoted when it holds a comma, quote or line break.
std::string csv_cell(const std::string& s);
/// One line (without the line break) from cells.
std::string csv_line(const std::vector<std::string>& cells);
/// Parses a whole CSV text into rows of cells; throws vsph::Error naming `where` on a bad quote.
std::vector<std::vector<std::string>> parse_csv(const std::string& text, const std::string& where);
/// The shortest text that reads back the same double ("" for NaN).
std::string csv_number(double v);

}  // namespace vsph
