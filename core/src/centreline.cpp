#include "valvesph/core/centreline.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "valvesph/core/check.hpp"
#include "valvesph/core/csv.hpp"

namespace vsph {

const std::vector<std::string>& centreline_columns() {
  static const std::vector<std::string> c{"s_mm",
                                          "x_mm",
                                          "y_mm",
                                          "z_mm",
                                          "tx",
                                          "ty",
                                          "tz",
                                          "section_min_radius_mm",
                                          "section_area_mm2",
                                          "section_max_radius_mm"};
  return c;
}

std::string centreline_csv(const std::vector<CentrelineRow>& rows) {
  std::string out = csv_line(centreline_columns()) + "\n";
  char line[320];
  auto z = [](double v) { return v + 0.0; };  // -0 prints as 0
  for (const CentrelineRow& r : rows) {
    std::snprintf(line, sizeof line, "%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6g,%.6g,%.6g\n", r.s_mm,
                  z(r.point.x()), z(r.point.y()), z(r.point.z()), z(r.tangent.x()),
                  z(r.tangent.y()), z(r.tangent.z()), r.section_min_radius_mm, r.section_area_mm2,
                  r.section_max_radius_mm);
    out += line;
  }
  return out;
}

std::vector<CentrelineRow> read_centreline_csv(const std::filesystem::path& file) {
  const std::string f = file.string();
  std::ifstream in(file, std::ios::binary);
  VSPH_CHECK(in, f << ": cannot be read (centreline)");
  std::stringstream ss;
  ss << in.rdbuf();
  const auto rows = parse_csv(ss.str(), f);
  const auto& cols = centreline_columns();
  VSPH_CHECK(!rows.empty() && rows[0] == cols,
             f << ": line 1: header is not " << csv_line(cols) << " (a centreline.csv)");
  std::vector<CentrelineRow> out;
  for (size_t i = 1; i < rows.size(); ++i) {
    const std::string at = f + ": line " + std::to_string(i + 1);
    VSPH_CHECK(rows[i].size() == cols.size(),
               at << ": " << rows[i].size() << " cells, expected " << cols.size());
    double v[10];
    for (size_t k = 0; k < cols.size(); ++k) {
      const std::string& cell = rows[i][k];
      size_t used = 0;
      try {
        v[k] = std::stod(cell, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      VSPH_CHECK(used == cell.size() && used > 0 && std::isfinite(v[k]),
                 at << ", column " << cols[k] << ": '" << cell << "' is not a finite number");
    }
    CentrelineRow r{v[0], {v[1], v[2], v[3]}, {v[4], v[5], v[6]}, v[7], v[8], v[9]};
    VSPH_CHECK(
        out.empty() ? std::abs(r.s_mm) < 1e-6 : r.s_mm > out.back().s_mm,
        at << ", column s_mm: " << r.s_mm
           << (out.empty() ? " (the first point's arc length must be 0)" : " does not increase"));
    VSPH_CHECK(
        std::abs(r.tangent.norm() - 1) < 1e-3,
        at << ", columns tx ty tz: the tangent's length is " << r.tangent.norm() << ", not 1");
    VSPH_CHECK(r.section_min_radius_mm > 0 && r.section_area_mm2 > 0 &&
                   r.section_max_radius_mm >= r.section_min_radius_mm,
               at << ": section sizes " << r.section_min_radius_mm << ", " << r.section_area_mm2
                  << ", " << r.section_max_radius_mm
                  << " must be positive, the maximum radius at least the minimum");
    out.push_back(r);
  }
  VSPH_CHECK(out.size() >= 2, f << ": " << out.size() << " centreline points; at least 2 needed");
  return out;
}

}  // namespace vsph
