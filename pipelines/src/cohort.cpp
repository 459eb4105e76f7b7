#include "valvesph/pipelines/cohort.hpp"

#include <fstream>
#include <map>

#include "valvesph/core/case.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/pipelines/out_layout.hpp"

namespace vsph::pipe {

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    char ch = line[i];
    if (quoted) {
      if (ch == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (ch == '"') {
        quoted = false;
      } else {
        out.back() += ch;
      }
    } else if (ch == '"') {
      quoted = true;
    } else if (ch == ',') {
      out.emplace_back();
    } else if (ch != '\r') {
      out.back() += ch;
    }
  }
  for (auto& f : out) {
    auto a = f.find_first_not_of(" \t"), b = f.find_last_not_of(" \t");
    f = a == std::string::npos ? "" : f.substr(a, b - a + 1);
  }
  return out;
}

std::vector<CohortEntry> read_cohort(const fs::path& csv_in) {
  fs::path csv = fs::absolute(csv_in).lexically_normal();
  const std::string f = csv.string();
  VSPH_CHECK(fs::is_regular_file(csv), f << ": cohort file does not exist");
  std::ifstream in(csv);
  VSPH_CHECK(in, f << ": cannot read the cohort file");
  std::string line;
  int lineno = 0, column = -1;
  std::vector<CohortEntry> out;
  std::map<std::string, const CohortEntry*> ids;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    auto fields = split_csv_line(line);
    if (column < 0) {
      for (std::size_t i = 0; i < fields.size(); ++i)
        if (fields[i] == "case") column = static_cast<int>(i);
      VSPH_CHECK(column >= 0,
                 f << ":" << lineno << ": the header needs a 'case' column, got '" << line << "'");
      continue;
    }
    VSPH_CHECK(static_cast<int>(fields.size()) > column && !fields[column].empty(),
               f << ":" << lineno << ": no case file in column 'case'");
    CohortEntry e;
    e.row = static_cast<int>(out.size()) + 1;
    e.line = lineno;
    fs::path p = fields[column];
    e.case_file = (p.is_relative() ? csv.parent_path() / p : p).lexically_normal();
    VSPH_CHECK(fs::is_regular_file(e.case_file),
               f << ":" << lineno << ": " << e.case_file.string() << ": case file does not exist");
    try {
      e.case_id = load_case(e.case_file).id;
    } catch (const Error& err) {
      e.load_error = err.what();
    }
    try {
      check_case_id(e.case_id, e.case_file);
    } catch (const Error& err) {
      VSPH_FAIL(f << ":" << lineno << ": " << err.what());
    }
    out.push_back(e);
  }
  VSPH_CHECK(column >= 0, f << ": empty cohort file (a header with a 'case' column is needed)");
  VSPH_CHECK(!out.empty(), f << ": no cases listed");
  for (const auto& e : out) {
    if (e.case_id.empty()) continue;
    auto [it, fresh] = ids.emplace(e.case_id, &e);
    VSPH_CHECK(fresh, f << ":" << e.line << ": case id '" << e.case_id << "' of "
                        << e.case_file.string() << " is also the id of "
                        << it->second->case_file.string() << " (line " << it->second->line << ")");
  }
  return out;
}

}  // namespace vsph::pipe
