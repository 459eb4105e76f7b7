#include "valvesph/core/csv.hpp"

#include <charconv>
#include <cmath>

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
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string cell;
  bool quoted = false, any = false;
  size_t line = 1;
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
    if (c == '"') {
      VSPH_CHECK(cell.empty(), where << ": line " << line << ": quote inside an unquoted cell");
      quoted = any = true;
    } else if (c == ',') {
      row.push_back(cell);
      cell.clear();
      any = true;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      if (any || !cell.empty()) row.push_back(cell);
      if (!row.empty()) rows.push_back(row);
      row.clear();
      cell.clear();
      any = false;
      ++line;
    } else {
      cell += c;
      any = true;
    }
  }
  VSPH_CHECK(!quoted, where << ": line " << line << ": unterminated quoted cell");
  if (any || !cell.empty()) row.push_back(cell);
  if (!row.empty()) rows.push_back(row);
  return rows;
}

std::string csv_number(double v) {
  if (std::isnan(v)) return "";
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest text that reads back v
  return std::string(buf, r.ptr);
}

}  // namespace vsph
