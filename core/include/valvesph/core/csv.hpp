// The one CSV owner: RFC 4180 quoting on write, a parser that reads quoted cells back (text
// tables: cohort lists, curves), and the reader of numeric tables (waveforms, landmarks).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace vsph {

/// A cell as written: quoted when it holds a comma, quote or line break.
std::string csv_cell(const std::string& s);
/// One line (without the line break) from cells.
std::string csv_line(const std::vector<std::string>& cells);
/// Parses a whole CSV text into rows of cells; throws vsph::Error naming `where` on a bad quote.
std::vector<std::vector<std::string>> parse_csv(const std::string& text, const std::string& where);

/// A row of parse_csv_rows: its cells and the line it starts on (1-based).
struct CsvRow {
  size_t line = 0;
  std::vector<std::string> cells;
};
/// parse_csv with the line of each row, for errors naming it.
std::vector<CsvRow> parse_csv_rows(const std::string& text, const std::string& where);

/// A row of a numeric table: its numbers and its line in the file (1-based).
struct NumberRow {
  size_t line = 0;
  std::vector<double> values;
};
/// Reads a numeric table: cells separated by ',' or ';' (or blanks inside a cell), blank lines
/// and lines starting with '#' skipped, the first other line a header if its first cell is not a
/// number.
/// Each row needs at least `columns` finite numbers (more are kept); `expected` names them for
/// errors ("time_s,velocity_m_s"). Throws naming the file, line and column of a bad cell.
std::vector<NumberRow> read_number_csv(const std::filesystem::path& file, size_t columns,
                                       const std::string& expected);
/// The shortest text that reads back the same double ("" for NaN).
std::string csv_number(double v);

}  // namespace vsph
