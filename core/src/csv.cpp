#include "valvesph/core/csv.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>

#include "valvesph/core/check.hpp"

namespace vsph {

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string csv_line(const std::vector<std::string>& cells) {
  std::string line;
  for (size_t i = 0; i < cells.size(); ++i) line += (i ? "," : "") + csv_cell(cells[i]);
  return line;
}

std::vector<std::vector<std::string>> parse_csv(const std::string& text, const std::string& where) {
  std::vector<std::vector<std::string>> out;
  for (auto& r : parse_csv_rows(text, where)) out.push_back(std::move(r.cells));
  return out;
}

std::vector<CsvRow> parse_csv_rows(const std::string& text, const std::string& where) {
  std::vector<CsvRow> rows;
  std::vector<std::string> row;
  std::string cell;
  bool quoted = false, any = false;
  size_t line = 1, first = 1;  // first: the line the current row starts on
  for (size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        if (c == '\n') ++line;
        cell += c;
      }
      continue;
    }
    if (c == '"') {  // blanks before the opening quote are dropped
      VSPH_CHECK(cell.find_first_not_of(" \t") == std::string::npos,
                 where << ": line " << line << ": quote inside an unquoted cell");
      cell.clear();
      quoted = any = true;
    } else if (c == ',') {
      row.push_back(cell);
      cell.clear();
      any = true;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      if (any || !cell.empty()) row.push_back(cell);
      if (!row.empty()) rows.push_back({first, row});
      row.clear();
      cell.clear();
      any = false;
      first = ++line;
    } else {
      cell += c;
      any = true;
    }
  }
  VSPH_CHECK(!quoted, where << ": line " << line << ": unterminated quoted cell");
  if (any || !cell.empty()) row.push_back(cell);
  if (!row.empty()) rows.push_back({first, row});
  return rows;
}

namespace {

// The number a whole token spells (a leading '+' allowed), or nothing.
std::optional<double> number(const std::string& tok) {
  const char* b = tok.data() + (tok.size() > 1 && tok[0] == '+' ? 1 : 0);
  const char* e = tok.data() + tok.size();
  double v = 0.0;
  const auto r = std::from_chars(b, e, v);
  if (r.ec != std::errc() || r.ptr != e) return std::nullopt;
  return v;
}

// The tokens of one line: cells split at ',' or ';', each trimmed and split at blanks; an
// empty cell is an empty token (so that the error can name its column).
std::vector<std::string> tokens(const std::string& line) {
  std::vector<std::string> out;
  size_t a = 0;
  while (true) {
    const size_t b = std::min(line.find_first_of(",;", a), line.size());
    const std::string cell = line.substr(a, b - a);
    size_t i = cell.find_first_not_of(" \t\r");
    if (i == std::string::npos) out.emplace_back();
    while (i != std::string::npos) {
      const size_t j = std::min(cell.find_first_of(" \t\r", i), cell.size());
      out.push_back(cell.substr(i, j - i));
      i = cell.find_first_not_of(" \t\r", j);
    }
    if (b == line.size()) return out;
    a = b + 1;
  }
}

}  // namespace

std::vector<NumberRow> read_number_csv(const std::filesystem::path& file, size_t columns,
                                       const std::string& expected) {
  const std::string f = file.string();
  std::ifstream in(file);
  VSPH_CHECK(in, f << ": cannot open the file (expected a CSV of " << expected << ")");
  std::vector<NumberRow> rows;
  bool content = false;  // a line other than blank or comment was seen
  size_t lineno = 0;
  for (std::string line; std::getline(in, line);) {
    ++lineno;
    const size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::vector<std::string> tok = tokens(line);
    const bool header = !content && !number(tok[0]);  // its first cell is not a number
    content = true;
    if (header) continue;
    NumberRow row{lineno, {}};
    for (size_t c = 0; c < tok.size(); ++c) {
      const auto v = number(tok[c]);
      VSPH_CHECK(v, f << ":" << lineno << ": column " << c + 1 << ": '" << tok[c]
                      << "' is not a number (expected " << expected << ")");
      VSPH_CHECK(std::isfinite(*v), f << ":" << lineno << ": column " << c + 1
                                      << ": non-finite value '" << tok[c] << "'");
      row.values.push_back(*v);
    }
    VSPH_CHECK(row.values.size() >= columns, f << ":" << lineno << ": expected " << columns
                                               << " numbers (" << expected << "), got "
                                               << row.values.size());
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string csv_number(double v) {
  if (std::isnan(v)) return "";
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest text that reads back v
  return std::string(buf, r.ptr);
}

}  // namespace vsph
