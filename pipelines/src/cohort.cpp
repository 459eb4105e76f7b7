#include "valvesph/pipelines/cohort.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <map>

#include "valvesph/core/case.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/core/csv.hpp"
#include "valvesph/pipelines/out_layout.hpp"

namespace vsph::pipe {

std::vector<CohortEntry> read_cohort(const fs::path& csv_in) {
  fs::path csv = fs::absolute(csv_in).lexically_normal();
  const std::string f = csv.string();
  VSPH_CHECK(fs::is_regular_file(csv), f << ": cohort file does not exist");
  std::ifstream in(csv);
  VSPH_CHECK(in, f << ": cannot read the cohort file");
  const std::string text{std::istreambuf_iterator<char>(in), {}};
  int column = -1;
  std::vector<CohortEntry> out;
  std::map<std::string, const CohortEntry*> ids;
  for (CsvRow& row : parse_csv_rows(text, f)) {
    const int lineno = static_cast<int>(row.line);
    auto& fields = row.cells;
    for (auto& c : fields) {
      auto a = c.find_first_not_of(" \t"), b = c.find_last_not_of(" \t");
      c = a == std::string::npos ? "" : c.substr(a, b - a + 1);
    }
    const bool blank = std::all_of(fields.begin(), fields.end(), [](auto& c) { return c.empty(); });
    if (blank || fields[0].starts_with("#")) continue;
    if (column < 0) {
      for (std::size_t i = 0; i < fields.size(); ++i)
        if (fields[i] == "case") column = static_cast<int>(i);
      VSPH_CHECK(column >= 0, f << ":" << lineno << ": the header needs a 'case' column, got '"
                                << csv_line(fields) << "'");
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
